// One Gamma point of the tapping protocol: deposit (or continue a pile), then
// tap -> settle to mechanical equilibrium -> sample, taps_discard + taps_record
// times. A tap moves the whole box along z(t) = A sin(2 pi nu (t - t0)) for
// 0 <= t - t0 <= 1/(2 nu), A = Gamma g / (2 pi nu)^2 (arches/box_motion.h).
//
// PointRunner is a resumable state machine: it advances in whole equilibrium
// checks, and between two calls its Position plus the pile's PileState are all
// that is needed to continue bit for bit (the checkpoint stores exactly these).
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>

#include "arches/bond_order.h"
#include "arches/box_motion.h"
#include "arches/chain.h"
#include "arches/equilibrium.h"
#include "arches/packing_fraction.h"
#include "arches/pile.h"
#include "arches/scene.h"

namespace arches {

struct PointDef {
    PileDef pile;                      ///< model and box (paper defaults, N = 512 width)
    DepositionDef deposition;          ///< the fresh dilute start (grain count, seed)
    /// An external static start instead of the dilute deposition (scenario
    /// /deposition/start = "file"), validated against the pile; nullptr: deposit.
    std::shared_ptr<const Configuration> start_configuration;
    EquilibriumDef equilibrium;        ///< when a tap has settled
    PackingFractionDef packing;        ///< the phi slab
    BondOrderDef bond_order;           ///< psi6 of the grains in the phi slab (per-tap table)
    double gamma = 5.0;                ///< tap intensity Gamma = A (2 pi nu)^2 / g [-]
    double frequency = M_PI / 2.0;     ///< nu [sqrt(g/d)]
    /// How the tap's sin and cos are evaluated (arches/box_motion.h): libm, the
    /// published studies' bits, or portable, the same bits on every machine.
    BoxTrigonometry trigonometry = BoxTrigonometry::libm;
    int32_t taps_discard = 500;        ///< taps before the steady state is sampled [-]
    int32_t taps_record = 500;         ///< sampled taps [-]
};
void validate(const PointDef& def);

/// One row of the per-tap table (docs/outputs.md). Tap 0 is the deposition.
struct TapRecord {
    int32_t tap = 0;
    bool recorded = false;            ///< a steady-state sample (tap > taps_discard)
    bool capped = false;              ///< settling hit max_settle_time
    int64_t start_step = 0;           ///< step at which the tap began
    int64_t settle_steps = 0;         ///< steps from the tap's start to equilibrium (or the cap)
    double settle_time = 0.0;         ///< settle_steps x dt [sqrt(d/g)]
    double phi = 0.0;                 ///< slab packing fraction [-]
    double kinetic_energy = 0.0;      ///< total [mgd]
    double centre_of_mass_z = 0.0;    ///< above the floor [d]
    double column_height = 0.0;       ///< floor to highest grain top [d]
    int32_t contacts = 0;             ///< touching contacts, grains + walls
    int32_t wall_contacts = 0;
    double mean_coordination = 0.0;   ///< (2 grain-grain + wall contacts) / N [-]
    int32_t rattlers = 0;             ///< grains with < min_contacts contacts
    int32_t sliding_contacts = 0;     ///< at the Coulomb limit (all contacts)
    int64_t births = 0;               ///< contacts created during this tap
    int64_t deaths = 0;               ///< contacts destroyed during this tap
    int32_t contacts_kept = 0;        ///< contacts at equilibrium that predate this tap
    double max_net_force = 0.0;       ///< over load-bearing grains [mg]
    double max_speed = 0.0;           ///< over load-bearing grains [sqrt(gd)]
    double max_overlap = 0.0;         ///< [d]
    double mean_normal_force = 0.0;   ///< over all contacts [mg]
    // Crystallization order in the phi slab (arches/bond_order.h).
    double psi6 = 0.0;                ///< mean |psi6| of the grains in the phi slab [-]
    double crystalline_fraction = 0.0;///< of those grains, |psi6| above the threshold [-]
    // What the grains exert on the box (arches/wall_loads.h): normal loads are
    // compressive positive, shears along +x (floor) and +z (side walls).
    double floor_normal = 0.0;        ///< [mg]
    double floor_shear = 0.0;         ///< [mg]
    double left_wall_normal = 0.0;    ///< [mg]
    double left_wall_shear = 0.0;     ///< [mg], < 0 when the wall holds grains up
    double right_wall_normal = 0.0;   ///< [mg]
    double right_wall_shear = 0.0;    ///< [mg], < 0 when the wall holds grains up
};

/// Receives every recorded static configuration (the arch analysis plugs in here).
class RecordedTapObserver {
public:
    virtual ~RecordedTapObserver() = default;
    /// `chain` is the sweep's chain (Gamma point and replica), `tap` the tap number (1-based).
    virtual void on_recorded_tap(const ChainId& chain, int tap, const Configuration& config) = 0;
};

class PointRunner {
public:
    /// Where the protocol stands (checkpoint content besides the pile).
    struct Position {
        int32_t tap = 0;                 ///< tap being settled (0 = deposition)
        bool done = false;               ///< the last tap has settled
        int64_t births_at_start = 0;     ///< pile birth counter when the tap began
        int64_t deaths_at_start = 0;
        EquilibriumDetector::State detector;
    };

    explicit PointRunner(const PointDef& def);
    ~PointRunner();
    PointRunner(const PointRunner&) = delete;
    PointRunner& operator=(const PointRunner&) = delete;

    /// Fresh dilute deposition, or the external start configuration placed in
    /// the box; tap 0 (its settle) begins.
    void start_fresh();
    /// Continues an existing pile (e.g. the previous Gamma point's); tap 1 begins.
    void start_from(const PileState& state);
    /// Restores a checkpoint. A chain that finished at fewer taps than this
    /// PointDef asks for (its taps_record was raised: `arches run --extend`)
    /// begins its next tap, exactly as a chain planned that long would have at
    /// the end of the same tap.
    void resume(const PileState& state, const Position& position);

    /// Advances at least one equilibrium check and at most ~max_steps steps
    /// (whole checks). Returns true when a tap has settled: last_record() and
    /// last_configuration() then hold it, and the next tap has already begun
    /// (or done() is true). A SimulationFault names the tap and step.
    bool advance(int64_t max_steps);

    bool done() const { return position_.done; }
    const Position& position() const { return position_; }
    const TapRecord& last_record() const { return last_record_; }
    const Configuration& last_configuration() const { return last_config_; }
    const Pile& pile() const { return *pile_; }
    const PointDef& def() const { return def_; }
    int32_t total_taps() const { return def_.taps_discard + def_.taps_record; }
    /// Steps the current tap has run [steps].
    int64_t steps_into_tap() const;

private:
    void begin_tap(int32_t tap);
    void finish_tap(bool capped);

    PointDef def_;
    std::unique_ptr<Pile> pile_;
    EquilibriumDetector detector_;
    Position position_;
    TapRecord last_record_;
    Configuration last_config_;
};

}  // namespace arches
