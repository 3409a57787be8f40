// This build's arithmetic on a scenario, as one number (see arches/physics_fingerprint.h).
#include "arches/physics_fingerprint.h"

#include <cstdio>
#include <cstring>
#include <initializer_list>

#include "arches/box_motion.h"
#include "arches/chain.h"
#include "arches/errors.h"
#include "arches/scenario.h"
#include "arches/tapping.h"

namespace arches {
namespace {

constexpr int32_t kGrains = 64;
constexpr int64_t kSteps = 20000;  // per phase: the deposition's fall, then a tap

// Runs `runner` until its pile has taken `steps` more steps (a settled tap ends an
// advance early; the next one goes on), and returns the pile's state hash. A model
// that blows up (a SimulationFault: too soft a contact, too long a time step) is a
// model too: the hash is then the pile's where it stopped, and the run itself will
// report the fault with its tap and step.
uint64_t run_steps(PointRunner& runner, int64_t steps, bool& faulted) {
    const int64_t end = runner.pile().step_count() + steps;
    try {
        while (!runner.done() && runner.pile().step_count() < end) runner.advance(end - runner.pile().step_count());
    } catch (const SimulationFault&) {
        faulted = true;
        return ~runner.pile().state_hash();
    }
    return runner.pile().state_hash();
}

// One step of FNV-1a 64 over the 8 bytes of `w`, least significant first (the
// same on any byte order).
constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
void mix_word(uint64_t& h, uint64_t w) {
    for (int k = 0; k < 8; ++k) h = (h ^ ((w >> (8 * k)) & 0xffu)) * 0x100000001b3ULL;
}

}  // namespace

uint64_t physics_fingerprint(const Scenario& scenario) {
    PointDef def = scenario.chain_def({0, 0});
    def.start_configuration = nullptr;  // the model, not the external start's grains
    def.deposition.grain_count = kGrains;
    def.taps_discard = 0;
    def.taps_record = 1;
    PointRunner fall(def);
    fall.start_fresh();
    bool faulted = false;
    const uint64_t a = run_steps(fall, kSteps, faulted);
    uint64_t b = a;  // a pile that blew up is not tapped
    if (!faulted) {
        PointRunner tap(def);
        tap.start_from(fall.pile().save_state());
        b = run_steps(tap, kSteps, faulted);
    }
    // FNV-1a 64 over the two hashes' bytes, a's first.
    uint64_t h = kFnvOffset;
    for (const uint64_t w : {a, b}) mix_word(h, w);
    return h;
}

uint64_t box_motion_fingerprint(BoxTrigonometry trigonometry) {
    uint64_t h = kFnvOffset;
    auto mix = [&h](double v) {
        uint64_t w = 0;
        std::memcpy(&w, &v, sizeof w);
        mix_word(h, w);
    };
    constexpr double kStep = 1e-4;  // the paper's time step [sqrt(d/g)]
    for (int k = 0; k < 40; ++k) {
        // Pulses begun at unrelated times, so their phases w (t - t0) are unrelated too.
        const BoxPulse pulse = BoxPulse::tap(2.0 + 0.35 * k, 0.5 + 37.123456789 * k, M_PI / 2.0, 1.0, trigonometry);
        const int64_t steps = static_cast<int64_t>(pulse.duration() / kStep);
        for (int64_t n = 0; n <= steps; ++n) {
            const BoxKinematics b = pulse.at(pulse.start_time + static_cast<double>(n) * kStep);
            mix(b.z);
            mix(b.vz);
        }
    }
    return h;
}

std::string fingerprint_text(uint64_t fingerprint) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fingerprint));
    return buf;
}

}  // namespace arches
