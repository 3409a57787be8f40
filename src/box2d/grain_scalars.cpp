#include "grain_scalars.h"

#include <vector>

#include "arches/arch_finder.h"
#include "arches/stress.h"
#include "arches/supports.h"

namespace arches::box2d::detail {

void fill_configuration_scalars(GranularPile::GrainScalar scalar, const Configuration& c, float* out) {
    const size_t n = c.grains.size();
    if (scalar == GranularPile::GrainScalar::StressTrace) {
        const std::vector<StressTensor> sigma = grain_stresses(c);
        for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(sigma[i].trace());
        return;
    }
    // ArchId
    const ArchStructure arches = find_arches(c, find_supports(c));
    for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(arches.arch_of_grain[i]);
}

}  // namespace arches::box2d::detail
