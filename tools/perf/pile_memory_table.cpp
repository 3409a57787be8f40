// Memory table of docs/performance.md: Pile::memory_usage() of a pile run with the
// real protocol (fresh dilute deposition settled by the equilibrium criterion, then
// `taps` taps at Gamma), printed after every settled tap: bytes per grain, per
// candidate pair and per contact, and the bytes of each group and container.
//
// Build: cmake --build build --target arches_pile_memory_table (built by default)
// Run:   build/bin/arches_pile_memory_table N [taps=1] [gamma=4.93]      (box width 12.39 sqrt(N/512) d;
//        taps = 0 stops after the deposition)
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arches/pile_memory.h"
#include "arches/tapping.h"

using namespace arches;

namespace {

void print(int32_t tap, const PileMemory& m) {
    std::printf("tap %d: N = %d, candidate pairs = %d, contacts = %d, total = %zu bytes (%zu estimated)\n", tap,
                m.grains, m.candidate_pairs, m.contacts, m.total_bytes, m.estimated_bytes);
    std::printf("  bytes per grain %.1f, per candidate pair %.1f, per contact %.1f\n", m.bytes_per_grain(),
                m.bytes_per_candidate_pair(), m.bytes_per_contact());
    const PileMemoryGroup groups[] = {PileMemoryGroup::Object,   PileMemoryGroup::Grain,     PileMemoryGroup::WallSlots,
                                      PileMemoryGroup::PairList, PileMemoryGroup::Formation, PileMemoryGroup::Broadphase,
                                      PileMemoryGroup::Scratch};
    for (PileMemoryGroup g : groups)
        std::printf("  %-11s %10zu bytes  %8.1f per grain\n", to_string(g), m.bytes_of(g),
                    double(m.bytes_of(g)) / m.grains);
    for (const PileMemoryItem& item : m.items)
        std::printf("    %-36s %8zu of %8zu x %3zu bytes = %9zu%s\n", item.name.c_str(), item.elements, item.capacity,
                    item.element_bytes, item.bytes, item.estimated ? "  (estimated)" : "");
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s N [taps=1] [gamma=4.93]\n", argv[0]);
        return 2;
    }
    PointDef def;
    def.deposition.grain_count = std::atoi(argv[1]);
    def.pile.box_width = 12.39 * std::sqrt(def.deposition.grain_count / 512.0);
    def.taps_discard = 0;
    const int taps = argc > 2 ? std::atoi(argv[2]) : 1;  // 0: the settled deposition only
    def.taps_record = taps > 0 ? taps : 1;
    def.gamma = argc > 3 ? std::atof(argv[3]) : 4.93;
    PointRunner runner(def);
    runner.start_fresh();
    while (!runner.done()) {
        if (!runner.advance(1 << 20)) continue;
        print(runner.last_record().tap, runner.pile().memory_usage());
        if (runner.last_record().tap >= taps) break;
    }
    return 0;
}
