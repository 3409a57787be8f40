// The byte encoding of a PileState (everything a pile needs to continue bit for
// bit), shared by checkpoint.bin and the benchmark's cache of settled piles.
// Header-only: the layout is that of checkpoint.bin's pile (arches/checkpoint.h).
//
// A polydisperse pile's diameters and masses follow the storage order; a
// monodisperse pile writes neither, so its bytes are those of a format without
// them. That is why the pile state must end its byte stream: the reader takes
// them from whatever follows.
#pragma once

#include "arches/pile.h"
#include "arches/byte_codec.h"

namespace arches::detail {

inline void put_pile_state(ByteWriter& w, const PileState& p) {
    w.put(p.step);
    w.put(p.time);
    w.put(p.next_order);
    w.put(p.births_total);
    w.put(p.deaths_total);
    w.put(p.pulse);
    for (const auto* v : {&p.x, &p.z, &p.theta, &p.vx, &p.vz, &p.omega, &p.fx, &p.fz, &p.torque}) w.put_vector(*v);
    w.put_vector(p.anchors);
    w.put_vector(p.contacts);
    w.put_vector(p.storage_order);
    if (!p.diameters.empty() || !p.masses.empty()) {
        w.put_vector(p.diameters);
        w.put_vector(p.masses);
    }
}

inline PileState get_pile_state(ByteReader& r) {
    PileState p;
    p.step = r.get<int64_t>();
    p.time = r.get<double>();
    p.next_order = r.get<uint64_t>();
    p.births_total = r.get<int64_t>();
    p.deaths_total = r.get<int64_t>();
    p.pulse = r.get<BoxPulse>();
    for (auto* v : {&p.x, &p.z, &p.theta, &p.vx, &p.vz, &p.omega, &p.fx, &p.fz, &p.torque}) *v = r.get_vector<double>();
    p.anchors = r.get_vector<PileState::AnchorBox>();
    p.contacts = r.get_vector<ContactState>();
    p.storage_order = r.get_vector<int32_t>();
    if (!r.at_end()) {
        p.diameters = r.get_vector<double>();
        p.masses = r.get_vector<double>();
    }
    return p;
}

}  // namespace arches::detail
