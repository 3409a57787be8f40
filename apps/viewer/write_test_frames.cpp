// arches_viewer_test_frames: writes the configurations.bin of the headless controls
// test (headless_controls_test.cmake): two recorded taps of 15 grains, a 5 x 3
// square block resting on the floor of a box of L = 20, at the left in frame 0
// (tap 7, Gamma 2.5) and at the right in frame 1 (tap 9, Gamma 3). Where the block
// is drawn tells which frame the viewer shows; the gap between them is empty.
// Usage: arches_viewer_test_frames OUT.bin
#include <cstdio>
#include <fstream>

#include "arches/configuration.h"
#include "arches/run_outputs.h"

namespace {
arches::Configuration block_at(double x_left) {
    arches::Configuration c;
    c.box_width = 20.0;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 5; ++col)
            c.grains.push_back({x_left + 0.5 + col, 0.5 + row, 0.0, 0.0, 0.0, 0.0});
    return c;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT.bin\n", argv[0]);
        return 2;
    }
    std::ofstream out(argv[1], std::ios::binary);
    out << arches::configuration_frame(0, 7, 2.5, block_at(0.5)) << arches::configuration_frame(0, 9, 3.0, block_at(14.5));
    if (!out) {
        std::fprintf(stderr, "%s: cannot write\n", argv[1]);
        return 1;
    }
    return 0;
}
