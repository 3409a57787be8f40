// The names of a chain's directory and of the chain in messages (arches/chain.h).
#include "arches/chain.h"

#include <cstdio>

namespace arches {

std::string point_directory_name(size_t point) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "point_%03zu", point);
    return buf;
}

std::string chain_directory_name(const ChainId& id) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "point_%03zu/replica_%03d", id.point, id.replica);
    return buf;
}

std::string chain_label(const ChainId& id, double gamma) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "point %zu (Gamma = %g), replica %d", id.point, gamma, id.replica);
    return buf;
}

}  // namespace arches
