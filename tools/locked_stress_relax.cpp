// Paired relaxation of the wall loads (docs/model.md, "Wall loads and locked-in stress at strong
// taps"): the default-criterion chain of taps at one Gamma from a start file (as
// tools/cross_validate.py runs it); after every settled tap a copy of the pile, with its full
// state (tangential springs included), keeps settling under the strict criterion (window 2,
// max net force 1e-4 mg, max speed 1e-5 sqrt(gd)) and then for EXTRA more time units with the
// box at rest. The base trajectory is not touched, so each row compares the same packing: do
// the wall loads that the default criterion accepts still relax?
//
// Build: cmake --build build --target arches_locked_stress_relax (built by default)
// Run:   nice -n 10 build/bin/arches_locked_stress_relax START.data [gamma=15.39] [taps=20] [extra=20]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "arches/equilibrium.h"
#include "arches/packing_fraction.h"
#include "arches/start_configuration.h"
#include "arches/tapping.h"
#include "arches/wall_loads.h"

using namespace arches;

namespace {

void print_loads(const Configuration& c, const PackingFractionDef& pf) {
    const WallLoads w = measure_wall_loads(c);
    std::printf(",%.10f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f", measure_packing_fraction(c, pf).phi, w.floor.normal,
                w.left.normal, w.right.normal, w.left.shear, w.right.shear, w.floor.shear);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s START.data [gamma=15.39] [taps=20] [extra=20]\n", argv[0]);
        return 2;
    }
    PointDef def;  // paper N = 512, L = 12.39, default criterion
    def.taps_discard = 0;
    def.gamma = argc > 2 ? std::atof(argv[2]) : 15.39;
    def.taps_record = argc > 3 ? std::atoi(argv[3]) : 20;
    const double extra = argc > 4 ? std::atof(argv[4]) : 20.0;
    def.start_configuration = std::make_shared<const Configuration>(load_start_configuration(argv[1], -1, def.pile));
    EquilibriumDef strict = def.equilibrium;
    strict.window = 2.0;
    strict.max_net_force = 1.0e-4;
    strict.max_speed = 1.0e-5;
    PointRunner runner(def);
    runner.start_fresh();
    std::printf("tap,settle_time,phi,floor_normal,left_wall_normal,right_wall_normal,left_wall_shear,"
                "right_wall_shear,floor_shear,strict_extra_time,strict_capped,phi_strict,floor_normal_strict,"
                "left_wall_normal_strict,right_wall_normal_strict,left_wall_shear_strict,right_wall_shear_strict,"
                "floor_shear_strict,phi_relaxed,floor_normal_relaxed,left_wall_normal_relaxed,"
                "right_wall_normal_relaxed,left_wall_shear_relaxed,right_wall_shear_relaxed,floor_shear_relaxed,"
                "max_net_force_relaxed,births_relaxed,deaths_relaxed\n");
    while (!runner.done()) {
        if (!runner.advance(1 << 30)) continue;
        const TapRecord r = runner.last_record();
        // The settled state is the runner's pile before the next pulse moved anything.
        Pile copy(def.pile);
        PileState s = runner.pile().save_state();
        s.pulse = BoxPulse{};  // the runner already armed the next tap's pulse
        copy.restore_state(s);
        std::printf("%d,%.4f", r.tap, r.settle_time);
        print_loads(runner.last_configuration(), def.packing);
        EquilibriumDetector det(strict, def.pile.time_step);
        copy.set_contact_observer(&det);
        det.begin(copy.step_count(), copy.step_count());
        const PileStats before = copy.stats();
        SettleOutcome o = SettleOutcome::Settling;
        while (o == SettleOutcome::Settling) {
            copy.step(det.steps_per_check());
            o = det.evaluate(copy);
        }
        copy.set_contact_observer(nullptr);
        std::printf(",%.4f,%d", (copy.step_count() - s.step) * def.pile.time_step,
                    o == SettleOutcome::Capped ? 1 : 0);
        print_loads(copy.configuration(), def.packing);
        copy.step(static_cast<int64_t>(extra / def.pile.time_step + 0.5));
        print_loads(copy.configuration(), def.packing);
        double worst = 0.0;
        const std::vector<bool> rattler = EquilibriumDetector::rattlers(copy.configuration(), 2);
        for (int32_t i = 0; i < static_cast<int32_t>(rattler.size()); ++i) {
            if (rattler[static_cast<size_t>(i)]) continue;
            double fx, fz, torque;
            copy.net_force(i, fx, fz, torque);
            worst = std::max(worst, std::hypot(fx, fz));
        }
        const PileStats after = copy.stats();
        std::printf(",%.3e,%lld,%lld\n", worst, static_cast<long long>(after.births_total - before.births_total),
                    static_cast<long long>(after.deaths_total - before.deaths_total));
        std::fflush(stdout);
    }
    return 0;
}
