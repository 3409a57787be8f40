// The first field in which two saved pile states differ, for the determinism tests:
// when two runs that must be bit-identical are not, "the hashes differ" says nothing
// about where; this names the first diverging field (the scalars first, then the
// grains slot by slot, then the contacts in their saved order) with both values.
// Bits are compared, not values, so -0.0 against 0.0 and NaN payloads count.
#pragma once

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "arches/pile.h"

namespace arches::testing {

namespace detail {

template <class T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

template <class T>
std::string describe(const std::string& field, const T& a, const T& b) {
    std::ostringstream out;
    out.precision(17);
    out << field << ": " << a << " against " << b;
    return out.str();
}

// The first element of a per-grain column that differs, or "" (a length mismatch counts).
template <class T>
std::string first_in_column(const char* name, const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size()) return describe(std::string(name) + ".size()", a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k)
        if (!same_bits(a[k], b[k])) return describe(std::string(name) + "[" + std::to_string(k) + "]", a[k], b[k]);
    return "";
}

}  // namespace detail

/// "" if `a` and `b` are bit-identical, else the first field that differs, e.g.
/// "vx[12]: 0.1 against 0.10000000000000001".
inline std::string first_divergence(const PileState& a, const PileState& b) {
    using detail::describe;
    using detail::first_in_column;
    using detail::same_bits;
    if (a.step != b.step) return describe("step", a.step, b.step);
    if (!same_bits(a.time, b.time)) return describe("time", a.time, b.time);
    if (a.next_order != b.next_order) return describe("next_order", a.next_order, b.next_order);
    if (a.births_total != b.births_total) return describe("births_total", a.births_total, b.births_total);
    if (a.deaths_total != b.deaths_total) return describe("deaths_total", a.deaths_total, b.deaths_total);
    if (!same_bits(a.pulse.start_time, b.pulse.start_time))
        return describe("pulse.start_time", a.pulse.start_time, b.pulse.start_time);
    if (!same_bits(a.pulse.amplitude, b.pulse.amplitude))
        return describe("pulse.amplitude", a.pulse.amplitude, b.pulse.amplitude);
    if (!same_bits(a.pulse.angular_frequency, b.pulse.angular_frequency))
        return describe("pulse.angular_frequency", a.pulse.angular_frequency, b.pulse.angular_frequency);
    const struct {
        const char* name;
        const std::vector<double>* a;
        const std::vector<double>* b;
    } columns[] = {{"x", &a.x, &b.x},           {"z", &a.z, &b.z},          {"theta", &a.theta, &b.theta},
                   {"vx", &a.vx, &b.vx},        {"vz", &a.vz, &b.vz},       {"omega", &a.omega, &b.omega},
                   {"fx", &a.fx, &b.fx},        {"fz", &a.fz, &b.fz},       {"torque", &a.torque, &b.torque}};
    for (const auto& c : columns) {
        const std::string d = first_in_column(c.name, *c.a, *c.b);
        if (!d.empty()) return d;
    }
    const std::string order = first_in_column("storage_order", a.storage_order, b.storage_order);
    if (!order.empty()) return order;
    if (a.anchors.size() != b.anchors.size()) return describe("anchors.size()", a.anchors.size(), b.anchors.size());
    for (size_t k = 0; k < a.anchors.size(); ++k)
        if (!same_bits(a.anchors[k], b.anchors[k])) return "anchors[" + std::to_string(k) + "]: the boxes differ";
    if (a.contacts.size() != b.contacts.size())
        return describe("contacts.size()", a.contacts.size(), b.contacts.size());
    for (size_t k = 0; k < a.contacts.size(); ++k) {
        const ContactState &p = a.contacts[k], &q = b.contacts[k];
        const std::string at = "contacts[" + std::to_string(k) + "] (" + std::to_string(p.i) + ", " +
                               std::to_string(p.j) + ").";
        if (p.i != q.i || p.j != q.j)
            return describe(at + "pair", std::to_string(p.i) + "-" + std::to_string(p.j),
                            std::to_string(q.i) + "-" + std::to_string(q.j));
        const struct {
            const char* name;
            double a, b;
        } fields[] = {{"nx", p.nx, q.nx},           {"nz", p.nz, q.nz},
                      {"px", p.px, q.px},           {"pz", p.pz, q.pz},
                      {"overlap", p.overlap, q.overlap}, {"zeta", p.zeta, q.zeta},
                      {"normal_force", p.normal_force, q.normal_force},
                      {"tangential_force", p.tangential_force, q.tangential_force}};
        for (const auto& f : fields)
            if (!same_bits(f.a, f.b)) return describe(at + f.name, f.a, f.b);
        if (p.sliding != q.sliding) return describe(at + "sliding", p.sliding, q.sliding);
        if (p.formed_step != q.formed_step) return describe(at + "formed_step", p.formed_step, q.formed_step);
        if (p.formed_order != q.formed_order) return describe(at + "formed_order", p.formed_order, q.formed_order);
    }
    return "";
}

/// The first divergence of two piles' current states ("" if identical).
inline std::string first_divergence(const Pile& a, const Pile& b) { return first_divergence(a.save_state(), b.save_state()); }

}  // namespace arches::testing
