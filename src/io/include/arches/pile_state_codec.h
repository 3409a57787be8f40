// The byte encoding of a PileState (everything a pile needs to continue bit for
// bit), shared by checkpoint.bin and the benchmark's cache of settled piles.
// Header-only: the layout is that of checkpoint.bin's pile (arches/checkpoint.h).
//
// A polydisperse pile's diameters and masses follow the storage order; a
// monodisperse pile writes neither, so its bytes are those of a format without
// them. A pulse with portable trigonometry (arches/box_motion.h) adds one byte
// after them (the sizes then written even if empty); the default writes none. That
// is why the pile state must end its byte stream: the reader takes them from
// whatever follows. The pulse is written field by field, the 24 bytes of its three
// doubles, as before it had a trigonometry.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "arches/pile.h"
#include "arches/byte_codec.h"

namespace arches::detail {

inline void put_pile_state(ByteWriter& w, const PileState& p) {
    w.put(p.step);
    w.put(p.time);
    w.put(p.next_order);
    w.put(p.births_total);
    w.put(p.deaths_total);
    w.put(p.pulse.amplitude);
    w.put(p.pulse.angular_frequency);
    w.put(p.pulse.start_time);
    for (const auto* v : {&p.x, &p.z, &p.theta, &p.vx, &p.vz, &p.omega, &p.fx, &p.fz, &p.torque}) w.put_vector(*v);
    w.put_vector(p.anchors);
    w.put_vector(p.contacts);
    w.put_vector(p.storage_order);
    const bool portable = p.pulse.trigonometry != BoxTrigonometry::libm;
    if (!p.diameters.empty() || !p.masses.empty() || portable) {
        w.put_vector(p.diameters);
        w.put_vector(p.masses);
    }
    if (portable) w.put(static_cast<uint8_t>(p.pulse.trigonometry));
}

inline PileState get_pile_state(ByteReader& r) {
    PileState p;
    p.step = r.get<int64_t>();
    p.time = r.get<double>();
    p.next_order = r.get<uint64_t>();
    p.births_total = r.get<int64_t>();
    p.deaths_total = r.get<int64_t>();
    p.pulse.amplitude = r.get<double>();
    p.pulse.angular_frequency = r.get<double>();
    p.pulse.start_time = r.get<double>();
    for (auto* v : {&p.x, &p.z, &p.theta, &p.vx, &p.vz, &p.omega, &p.fx, &p.fz, &p.torque}) *v = r.get_vector<double>();
    p.anchors = r.get_vector<PileState::AnchorBox>();
    p.contacts = r.get_vector<ContactState>();
    p.storage_order = r.get_vector<int32_t>();
    if (!r.at_end()) {
        p.diameters = r.get_vector<double>();
        p.masses = r.get_vector<double>();
    }
    if (!r.at_end()) {
        const uint8_t t = r.get<uint8_t>();
        if (t != static_cast<uint8_t>(BoxTrigonometry::portable))
            throw std::runtime_error("pile state: box pulse trigonometry " + std::to_string(t) +
                                     ", expected 1 (portable; the default, libm, is written as nothing)");
        p.pulse.trigonometry = BoxTrigonometry::portable;
    }
    return p;
}

}  // namespace arches::detail
