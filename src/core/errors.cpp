// The validators' common checks and the exact formatting of values in messages
// (arches/errors.h).
#include "arches/errors.h"

#include <cmath>
#include <cstdio>

namespace arches {

std::string format_value(double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    return buf;
}

void require_finite(const std::string& name, double v) {
    if (!std::isfinite(v)) throw InvalidParameter(name, format_value(v), "a finite number");
}
void require_positive(const std::string& name, double v) {
    if (!(std::isfinite(v) && v > 0.0)) throw InvalidParameter(name, format_value(v), "a finite number > 0");
}
void require_non_negative(const std::string& name, double v) {
    if (!(std::isfinite(v) && v >= 0.0)) throw InvalidParameter(name, format_value(v), "a finite number >= 0");
}

}  // namespace arches
