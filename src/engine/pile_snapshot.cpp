// The pile's read-only views (snapshot, formation order, statistics, state
// hash) and its exact save/restore. None of these change the simulation: they
// read the state the last step left.
#include "pile_impl.h"
#include "arches/state_hash.h"

namespace arches {

using detail::kWallsPerGrain;
using detail::Pair;
using detail::PairFormation;
using detail::WallSlot;
using detail::wall_slot_of;

Configuration Pile::configuration() const {
    const Impl& s = *impl_;
    Configuration c;
    c.step = s.step;
    c.time = s.time();
    c.box_width = s.def.box_width;
    c.box_z = s.box.z;
    c.box_vz = s.box.vz;
    c.grain_diameter = s.diameter;
    c.grain_mass = s.def.grain_mass;
    c.grains.reserve(s.n());
    for (int32_t i = 0; i < s.n(); ++i) c.grains.push_back(grain(i));
    if (s.polydisperse) {
        c.diameters = s.diameters_in_grain_order();
        c.masses = s.masses_in_grain_order();
    }
    s.for_each_contact([&](const ContactState& cs) { c.contacts.push_back(cs); });
    std::sort(c.contacts.begin(), c.contacts.end(),
              [](const ContactState& a, const ContactState& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
    return c;
}

std::vector<ContactState> Pile::contacts_in_formation_order(int32_t i) const {
    std::vector<ContactState> out;
    impl_->for_each_contact([&](const ContactState& cs) {
        if (cs.i == i || cs.j == i) out.push_back(cs);
    });
    std::sort(out.begin(), out.end(),
              [](const ContactState& a, const ContactState& b) { return a.formed_order < b.formed_order; });
    return out;
}

PileStats Pile::stats() const {
    const Impl& s = *impl_;
    PileStats st;
    const int32_t N = s.n();
    st.grains = N;
    std::vector<int32_t> count(N, 0);
    s.for_each_contact([&](const ContactState& cs) {
        ++st.contacts;
        ++count[cs.i];
        if (cs.j >= 0)
            ++count[cs.j];
        else
            ++st.wall_contacts;
        if (cs.sliding) ++st.sliding_contacts;
        st.max_overlap = std::max(st.max_overlap, cs.overlap);
    });
    for (int32_t i = 0; i < N; ++i) {
        const Impl::GrainDyn& d = s.grains.dyn[s.grains.slot_of[i]];
        // A monodisperse pile's d_i = 2 R_i is d exactly: the same bits as m d^2 / 8.
        const detail::GrainShape& shape = s.grains.shape[s.grains.slot_of[i]];
        const double m = shape.mass, diameter = 2.0 * shape.radius, I = m * diameter * diameter / 8.0;
        const double v2 = d.vx * d.vx + d.vz * d.vz;
        const double ke = 0.5 * m * v2 + 0.5 * I * d.om * d.om;
        st.kinetic_energy += ke;
        st.max_speed = std::max(st.max_speed, std::sqrt(v2));
        if (count[i] < 2) {
            ++st.rattlers;
            continue;
        }
        st.kinetic_energy_non_rattlers += ke;
        st.max_net_force = std::max(st.max_net_force, std::hypot(d.fx, d.fz));
        st.max_net_torque = std::max(st.max_net_torque, std::fabs(d.tq));
    }
    st.births_total = s.births;
    st.deaths_total = s.deaths;
    return st;
}

uint64_t Pile::state_hash() const {
    const Impl& s = *impl_;
    detail::StateHasher h;
    h.add(s.step);
    h.add(s.next_order);
    using G = Impl::GrainDyn;
    h.add(s.grains.in_grain_order(&G::x));
    h.add(s.grains.in_grain_order(&G::z));
    h.add(s.grains.theta_in_grain_order());
    h.add(s.grains.in_grain_order(&G::vx));
    h.add(s.grains.in_grain_order(&G::vz));
    h.add(s.grains.in_grain_order(&G::om));
    h.add(s.grains.in_grain_order(&G::fx));
    h.add(s.grains.in_grain_order(&G::fz));
    h.add(s.grains.in_grain_order(&G::tq));
    // Only a polydisperse pile hashes its sizes: a monodisperse one keeps its hash.
    if (s.polydisperse) {
        h.add(s.diameters_in_grain_order());
        h.add(s.masses_in_grain_order());
    }
    // Contacts in a fixed order whatever the storage order: grain pairs by (i, j),
    // then each grain's floor, left and right walls. The storage order itself is
    // not hashed: it is a function of the trajectory, and it only decides the
    // order of future force sums, which a later hash of the same run sees.
    std::vector<ContactState> contacts;
    s.for_each_contact([&](const ContactState& c) { contacts.push_back(c); });
    std::sort(contacts.begin(), contacts.end(), [](const ContactState& a, const ContactState& b) {
        const bool wa = a.j < 0, wb = b.j < 0;
        if (wa != wb) return wb;
        if (a.i != b.i) return a.i < b.i;
        return wa ? a.j > b.j : a.j < b.j;
    });
    for (const ContactState& c : contacts) {
        h.add(static_cast<int64_t>(c.i));
        h.add(static_cast<int64_t>(c.j));
        h.add(c.zeta);
        h.add(c.formed_step);
        h.add(c.formed_order);
    }
    return h.value();
}

PileState Pile::save_state() const {
    const Impl& s = *impl_;
    PileState st;
    st.step = s.step;
    st.time = s.time();
    st.next_order = s.next_order;
    st.births_total = s.births;
    st.deaths_total = s.deaths;
    st.pulse = s.pulse;
    using G = Impl::GrainDyn;
    st.x = s.grains.in_grain_order(&G::x);
    st.z = s.grains.in_grain_order(&G::z);
    st.theta = s.grains.theta_in_grain_order();
    st.vx = s.grains.in_grain_order(&G::vx);
    st.vz = s.grains.in_grain_order(&G::vz);
    st.omega = s.grains.in_grain_order(&G::om);
    st.fx = s.grains.in_grain_order(&G::fx);
    st.fz = s.grains.in_grain_order(&G::fz);
    st.torque = s.grains.in_grain_order(&G::tq);
    st.anchors.reserve(s.n());
    for (int32_t i = 0; i < s.n(); ++i) {
        const detail::FloatBox& a = s.broadphase.anchor(s.grains.slot_of[i]);
        st.anchors.push_back({a.lo_x, a.lo_z, a.hi_x, a.hi_z});
    }
    s.for_each_contact([&](const ContactState& c) { st.contacts.push_back(c); });
    st.storage_order = s.grains.id_of;
    if (s.polydisperse) {
        st.diameters = s.diameters_in_grain_order();
        st.masses = s.masses_in_grain_order();
    }
    return st;
}

void Pile::restore_state(const PileState& st) {
    const size_t N = st.x.size();
    auto check = [&](size_t size, const char* name) {
        if (size != N)
            throw InvalidParameter(std::string("pile state ") + name + " size", std::to_string(size),
                                   std::to_string(N) + " (one per grain)");
    };
    check(st.z.size(), "z");
    check(st.theta.size(), "theta");
    check(st.vx.size(), "vx");
    check(st.vz.size(), "vz");
    check(st.omega.size(), "omega");
    check(st.fx.size(), "fx");
    check(st.fz.size(), "fz");
    check(st.torque.size(), "torque");
    check(st.anchors.size(), "anchors");
    const bool sized = !st.diameters.empty() || !st.masses.empty();
    if (sized) {
        check(st.diameters.size(), "diameters");
        check(st.masses.size(), "masses");
        for (size_t i = 0; i < N; ++i) {
            if (!(st.diameters[i] > 0.0 && std::isfinite(st.diameters[i])))
                throw InvalidParameter("pile state diameters[" + std::to_string(i) + "]", format_value(st.diameters[i]),
                                       "a finite diameter > 0");
            if (!(st.masses[i] > 0.0 && std::isfinite(st.masses[i])))
                throw InvalidParameter("pile state masses[" + std::to_string(i) + "]", format_value(st.masses[i]),
                                       "a finite mass > 0");
        }
        validate_time_step(impl_->def, *std::min_element(st.masses.begin(), st.masses.end()));
    }
    // Slot k holds grain id_of[k]; check that the order is a permutation.
    std::vector<int32_t> id_of(N);
    if (st.storage_order.empty()) {
        for (size_t k = 0; k < N; ++k) id_of[k] = static_cast<int32_t>(k);
    } else {
        check(st.storage_order.size(), "storage_order");
        std::vector<uint8_t> seen(N, 0);
        for (size_t k = 0; k < N; ++k) {
            const int32_t id = st.storage_order[k];
            if (id < 0 || static_cast<size_t>(id) >= N || seen[id])
                throw InvalidParameter("pile state storage_order[" + std::to_string(k) + "]", std::to_string(id),
                                       "a permutation of the grain indices 0.." + std::to_string(N - 1));
            seen[id] = 1;
            id_of[k] = id;
        }
    }

    auto fresh = std::make_unique<Impl>(impl_->def);
    Impl& s = *fresh;
    s.observer = impl_->observer;
    s.step = st.step;
    s.next_order = st.next_order;
    s.births = st.births_total;
    s.deaths = st.deaths_total;
    s.pulse = st.pulse;
    s.box = s.pulse.at(s.time());
    s.grains.reset(id_of);
    for (size_t k = 0; k < N; ++k) {
        const size_t i = static_cast<size_t>(id_of[k]);
        s.grains.dyn[k] = {st.x[i], st.z[i], st.vx[i], st.vz[i], st.omega[i], st.fx[i], st.fz[i], st.torque[i]};
        s.grains.theta[k] = st.theta[i];
        s.set_shape(static_cast<int32_t>(k), sized ? detail::shape_of(st.diameters[i], st.masses[i]) : s.default_shape);
    }
    for (size_t k = 0; k < N; ++k) {
        const auto& a = st.anchors[static_cast<size_t>(id_of[k])];
        s.broadphase.add({a.lo_x, a.lo_z, a.hi_x, a.hi_z});
    }
    for (int32_t k = 0; k < static_cast<int32_t>(N); ++k) s.refresh_stay(k);
    s.update_pairs();  // every fat-overlapping pair, canonical order
    for (const ContactState& c : st.contacts) {
        if (c.i < 0 || static_cast<size_t>(c.i) >= N || c.j >= static_cast<int32_t>(N) || c.j < kRightWall)
            throw InvalidParameter("pile state contact", std::to_string(c.i) + "-" + std::to_string(c.j),
                                   "grain indices below " + std::to_string(N) + " or a wall id");
        const int32_t a = s.grains.slot_of[c.i];
        if (c.j < 0) {
            WallSlot& w = s.grains.walls[static_cast<size_t>(a) * kWallsPerGrain + wall_slot_of(c.j)];
            w = {c.zeta, c.normal_force, c.tangential_force, c.formed_step, c.formed_order,
                 static_cast<uint8_t>(c.sliding)};
            s.grains.wall_touching[a] |= static_cast<uint8_t>(1u << wall_slot_of(c.j));
            continue;
        }
        const int32_t b = s.grains.slot_of[c.j];
        const size_t k = s.candidates.find(std::min(a, b), std::max(a, b));
        if (k == s.candidates.size())
            throw InvalidParameter("pile state contact", std::to_string(c.i) + "-" + std::to_string(c.j),
                                   "a pair whose broadphase boxes overlap");
        Pair& p = s.candidates.pair_data()[k];
        p.zeta = c.zeta;
        p.sliding = c.sliding;
        PairFormation& formed = s.candidates.formation_data()[k];
        formed.fn = c.normal_force;
        formed.ft = c.tangential_force;
        formed.formed_step = c.formed_step;
        formed.formed_order = c.formed_order;
        p.touching = 1;
    }
    s.candidates.reindex();
    impl_ = std::move(fresh);
}

}  // namespace arches
