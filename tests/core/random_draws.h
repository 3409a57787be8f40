// Random draws for synthetic test samples (Box-Muller on the project's Rng).
#pragma once

#include <cmath>

#include "arches/rng.h"

namespace arches::test {

inline double standard_normal(Rng& rng) {
    double u = rng.uniform();
    while (u <= 0.0) u = rng.uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * rng.uniform());
}

}  // namespace arches::test
