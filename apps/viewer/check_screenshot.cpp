// arches_viewer_check: the headless viewer test's judge. A PNG passes if it is
// not blank (pixel variance of the luminance above a threshold) and shows
// grains (enough pixels far from the background colour, i.e. disks drawn) in
// colour (enough saturated pixels: the stress ramp and the arch palette are
// saturated, the background, walls, panels and grey grains are not).
// Usage: arches_viewer_check FILE.png [min_variance] [min_grain_fraction] [min_coloured_fraction]
#include <stb_image.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE.png [min_variance] [min_grain_fraction] [min_coloured_fraction]\n",
                     argv[0]);
        return 2;
    }
    const double min_variance = argc > 2 ? std::atof(argv[2]) : 100.0;      // [grey levels^2]
    const double min_fraction = argc > 3 ? std::atof(argv[3]) : 0.05;       // of the image area
    const double min_coloured = argc > 4 ? std::atof(argv[4]) : 0.0;        // of the image area
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load(argv[1], &w, &h, &n, 3);
    if (!px) {
        std::fprintf(stderr, "%s: not a readable PNG\n", argv[1]);
        return 1;
    }
    const long count = static_cast<long>(w) * h;
    // The background is the colour of the top-left pixel (the viewer clears to one colour).
    const int br = px[0], bg = px[1], bb = px[2];
    double sum = 0.0, sum2 = 0.0;
    long foreground = 0, coloured = 0;
    for (long k = 0; k < count; ++k) {
        const int r = px[3 * k], g = px[3 * k + 1], b = px[3 * k + 2];
        const double y = 0.299 * r + 0.587 * g + 0.114 * b;
        sum += y;
        sum2 += y * y;
        if (std::abs(r - br) + std::abs(g - bg) + std::abs(b - bb) > 60) ++foreground;
        if (std::max({r, g, b}) - std::min({r, g, b}) > 80) ++coloured;  // saturated
    }
    stbi_image_free(px);
    const double mean = sum / count, variance = sum2 / count - mean * mean;
    const double fraction = static_cast<double>(foreground) / count;
    const double coloured_fraction = static_cast<double>(coloured) / count;
    std::printf(
        "%s: %dx%d, luminance variance %.1f (min %.1f), foreground fraction %.3f (min %.3f), coloured pixels %ld "
        "= %.3f (min %.3f)\n",
        argv[1], w, h, variance, min_variance, fraction, min_fraction, coloured, coloured_fraction, min_coloured);
    return variance >= min_variance && fraction >= min_fraction && coloured_fraction >= min_coloured ? 0 : 1;
}
