// The per-Gamma-point tapping protocol as a resumable state machine.
#include <algorithm>
#include <cmath>

#include "arches/bond_order.h"
#include "arches/box_motion.h"
#include "arches/errors.h"
#include "arches/tapping.h"
#include "arches/wall_loads.h"

namespace arches {
namespace {

// Steps the tap's pulse must span at least [-].
constexpr double kMinStepsPerPulse = 10.0;
// Steps of the longest settle: 2^53, so that step counts are exact in a double [-].
constexpr double kMaxSettleSteps = 9007199254740992.0;

}  // namespace

void validate(const PointDef& def) {
    validate(def.pile);
    validate(def.deposition);
    validate(def.equilibrium);
    validate(def.bond_order);
    if (!(def.gamma >= 0.0 && std::isfinite(def.gamma)))
        throw InvalidParameter("protocol.gamma", format_value(def.gamma), "a finite Gamma >= 0");
    if (!(def.frequency > 0.0 && std::isfinite(def.frequency)))
        throw InvalidParameter("protocol.frequency", format_value(def.frequency), "a finite nu > 0");
    if (def.taps_discard < 0)
        throw InvalidParameter("protocol.taps_discard", std::to_string(def.taps_discard), "an integer >= 0");
    if (def.taps_record < 1)
        throw InvalidParameter("protocol.taps_record", std::to_string(def.taps_record), "an integer >= 1");
    // The tap, a half sine of 1/(2 nu) (begin_tap), must end early enough for the
    // pile to settle before the cap: checks begin once the box is at rest, and the
    // criterion must then hold for a window.
    const EquilibriumDef& eq = def.equilibrium;
    const double dt = def.pile.time_step;
    const BoxPulse pulse = BoxPulse::tap(def.gamma, 0.0, def.frequency);
    const double t_pulse = pulse.duration();
    if (!(t_pulse + eq.window <= eq.max_settle_time)) {
        const double room = eq.max_settle_time - eq.window;  // >= 0 (validate(EquilibriumDef))
        if (!(t_pulse <= eq.max_settle_time) && room > 0.0)
            throw InvalidParameter("protocol.frequency", format_value(def.frequency),
                                   ">= " + format_value(1.0 / (2.0 * room)) + " so that the tap's pulse 1/(2 nu) = " +
                                       format_value(t_pulse) + " and equilibrium.window = " + format_value(eq.window) +
                                       " fit in equilibrium.max_settle_time = " + format_value(eq.max_settle_time) +
                                       " (a tap that outlasts it can never settle)");
        throw InvalidParameter("equilibrium.max_settle_time", format_value(eq.max_settle_time),
                               ">= " + format_value(t_pulse + eq.window) + " = the tap's pulse 1/(2 nu) = " +
                                   format_value(t_pulse) + " + equilibrium.window = " + format_value(eq.window) +
                                   ", so that a tap can settle");
    }
    if (!(t_pulse >= kMinStepsPerPulse * dt))
        throw InvalidParameter("protocol.frequency", format_value(def.frequency),
                               "<= " + format_value(1.0 / (2.0 * kMinStepsPerPulse * dt)) +
                                   " so that the tap's pulse 1/(2 nu) = " + format_value(t_pulse) + " spans at least " +
                                   format_value(kMinStepsPerPulse) + " steps of system.time_step = " + format_value(dt));
    if (!std::isfinite(pulse.amplitude))
        throw InvalidParameter("protocol.gamma", format_value(def.gamma),
                               "a Gamma whose tap amplitude Gamma g / (2 pi nu)^2 is finite (nu = " +
                                   format_value(def.frequency) + ")");
    // The settle's step counts (EquilibriumDetector) must be exact integers.
    if (!(eq.max_settle_time / dt <= kMaxSettleSteps))
        throw InvalidParameter("equilibrium.max_settle_time", format_value(eq.max_settle_time),
                               "<= " + format_value(kMaxSettleSteps * dt) + " so that a settle takes at most 2^53 steps of "
                                   "system.time_step = " + format_value(dt));
}

PointRunner::PointRunner(const PointDef& def)
    : def_(def), pile_(std::make_unique<Pile>(def.pile)), detector_(def.equilibrium, def.pile.time_step) {
    validate(def);
    pile_->set_contact_observer(&detector_);
}

PointRunner::~PointRunner() {
    if (pile_) pile_->set_contact_observer(nullptr);
}

void PointRunner::start_fresh() {
    if (def_.start_configuration)
        place_configuration(*pile_, *def_.start_configuration, "the external start");
    else
        deposit_dilute(*pile_, def_.deposition);
    position_ = Position{};
    position_.births_at_start = pile_->stats().births_total;
    position_.deaths_at_start = pile_->stats().deaths_total;
    detector_.begin(pile_->step_count(), pile_->step_count());
    position_.detector = detector_.state();
}

void PointRunner::start_from(const PileState& state) {
    pile_->restore_state(state);
    begin_tap(1);
}

void PointRunner::resume(const PileState& state, const Position& position) {
    pile_->restore_state(state);
    position_ = position;
    detector_.set_state(position.detector);
    // finish_tap ended the chain at its last tap (done, box pulse cleared); a
    // longer chain would have begun the next one there instead, from the same pile.
    if (position_.done && position_.tap < total_taps()) begin_tap(position_.tap + 1);
}

int64_t PointRunner::steps_into_tap() const { return pile_->step_count() - position_.detector.start_step; }

void PointRunner::begin_tap(int32_t tap) {
    const PileStats s = pile_->stats();
    position_.tap = tap;
    position_.done = false;
    position_.births_at_start = s.births_total;
    position_.deaths_at_start = s.deaths_total;
    const double dt = def_.pile.time_step;
    const BoxPulse pulse = BoxPulse::tap(def_.gamma, pile_->time(), def_.frequency, 1.0, def_.trigonometry);
    pile_->set_box_pulse(pulse);
    // Checks begin once the box is back at rest: ceil(pulse duration / dt) steps.
    const int64_t pulse_steps = static_cast<int64_t>(std::ceil(pulse.duration() / dt));
    detector_.begin(pile_->step_count(), pile_->step_count() + pulse_steps);
    position_.detector = detector_.state();
}

void PointRunner::finish_tap(bool capped) {
    last_config_ = pile_->configuration();
    const PileStats s = pile_->stats();
    const EquilibriumCheck& c = detector_.last_check();
    const PackingFraction p = measure_packing_fraction(last_config_, def_.packing);
    TapRecord r;
    r.tap = position_.tap;
    r.recorded = position_.tap > def_.taps_discard;
    r.capped = capped;
    r.start_step = position_.detector.start_step;
    r.settle_steps = pile_->step_count() - r.start_step;
    r.settle_time = static_cast<double>(r.settle_steps) * def_.pile.time_step;
    r.phi = p.phi;
    r.kinetic_energy = s.kinetic_energy;
    r.centre_of_mass_z = p.centre_of_mass_z - last_config_.box_z;
    r.column_height = p.column_height;
    r.contacts = s.contacts;
    r.wall_contacts = s.wall_contacts;
    r.mean_coordination =
        (2.0 * (s.contacts - s.wall_contacts) + s.wall_contacts) / std::max<double>(1.0, s.grains);
    r.rattlers = c.rattlers;
    r.sliding_contacts = s.sliding_contacts;
    r.births = s.births_total - position_.births_at_start;
    r.deaths = s.deaths_total - position_.deaths_at_start;
    double sum_fn = 0.0;
    for (const ContactState& k : last_config_.contacts) {
        if (k.formed_step < r.start_step) ++r.contacts_kept;
        sum_fn += k.normal_force;
    }
    r.mean_normal_force = last_config_.contacts.empty() ? 0.0 : sum_fn / last_config_.contacts.size();
    r.max_net_force = c.max_net_force;
    r.max_speed = c.max_speed;
    r.max_overlap = s.max_overlap;
    const BondOrderSummary order = measure_bond_order(last_config_, def_.bond_order, p.slab_bottom, p.slab_top);
    r.psi6 = order.mean_modulus;
    r.crystalline_fraction = order.crystalline_fraction;
    const WallLoads loads = measure_wall_loads(last_config_);
    r.floor_normal = loads.floor.normal;
    r.floor_shear = loads.floor.shear;
    r.left_wall_normal = loads.left.normal;
    r.left_wall_shear = loads.left.shear;
    r.right_wall_normal = loads.right.normal;
    r.right_wall_shear = loads.right.shear;
    last_record_ = r;
    if (position_.tap >= total_taps()) {
        position_.done = true;
        pile_->set_box_pulse(BoxPulse{});
    } else {
        begin_tap(position_.tap + 1);
    }
}

bool PointRunner::advance(int64_t max_steps) {
    if (position_.done) return false;
    int64_t budget = std::max<int64_t>(max_steps, 1);
    while (budget > 0) {
        const int64_t chunk = detector_.steps_per_check();
        try {
            pile_->step(chunk);
        } catch (const SimulationFault& e) {
            throw SimulationFault("tap " + std::to_string(position_.tap) + ", step " +
                                  std::to_string(pile_->step_count()) + ": " + e.what());
        }
        budget -= chunk;
        const SettleOutcome o = detector_.evaluate(*pile_);
        position_.detector = detector_.state();
        if (o != SettleOutcome::Settling) {
            finish_tap(o == SettleOutcome::Capped);
            return true;
        }
    }
    return false;
}

}  // namespace arches
