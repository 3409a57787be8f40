// Mechanical equilibrium after a tap, decided contact by contact.
//
// The paper defines equilibrium "via the stability of each particle-particle
// contact" and gives no thresholds. Our criterion (docs/equilibrium.md), checked
// every `check_interval`, must hold continuously for `window`:
//   1. no contact between load-bearing grains is created or destroyed,
//   2. no contact between load-bearing grains is at the Coulomb limit,
//   3. every load-bearing grain has |net force| < max_net_force and, if
//      require_at_rest, speed (|v| and R|omega|) < max_speed,
//   4. at most max_rattler_fraction of the grains are rattlers,
//   5. (if max_kinetic_energy > 0) the kinetic energy per grain, over all
//      grains, is below max_kinetic_energy.
// A "rattler" has fewer than `min_contacts` bearing contacts: touching contacts
// whose normal force exceeds `min_bearing_force` (with 0, every touching
// contact). Rattlers are excluded from 1-3 because a disk rolling on the floor
// under an arch never stops (nothing damps rolling; notes section 2.3), and with
// min_bearing_force > 0 so is a grain that rolls on contacts carrying almost no
// force; condition 2 then also ignores contacts that bear less than
// min_bearing_force. Condition 4 stops a pile in free flight (every grain a
// rattler) from looking static. The speed condition is off by default: a
// cluster that rolls without sliding (its contacts stable, its forces balanced)
// never stops either, and no bearing threshold makes its grains rattlers
// (docs/equilibrium.md). Settling is capped at max_settle_time; a capped
// tap is reported, never silently accepted.
//
// The detector is a ContactObserver (it counts births and deaths between checks)
// and a resumable state machine: its State, saved at a check boundary, continues
// the decision bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include "arches/chronology.h"
#include "arches/configuration.h"
#include "arches/pile.h"

namespace arches {

// Defaults chosen by the study of docs/equilibrium.md ("Decision"); before it,
// require_at_rest was true.
struct EquilibriumDef {
    double window = 1.0;                ///< all conditions hold this long [sqrt(d/g)]
    double check_interval = 0.01;       ///< time between checks [sqrt(d/g)]
    double max_net_force = 1.0e-3;      ///< on a load-bearing grain, gravity included [mg]
    double max_speed = 1.0e-4;          ///< |v| and R|omega| of a load-bearing grain [sqrt(gd)]
    bool require_no_sliding = true;     ///< no load-bearing contact at the Coulomb limit
    bool require_stable_contacts = true;///< no load-bearing contact born or dead in the window
    bool require_at_rest = false;       ///< load-bearing grains slower than max_speed (false: steady rolling allowed)
    int32_t min_contacts = 2;           ///< fewer bearing contacts = rattler [-]
    double min_bearing_force = 0.0;     ///< a contact bears load if F_n > this; 0: every touching contact [mg]
    double max_rattler_fraction = 0.1;  ///< rattlers / N allowed at equilibrium [-]
    double max_kinetic_energy = 0.0;    ///< KE / N over all grains must be below this; 0: no such condition [mgd]
    double max_settle_time = 100.0;     ///< cap on one settle, from the tap's start [sqrt(d/g)]
};
void validate(const EquilibriumDef& def);

/// What one check measured (also the per-tap diagnostics at equilibrium).
struct EquilibriumCheck {
    bool quiet = false;            ///< conditions 1-4 all hold at this check
    int32_t rattlers = 0;
    int32_t sliding_contacts = 0;  ///< between load-bearing grains
    int32_t contact_changes = 0;   ///< counted births + deaths since the previous check
    double max_net_force = 0.0;    ///< over load-bearing grains [mg]
    double max_speed = 0.0;        ///< over load-bearing grains [sqrt(gd)]
    double kinetic_energy = 0.0;   ///< KE / N over all grains [mgd]
    int32_t fastest_grain = -1;    ///< the load-bearing grain of max_speed (-1: none)
};

enum class SettleOutcome : uint8_t { Settling = 0, Equilibrium = 1, Capped = 2 };

class EquilibriumDetector : public ContactObserver {
public:
    /// Checkpointable state (valid at a check boundary).
    struct State {
        int64_t start_step = 0;        ///< step at which the settle (tap) began
        int64_t earliest_step = 0;     ///< checks before this step are skipped (the pulse)
        int64_t quiet_since_step = -1; ///< first step of the current quiet stretch, -1 if none
        int64_t checks = 0;
    };

    EquilibriumDetector(const EquilibriumDef& def, double time_step);

    /// Starts a settle at `step`; checks begin at `earliest_step` (after the pulse).
    void begin(int64_t step, int64_t earliest_step);
    /// Steps the pile should advance before the next evaluate() [steps].
    int64_t steps_per_check() const { return steps_per_check_; }
    /// Evaluates the criterion on the pile's current state; returns the outcome.
    SettleOutcome evaluate(const Pile& pile);
    /// The same, with `config` = pile.configuration() taken by the caller (several
    /// detectors watching one pile share one snapshot); same result, same bits.
    SettleOutcome evaluate(const Pile& pile, const Configuration& config);
    const EquilibriumCheck& last_check() const { return last_; }

    State state() const { return state_; }
    void set_state(const State& s);

    void on_contact_event(const ContactEvent& event) override;

    /// The per-grain classification used by the detector: true = rattler (fewer than
    /// min_contacts contacts with F_n > min_bearing_force, or any touching contact if it is 0).
    static std::vector<bool> rattlers(const Configuration& config, int32_t min_contacts,
                                      double min_bearing_force = 0.0);
    const EquilibriumDef& def() const { return def_; }

private:
    EquilibriumDef def_;
    int64_t steps_per_check_;
    int64_t window_steps_;
    int64_t cap_steps_;
    State state_;
    EquilibriumCheck last_;
    std::vector<ContactEvent> pending_;  ///< events since the last check (empty at a boundary)
};

}  // namespace arches
