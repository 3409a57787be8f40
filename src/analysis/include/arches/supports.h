// Supports of every grain from the contact chronology (notes section 2.4;
// Arevalo, Maza & Pugnaloni, PRE 74, 021303, 2006).
//
// A pair of contacts (points a, b) of grain i, centre (x_i, z_i), is *stable*
// when the vertical line through the centre crosses the segment ab
// (min(x_a, x_b) <= x_i <= max(x_a, x_b)) at a height h <= z_i (the segment
// passes below the centre; gravity is -z). One contact point may lie above the
// centre (the other then lies far enough below): this is what lets two grains
// lean on each other and support each other (an MSC), whose shared contact
// point is necessarily above one of the two centres.
//
// Degenerate case: a contact point directly below the centre (|x_c - x_i| <=
// tolerance; always so for the floor) meets the vertical at its endpoint, so
// the literal test would pair it with *any* contact, even one on top of the
// grain (and a grain sitting on the floor under another would "mutually
// stabilize" with it). Such a contact supports the grain on its own; it forms
// a stable pair only with a partner strictly below the centre (z < z_i -
// tolerance), and if there is none the grain has that single support. So a
// grain on the floor is held by the floor alone: a floor neighbour at nearly
// the same height (they differ by ~1e-6 d of overlap) never supports it.
// Level contact points (a side wall's is always at z_i) count as below within
// `tolerance`, so walls can support.
//
// The supports of i are the *earliest-formed* stable pair of its current
// contacts, in the order the pairs became complete: with the contacts sorted by
// formation (formed_order) as c_0, c_1, ..., the pair (c_a, c_b), a < b, with the
// smallest b, and among those the smallest a. This is the pair that made the
// grain stable first (paper Fig. 1d: pairs 3-5, 5-6 and 6-7 are all stable for
// grain 4; 3-5 formed first and wins). A grain with no stable pair and no
// single support is a rattler.
//
// History-free rule (used only to count how often chronology matters): among
// all stable pairs, the one whose two contact points are lowest (smallest
// z_a + z_b); ties go to the earlier pair in the order above.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "arches/configuration.h"

namespace arches {

/// Which pair a grain's supports are: the chronological one (the analysis) or
/// the history-free one (only to measure how much the chronology matters).
enum class SupportRule { Chronological, HistoryFree };

struct SupportDef {
    /// Heights within this of the centre count as level (below), and points within
    /// this horizontally as directly below [d].
    double tolerance = 1.0e-9;
    /// Near-tie margin epsilon [d]: a pair counts as stable only if it stays stable
    /// when its contact points move by up to epsilon: the centre lies at least
    /// epsilon inside the pair's horizontal extent and at least epsilon above the
    /// segment (a single support directly below is not affected; its partner in a
    /// pair must lie epsilon below the centre). The contact points of a settled
    /// pile sit in overlaps of ~1e-4 d, so a pair stable by less than that is
    /// decided by the elasticity of the contacts, not by the packing's geometry;
    /// the analysis sets epsilon from the configuration's mean overlap
    /// (PointAnalysisDef::support_margin_overlaps). 0 is the literal geometric rule.
    double margin = 0.0;
};

struct GrainSupport {
    bool stable = false;       ///< false: no support (rattler)
    int32_t count = 0;         ///< supports: 2, or 1 (a single contact directly below), 0 (rattler)
    int32_t other[2] = {0, 0};   ///< the supporting parties: grain index or WallId (first `count` valid)
    int32_t contact[2] = {-1, -1};  ///< their indices in Configuration::contacts (earlier-formed first; -1 unused)
    int32_t stable_pairs = 0;  ///< number of stable pairs among the current contacts
    bool differs_from_history_free = false;  ///< the history-free pair is a different pair
    int32_t history_free_contact[2] = {-1, -1};  ///< the history-free pair (= contact if count < 2)
};

struct Supports {
    std::vector<GrainSupport> grains;  ///< one per grain, same index as Configuration::grains
    int32_t rattlers = 0;              ///< grains with no support
    int32_t single_supported = 0;      ///< grains held by one contact directly below
    int32_t ambiguous = 0;             ///< grains with more than one stable pair
    int32_t differs_from_history_free = 0;  ///< grains whose chronological pair != history-free pair
    /// True if contact k (index in Configuration::contacts) is a support of grain g.
    bool supports(int32_t g, int32_t k, SupportRule rule = SupportRule::Chronological) const {
        const GrainSupport& s = grains[static_cast<size_t>(g)];
        const int32_t* c = rule == SupportRule::Chronological ? s.contact : s.history_free_contact;
        return s.stable && (c[0] == k || c[1] == k);
    }
};

/// The stability test above for a grain centred at (x, z) and contact points a, b.
bool is_stable_pair(double x, double z, double ax, double az, double bx, double bz,
                    double tolerance = SupportDef{}.tolerance, double margin = 0.0);
/// A contact point directly below the centre (within tolerance).
bool is_directly_below(double x, double z, double cx, double cz, double tolerance = SupportDef{}.tolerance);

/// Supports of every grain of `config`. Throws InvalidParameter if two contacts
/// share a formed_order or a contact names a grain that does not exist.
Supports find_supports(const Configuration& config, const SupportDef& def = {});

}  // namespace arches
