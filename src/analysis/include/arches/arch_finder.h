// Arches: connected sets of grains joined by mutually stabilizing contacts.
//
// A mutually stabilizing contact (MSC) is a grain-grain contact that is one of
// the two supports of both of its grains (arches/supports.h). Floor and walls
// may support a grain but never form an MSC. An arch is a connected component,
// of two or more grains, of the graph whose edges are the MSCs; a grain in no
// arch counts as an "arch" of size s = 1 in n(s).
//
// Horizontal span of an arch: the horizontal room it covers, from the left
// edge of its leftmost grain to the right edge of its rightmost one [d]; with
// one diameter d that is max x - min x + d.
#pragma once

#include <cstdint>
#include <vector>

#include "arches/configuration.h"
#include "arches/supports.h"

namespace arches {

struct Arch {
    std::vector<int32_t> grains;        ///< ascending grain indices
    std::vector<int32_t> msc_contacts;  ///< indices in Configuration::contacts, ascending
    double span = 0.0;                  ///< arch_span() [d]
    int32_t size() const { return static_cast<int32_t>(grains.size()); }
};

struct ArchStructure {
    std::vector<uint8_t> is_msc;        ///< per contact of the configuration: 1 if MSC
    std::vector<int32_t> arch_of_grain; ///< per grain: index in `arches`, or -1 (in no arch)
    std::vector<Arch> arches;           ///< ordered by their smallest grain index
    int32_t grains_in_arches = 0;
    int32_t msc_count = 0;
};

/// Span of the grains `grains` of `config` [d] (see above).
double arch_span(const Configuration& config, const std::vector<int32_t>& grains);

/// MSCs and arches of `config` given its supports (by default the chronological ones).
ArchStructure find_arches(const Configuration& config, const Supports& supports,
                          SupportRule rule = SupportRule::Chronological);

}  // namespace arches
