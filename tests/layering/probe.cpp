// The layering probe (tests/CMakeLists.txt): compiled only by the layering tests,
// against the engine's target alone. As it stands it includes what the engine may
// include and compiles; with ARCHES_PROBE_UPWARD it also includes a header of io,
// a module above the engine, whose include root the engine's targets do not have,
// so it must not compile (ctest layering_upward_include_refused, WILL_FAIL), and
// tools/check_layers.py must refuse that line too.
#include "arches/pile.h"
#ifdef ARCHES_PROBE_UPWARD
#include "arches/scenario.h"  // layering probe: io is above the engine
#endif

int main() {
    const arches::PileDef def;
    return def.grain_diameter > 0.0 ? 0 : 1;
}
