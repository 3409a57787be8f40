// The pile: construction, grain set-up, stepping and cheap accessors. The
// integrator's per-grain passes are in engine/integrator.h, the step and the
// contact loop in engine/pile_impl.h (shared with pile_snapshot.cpp, the
// read-only views and save/restore).
//
// One step of velocity Verlet (as LAMMPS' nve/sphere does it):
//   v += F/m dt/2, w += T/I dt/2        (half kick, forces of the previous step)
//   x += v dt, theta += w dt            (drift; broadphase re-insertion if needed)
//   t = (n+1) dt, box kinematics at t
//   F, T from positions at t and the half-step velocities (contacts, walls, gravity)
//   v += F/m dt/2, w += T/I dt/2        (second half kick)
// The damping forces use the half-step velocity, which makes the scheme second
// order for the conservative part and first order in the dashpots (measured in
// tests/engine/test_integrator.cpp and docs/model.md).
//
// Event and summation order is fixed: pairs in ascending (i, j), then for each
// grain in ascending order its floor, left-wall and right-wall contacts. With
// -ffp-contract=off the trajectory is a pure function of the inputs.
#include "pile_impl.h"

namespace arches {

using detail::kWallsPerGrain;
using detail::Pair;

// ---------------------------------------------------------------------------

Pile::Pile(const PileDef& def) : impl_(std::make_unique<Impl>(def)) {}
Pile::~Pile() = default;
Pile::Pile(Pile&&) noexcept = default;
Pile& Pile::operator=(Pile&&) noexcept = default;

const PileDef& Pile::def() const { return impl_->def; }

int32_t Pile::add_grain(const GrainInit& g) {
    Impl& s = *impl_;
    const std::string idx = "grain " + std::to_string(s.n());
    for (const auto& [v, name] : {std::pair{g.x, "x"}, {g.z, "z"}, {g.vx, "vx"}, {g.vz, "vz"}, {g.omega, "omega"},
                                  {g.theta, "theta"}, {g.diameter, "diameter"}, {g.mass, "mass"}})
        require_finite(idx + "." + name, v);
    if (g.diameter < 0.0 || g.mass < 0.0)
        throw InvalidParameter(idx + (g.diameter < 0.0 ? ".diameter" : ".mass"),
                               format_value(g.diameter < 0.0 ? g.diameter : g.mass),
                               "> 0, or 0 for the pile's grain_diameter / grain_mass");
    const detail::GrainShape shape =
        g.diameter == 0.0 && g.mass == 0.0
            ? s.default_shape
            : detail::shape_of(g.diameter == 0.0 ? s.def.grain_diameter : g.diameter,
                               g.mass == 0.0 ? s.def.grain_mass : g.mass);
    if (shape.mass < s.smallest_mass) validate_time_step(s.def, shape.mass);
    const double R = shape.radius;
    if (g.x < R || g.x > s.def.box_width - R)
        throw InvalidParameter(idx + ".x", format_value(g.x),
                               "the grain inside the box, " + format_value(R) + " <= x <= " +
                                   format_value(s.def.box_width - R));
    if (g.z < s.box.z + R)
        throw InvalidParameter(idx + ".z", format_value(g.z), "the grain above the floor, z >= " + format_value(s.box.z + R));
    const int32_t slot = s.grains.add();
    s.grains.dyn[slot] = {g.x, g.z, g.vx, g.vz, g.omega, s.def.gravity_x * shape.mass, s.def.gravity_z * shape.mass, 0.0};
    s.grains.theta[slot] = g.theta;
    s.set_shape(slot, shape);
    s.broadphase.add(detail::tight_box(g.x, g.z, R));
    s.refresh_stay(slot);
    s.broadphase_dirty = true;
    s.candidates.invalidate();
    return slot;
}

int32_t Pile::grain_count() const { return impl_->n(); }

void Pile::step(int64_t steps) {
    Impl& s = *impl_;
    if (s.broadphase_dirty) s.update_pairs();
    if (steps <= 0) return;
    s.advance<false>(steps == 1);
    for (int64_t k = 1; k < steps; ++k) s.advance<true>(k == steps - 1);
    s.finish_kick();
}

void Pile::set_box_pulse(const BoxPulse& pulse) {
    if (!std::isfinite(pulse.amplitude) || !std::isfinite(pulse.start_time))
        throw InvalidParameter("box pulse", format_value(pulse.amplitude), "finite amplitude and start time");
    if (!(pulse.angular_frequency > 0.0))
        throw InvalidParameter("box pulse angular_frequency", format_value(pulse.angular_frequency), "> 0");
    impl_->pulse = pulse;
    impl_->box = pulse.at(impl_->time());
}
const BoxPulse& Pile::box_pulse() const { return impl_->pulse; }
int64_t Pile::step_count() const { return impl_->step; }
double Pile::time() const { return impl_->time(); }

GrainState Pile::grain(int32_t i) const {
    const Impl& s = *impl_;
    const int32_t k = s.grains.slot_of[i];
    const Impl::GrainDyn& d = s.grains.dyn[k];
    return {d.x, d.z, s.grains.theta[k], d.vx, d.vz, d.om};
}

void Pile::net_force(int32_t i, double& fx, double& fz, double& torque) const {
    const Impl::GrainDyn& d = impl_->grains.dyn[impl_->grains.slot_of[i]];
    fx = d.fx;
    fz = d.fz;
    torque = d.tq;
}

int32_t Pile::contact_count(int32_t i) const {
    const Impl& s = *impl_;
    const int32_t slot = s.grains.slot_of[i];
    int32_t c = 0;
    for (const Pair& p : s.candidates.pairs())
        if (p.touching && (p.i == slot || p.j == slot)) ++c;
    for (int k = 0; k < kWallsPerGrain; ++k) c += (s.grains.wall_touching[slot] >> k) & 1u;
    return c;
}

void Pile::set_contact_observer(ContactObserver* observer) { impl_->observer = observer; }

PileState::AnchorBox anchor_box(double x, double z, double radius) {
    const detail::FloatBox a = detail::tight_box(x, z, radius);
    return {a.lo_x, a.lo_z, a.hi_x, a.hi_z};
}

int32_t Pile::candidate_pair_count() const { return static_cast<int32_t>(impl_->live_pairs()); }
std::string Pile::validate_candidate_list() const { return impl_->candidates.broken_invariant(); }
int64_t Pile::broadphase_moves() const { return impl_->broadphase.moves(); }

}  // namespace arches
