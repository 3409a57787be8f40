// What this build's arithmetic gives on a scenario, as one number, so that a run
// is resumed only by a build that computes what the build that began it did.
//
// "A resumed run equals an uninterrupted one" holds for the same arithmetic. A
// rebuild after the engine, the contact law, the deposition or the protocol changed
// its bits would continue each chain with other numbers than those it began with,
// and nothing in the outputs would show it. So `arches run` records this
// fingerprint in summary.json ("physics_fingerprint") and `--resume` computes it
// again and refuses a run whose recorded one differs (`--allow-other-physics`
// overrides; the new value is then recorded). A build that changed nothing the
// chains compute (docs, the report, the CLI, the analysis, which a run recomputes
// at its end) resumes as before.
//
// The fingerprint is the state hash (Pile::state_hash) of a small pile run with the
// scenario's own model: its contact law, time step, box width, size distribution,
// equilibrium rules and point 0's Gamma. 64 grains of its first chain's dilute
// deposition fall for 20 000 steps (free flight, first contacts, the equilibrium
// checks), then a tap begins from that pile and runs 20 000 steps (the box's pulse
// and the pile it throws); both hashes are mixed. About 2.6e6 particle-steps:
// tens of milliseconds (it includes four of the engine's spatial re-sorts, one per
// 10 000 steps). What it cannot see: code paths a 64-grain pile in 40 000 steps
// never takes (the end of a settle and the recorded tap, what only a large or a
// long-settled pile does), so it is a guard, not a proof.
#pragma once

#include <cstdint>
#include <string>

#include "arches/box_motion.h"

namespace arches {

struct Scenario;

/// The fingerprint of this build's arithmetic on `scenario` (see above).
uint64_t physics_fingerprint(const Scenario& scenario);

/// What this machine's maths library gives for the box's half-sine motion
/// (BoxPulse::at, through std::sin and std::cos), as one number: summary.json's
/// "box_motion_fingerprint", checked on --resume like the physics fingerprint.
///
/// Why a second number: the engine is built without -march=native and with
/// -ffp-contract=off, so its own arithmetic is the same on every x86-64 machine, but
/// glibc picks its sin and cos by the CPU (a variant built with FMA where the CPU
/// has FMA and AVX2). Measured on this project's machine (glibc 2.36): with FMA
/// masked (GLIBC_TUNABLES=glibc.cpu.hwcaps=-FMA), 176 of the 127 360 phases of 40
/// taps round differently, and a tapped pile's chain differs from its first tap on.
/// The physics fingerprint's dilute 64 grains hardly touch the box while it moves,
/// so they do not see this; these 40 pulses at the paper's frequency, every 1e-4,
/// do (a variant that differs as FMA's does goes unseen with probability e^-176).
/// About 2 ms. With `trigonometry` = portable (the scenario's /protocol/trigonometry)
/// the pulses use portable_sincos, and the number is the same on every machine:
/// 80cae8c94bc7af4d (pinned by tests/cli/test_physics_fingerprint.cpp).
uint64_t box_motion_fingerprint(BoxTrigonometry trigonometry);

/// As summary.json writes it: 16 lowercase hex digits.
std::string fingerprint_text(uint64_t fingerprint);

}  // namespace arches
