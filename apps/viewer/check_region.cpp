// arches_viewer_check_region: the headless controls test's judge of where things
// are drawn. It measures the fraction of pixels in a rectangle that are away from
// the background colour (the top-left pixel's; the viewer clears to one colour):
// disks, walls and bodies count, their dark outlines and force lines do not.
// Usage: arches_viewer_check_region FILE.png x0 y0 x1 y1 min_fraction max_fraction
// (pixels, origin top left; passes if min <= fraction <= max).
#include <stb_image.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    if (argc != 8) {
        std::fprintf(stderr, "usage: %s FILE.png x0 y0 x1 y1 min_fraction max_fraction\n", argv[0]);
        return 2;
    }
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(argv[1], &w, &h, &n, 3);
    if (!px) {
        std::fprintf(stderr, "%s: not a readable PNG\n", argv[1]);
        return 1;
    }
    const int x0 = std::clamp(std::atoi(argv[2]), 0, w), y0 = std::clamp(std::atoi(argv[3]), 0, h);
    const int x1 = std::clamp(std::atoi(argv[4]), 0, w), y1 = std::clamp(std::atoi(argv[5]), 0, h);
    const double lo = std::atof(argv[6]), hi = std::atof(argv[7]);
    const int br = px[0], bg = px[1], bb = px[2];
    long inside = 0, foreground = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const unsigned char* p = px + 3 * (static_cast<long>(y) * w + x);
            ++inside;
            if (std::abs(p[0] - br) + std::abs(p[1] - bg) + std::abs(p[2] - bb) > 60) ++foreground;
        }
    stbi_image_free(px);
    if (inside == 0) {
        std::fprintf(stderr, "%s: the rectangle [%d, %d) x [%d, %d) is empty in a %dx%d image\n", argv[1], x0, x1, y0,
                     y1, w, h);
        return 1;
    }
    const double fraction = static_cast<double>(foreground) / inside;
    std::printf("%s: [%d, %d) x [%d, %d): foreground fraction %.3f (expected %.3f ... %.3f)\n", argv[1], x0, x1, y0,
                y1, fraction, lo, hi);
    return fraction >= lo && fraction <= hi ? 0 : 1;
}
