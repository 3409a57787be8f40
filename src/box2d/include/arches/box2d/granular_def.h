// Definitions of a granular pile embedded in an application's b2World.
//
// Units: the world must use the reduced units of the rest of arches (length d,
// mass m, time sqrt(d/g)), so the application creates its world with gravity
// (0, -1). Box2D's own tolerances (linear slop 0.005, AABB margin 0.1) are then
// in grain diameters, which suits bodies of a few d.
#pragma once

#include <cstdint>

#include "arches/configuration.h"
#include "arches/contact_law.h"

namespace arches::box2d {

/// The grains and the law between them. Defaults are the paper's.
struct GranularDef {
    ContactLawDef contact_law;        ///< Eqs. (1)-(2) for grain-grain and grain-wall contacts
    double grain_diameter = 1.0;      ///< d [d]
    double grain_mass = 1.0;          ///< m [m]; inertia m d^2 / 8 (set exactly, not from a float density)
    double time_step = 1.0e-4;        ///< dt [sqrt(d/g)] given to b2World::Step by GranularPile::step
    int32_t velocity_iterations = 8;  ///< Box2D solver iterations, used by the application's bodies only [-]
    int32_t position_iterations = 3;  ///< [-]
    double max_overlap = 0.1;         ///< overlap that declares the run blown up [d]
    /// A grain-grain contact must last at least this many steps, checked when the
    /// pile is created (as PileDef does: validate(PileDef) on the same law, m and dt) [-].
    double min_steps_per_contact = 10.0;
    /// GranularPile::advance takes at most this many sub-steps in one frame and
    /// drops the rest (spiral-of-death guard, arches/box2d/game_loop.h) [-]. The
    /// default lets one frame cover 1 time unit of the soft preset (dt = 1e-3) or
    /// 0.1 of the paper's (dt = 1e-4); a 60 fps frame of either needs far fewer.
    int32_t max_substeps_per_frame = 1000;
};

/// Throws InvalidParameter naming the first bad field; time_step is refused
/// (with the bound) when a grain-grain contact would span fewer than
/// min_steps_per_contact steps, or more than 1e4.
void validate(const GranularDef& def);

/// `current` with `law`'s contact_law, time_step and max_overlap (a live switch of
/// law, GranularPile::set_contact_law and GrainField::set_contact_law); throws
/// InvalidParameter if law's grain_diameter or grain_mass differs from current's,
/// or if the result fails validate(GranularDef).
GranularDef adopt_law(const GranularDef& current, const GranularDef& law);

/// The classic box of the paper as three two-sided edges of zero skin radius on
/// one kinematic body (kinematic so that it can be tapped). The floor is the
/// segment z = 0, 0 <= x <= width; the side walls are x = 0 and x = width up to
/// wall_height. Their ids in contacts are kFloor, kLeftWall and kRightWall.
struct BoxDef {
    double width = 12.39;        ///< L [d]
    double wall_height = 60.0;   ///< length of the side walls [d] (the top is open)
    double floor_overhang = 0.0; ///< floor extended beyond the side walls on each side [d]
};

/// Initial state of one grain (same fields as arches::GrainInit).
struct GrainDef {
    double x = 0.0, z = 0.0;     ///< centre [d]
    double vx = 0.0, vz = 0.0;   ///< [sqrt(gd)]
    double omega = 0.0;          ///< [sqrt(g/d)], counter-clockwise
    double theta = 0.0;          ///< [rad]
    double diameter = 0.0;       ///< the grain's own [d]; 0: GranularDef::grain_diameter
    double mass = 0.0;           ///< the grain's own [m]; 0: GranularDef::grain_mass. I = m d^2 / 8
};

}  // namespace arches::box2d
