// The contact-based equilibrium detector (criterion in arches/equilibrium.h).
#include "arches/equilibrium.h"

#include <algorithm>
#include <cmath>

#include "arches/errors.h"

namespace arches {

void validate(const EquilibriumDef& d) {
    require_positive("equilibrium.window", d.window);
    require_positive("equilibrium.check_interval", d.check_interval);
    require_positive("equilibrium.max_net_force", d.max_net_force);
    require_positive("equilibrium.max_speed", d.max_speed);
    require_positive("equilibrium.max_settle_time", d.max_settle_time);
    if (d.min_contacts < 0 || d.min_contacts > 6)
        throw InvalidParameter("equilibrium.min_contacts", std::to_string(d.min_contacts), "0 <= n <= 6");
    if (!(d.min_bearing_force >= 0.0 && std::isfinite(d.min_bearing_force)))
        throw InvalidParameter("equilibrium.min_bearing_force", format_value(d.min_bearing_force), "a finite F >= 0 [mg]");
    if (!(d.max_kinetic_energy >= 0.0 && std::isfinite(d.max_kinetic_energy)))
        throw InvalidParameter("equilibrium.max_kinetic_energy", format_value(d.max_kinetic_energy),
                               "a finite KE/N >= 0 [mgd] (0: no kinetic-energy condition)");
    if (!(d.max_rattler_fraction >= 0.0 && d.max_rattler_fraction <= 1.0))
        throw InvalidParameter("equilibrium.max_rattler_fraction", format_value(d.max_rattler_fraction),
                               "0 <= f <= 1");
    if (d.window < d.check_interval)
        throw InvalidParameter("equilibrium.window", format_value(d.window),
                               "at least equilibrium.check_interval = " + format_value(d.check_interval));
    if (d.max_settle_time < d.window)
        throw InvalidParameter("equilibrium.max_settle_time", format_value(d.max_settle_time),
                               "at least equilibrium.window = " + format_value(d.window));
}

EquilibriumDetector::EquilibriumDetector(const EquilibriumDef& def, double time_step) : def_(def) {
    validate(def);
    steps_per_check_ = std::max<int64_t>(1, std::llround(def.check_interval / time_step));
    window_steps_ = std::max<int64_t>(1, std::llround(def.window / time_step));
    cap_steps_ = std::max<int64_t>(1, std::llround(def.max_settle_time / time_step));
}

void EquilibriumDetector::begin(int64_t step, int64_t earliest_step) {
    state_ = State{};
    state_.start_step = step;
    state_.earliest_step = earliest_step;
    pending_.clear();
    last_ = EquilibriumCheck{};
}

void EquilibriumDetector::set_state(const State& s) {
    state_ = s;
    pending_.clear();
}

void EquilibriumDetector::on_contact_event(const ContactEvent& event) { pending_.push_back(event); }

namespace {

// A contact bears load if it pushes harder than min_bearing_force (0: every touching contact).
bool bears_load(const ContactState& c, double min_bearing_force) {
    return min_bearing_force <= 0.0 || c.normal_force > min_bearing_force;
}

}  // namespace

std::vector<bool> EquilibriumDetector::rattlers(const Configuration& config, int32_t min_contacts,
                                                double min_bearing_force) {
    std::vector<int32_t> count(config.grains.size(), 0);
    for (const ContactState& c : config.contacts) {
        if (!bears_load(c, min_bearing_force)) continue;
        ++count[static_cast<size_t>(c.i)];
        if (!is_wall(c.j)) ++count[static_cast<size_t>(c.j)];
    }
    std::vector<bool> r(count.size());
    for (size_t k = 0; k < count.size(); ++k) r[k] = count[k] < min_contacts;
    return r;
}

SettleOutcome EquilibriumDetector::evaluate(const Pile& pile) { return evaluate(pile, pile.configuration()); }

SettleOutcome EquilibriumDetector::evaluate(const Pile& pile, const Configuration& config) {
    const int64_t step = pile.step_count();
    ++state_.checks;
    const std::vector<bool> rattler = rattlers(config, def_.min_contacts, def_.min_bearing_force);

    EquilibriumCheck c;
    for (bool r : rattler) c.rattlers += r ? 1 : 0;
    auto load_bearing = [&](int32_t id) { return is_wall(id) || !rattler[static_cast<size_t>(id)]; };
    // A contact counts when every grain on it bears load at this check: a rattler
    // bouncing between the floor and a neighbour does not hold the pile back.
    for (const ContactEvent& e : pending_)
        if (load_bearing(e.i) && load_bearing(e.j)) ++c.contact_changes;
    pending_.clear();
    for (const ContactState& k : config.contacts)
        if (k.sliding && bears_load(k, def_.min_bearing_force) && load_bearing(k.i) && load_bearing(k.j))
            ++c.sliding_contacts;
    double kinetic = 0.0;
    for (int32_t i = 0; i < static_cast<int32_t>(config.grains.size()); ++i) {
        const GrainState& g = config.grains[static_cast<size_t>(i)];
        const double mass = mass_of(config, static_cast<size_t>(i)), diameter = diameter_of(config, static_cast<size_t>(i));
        const double radius = 0.5 * diameter, inertia = mass * diameter * diameter / 8.0;  // m r^2 / 2
        kinetic += 0.5 * mass * (g.vx * g.vx + g.vz * g.vz) + 0.5 * inertia * g.omega * g.omega;
        if (rattler[static_cast<size_t>(i)]) continue;
        double fx, fz, torque;
        pile.net_force(i, fx, fz, torque);
        c.max_net_force = std::max(c.max_net_force, std::hypot(fx, fz));
        const double speed = std::max(std::hypot(g.vx, g.vz), radius * std::fabs(g.omega));
        if (c.fastest_grain < 0 || speed > c.max_speed) {
            c.max_speed = speed;
            c.fastest_grain = i;
        }
    }
    const double n = std::max<double>(1.0, static_cast<double>(config.grains.size()));
    c.kinetic_energy = kinetic / n;
    c.quiet = step >= state_.earliest_step && c.max_net_force < def_.max_net_force &&
              (!def_.require_at_rest || c.max_speed < def_.max_speed) &&
              (!def_.require_no_sliding || c.sliding_contacts == 0) &&
              (!def_.require_stable_contacts || c.contact_changes == 0) &&
              c.rattlers <= def_.max_rattler_fraction * n &&
              (def_.max_kinetic_energy <= 0.0 || c.kinetic_energy < def_.max_kinetic_energy);
    last_ = c;

    if (!c.quiet) {
        state_.quiet_since_step = -1;
    } else {
        // The stretch starts at its first quiet check (conservative by one interval).
        if (state_.quiet_since_step < 0) state_.quiet_since_step = step;
        if (step - state_.quiet_since_step >= window_steps_) return SettleOutcome::Equilibrium;
    }
    if (step - state_.start_step >= cap_steps_) return SettleOutcome::Capped;
    return SettleOutcome::Settling;
}

}  // namespace arches
