// place_configuration(): an external start put into an empty pile.
//
// The grains go in through Pile::restore_state with the state add_grain builds
// (positions, velocities, angles; forces = gravity; the broadphase anchor = the
// tight box; no contacts, formation counters at 0), because add_grain refuses a
// centre closer than d/2 to a wall: a settled grain on the floor sits inside it by
// its contact's overlap (~1e-4 to 1e-3 d). tests/io/test_start_configuration.cpp
// checks that, for grains inside the box, this is bit for bit the pile that
// add_grain builds, also after steps. A start with per-grain diameters and masses
// (a polydisperse configuration) gives each grain its own, as GrainInit would.
#include <string>

#include "arches/errors.h"
#include "arches/scene.h"
#include "arches/start_validation.h"

namespace arches {

void place_configuration(Pile& pile, const Configuration& start, const std::string& source) {
    if (pile.grain_count() != 0)
        throw InvalidParameter("pile", std::to_string(pile.grain_count()) + " grains", "an empty pile to place " + source + " into");
    const PileDef& def = pile.def();
    validate_start_configuration(start, def, static_cast<int32_t>(start.grains.size()), source);
    const size_t n = start.grains.size();
    PileState st;  // step 0, no pulse, no contacts, formation counters at 0
    for (auto* v : {&st.x, &st.z, &st.theta, &st.vx, &st.vz, &st.omega, &st.fx, &st.fz, &st.torque}) v->reserve(n);
    st.anchors.reserve(n);
    st.diameters = start.diameters;  // both empty for monosized grains (validated above)
    st.masses = start.masses;
    for (size_t i = 0; i < n; ++i) {
        const GrainState& g = start.grains[i];
        const double R = radius_of(start, i), m = st.masses.empty() ? def.grain_mass : st.masses[i];
        const double z = g.z - start.box_z;  // onto the pile's floor, z = 0 at step 0
        st.x.push_back(g.x);
        st.z.push_back(z);
        st.theta.push_back(g.theta);
        st.vx.push_back(g.vx);
        st.vz.push_back(g.vz);
        st.omega.push_back(g.omega);
        // As Pile::add_grain: the force of the first half kick is gravity alone.
        st.fx.push_back(def.gravity_x * m);
        st.fz.push_back(def.gravity_z * m);
        st.torque.push_back(0.0);
        st.anchors.push_back(anchor_box(g.x, z, R));
    }
    pile.restore_state(st);
}

}  // namespace arches
