#include "pair_lanes.h"

#if ARCHES_PAIR_LANES
namespace arches::detail {
namespace {
// The CPU's and the OS's AVX support (libgcc checks the XSAVE state too).
bool cpu_has_avx() {
#if ARCHES_AVX_LANES
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx");
#else
    return false;  // the build has no AVX lanes (pair_lanes.h)
#endif
}
bool& avx_lanes_flag() {
    static bool on = cpu_has_avx();
    return on;
}
}  // namespace

bool avx_lanes_enabled() { return avx_lanes_flag(); }
void set_avx_lanes_enabled(bool on) { avx_lanes_flag() = on && cpu_has_avx(); }
}  // namespace arches::detail
#endif
