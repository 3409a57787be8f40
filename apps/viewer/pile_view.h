// Draws a Configuration as coloured triangles (gl_batch.h: no vertex limit):
// disks coloured by Tr sigma or by arch membership, arches as segments between the
// centres of grains joined by mutually stabilizing contacts, contact forces as
// lines whose width is proportional to F_n relative to the pile's mean contact
// force, and the application's boxes as polygons. The pieces the fast path's
// scene draws too (field_scene.cpp: grains from bulk buffers, the container a
// chain) are public: grain colours, one disk, the bodies, the fit.
#pragma once

#include <box2d/box2d.h>
#include <imgui.h>

#include <vector>

#include "arches/arch_finder.h"
#include "arches/configuration.h"
#include "gl_batch.h"
#include "view_transform.h"

namespace arches::viewer {

enum class ColourBy { StressTrace, ArchMembership, Speed };

/// Speed drawn red [sqrt(gd)]: a Gamma = 4 tap throws the grains up at ~0.4.
constexpr double kSpeedScaleRed = 0.5;

struct ViewOptions {
    ColourBy colour = ColourBy::StressTrace;
    bool show_arches = true;
    bool show_forces = true;
    /// Line width of a contact carrying the pile's mean normal force, in grain
    /// radii [-]; a force k times the mean is k times wider, up to 0.8 R. Scaled to
    /// the pile's own pressure, so that N = 512 does not saturate every line.
    double force_width = 0.25;
};

/// The Tr sigma colour scale: red at `value` [mg/d], relaxed towards the 95th
/// percentile of the grains' Tr sigma by `rate` of the gap per frame (1/60: a time
/// constant of one second at 60 fps), so colours hold still during a tap instead
/// of jumping with each frame's maximum; `fixed` keeps the value.
struct ColourScale {
    double value = 0.0;  ///< [mg/d]; 0: take the first frame's percentile
    double rate = 1.0 / 60.0;  ///< [-] per frame
    bool fixed = false;
    void update(double target);
};

/// What the automatic fit shows: the box with half a grain of margin, up to one
/// grain above the highest grain or 1.5 d above the highest body (at least 4 d) [d].
WorldRect pile_extent(const Configuration& c, const std::vector<b2Body*>& boxes);
/// The same fit for a box of width `box_width` whose highest grain centre is at `top_z` [d].
WorldRect fit_extent(double box_width, double top_z, const std::vector<b2Body*>& boxes);

/// One colour per grain from per-grain values: Tr sigma [mg/d] (updates `scale`
/// towards their 95th percentile; grains without stress do not count), arch ids
/// (-1: none) or speeds [sqrt(gd)] (red at kSpeedScaleRed).
template <class Value>
std::vector<Rgba> grain_colours(ColourBy by, const std::vector<Value>& values, ColourScale& scale);

/// A disk of radius r [px] centred at (px, py) as triangles: a dark rim one pixel
/// wide when r >= 3 px, 8 to 24 segments by size (the bodies' circles).
void add_grain_disk(TriangleBatch& batch, float px, float py, float r, Rgba fill);

/// A grain on screen: centre [px], radius [px], colour.
struct ScreenDisk {
    float x, y, r;
    Rgba fill;
};
/// Grains as round points (TriangleBatch::add_round_point): a pass of dark rims one
/// pixel wide for disks of r >= 3 px, then a pass of fills, as add_grain_disk draws
/// one, with one vertex a disk and pass.
void add_grain_points(TriangleBatch& batch, const std::vector<ScreenDisk>& disks);

/// The application's bodies: polygon fixtures filled with a light outline, edges
/// and chains (a container) as wall-coloured segments, circles as disks.
void draw_bodies(TriangleBatch& batch, const WorldToScreen& view, const std::vector<b2Body*>& bodies);

/// Adds the pile to `batch` through `view`, the side walls drawn up to `wall_top`
/// [d]; updates `scale`.
void draw_pile(TriangleBatch& batch, const WorldToScreen& view, double wall_top, const Configuration& c,
               const std::vector<b2Body*>& boxes, const ViewOptions& options, ColourScale& scale);

/// Over the grains: each contact's normal force as a line whose width is
/// options.force_width R at the mean F_n (show_forces), and the arches' mutually
/// stabilizing contacts as yellow segments (show_arches). R is the mean grain
/// radius on screen [px]; each disk is drawn at its own.
void draw_contact_overlays(TriangleBatch& batch, const WorldToScreen& view, const Configuration& c,
                           const ArchStructure& arches, const ViewOptions& options);

/// An ImGui window with the colour legend: the ramp from 0 to scale.value, or the
/// arch palette.
void draw_legend(const ViewOptions& options, const ColourScale& scale);

}  // namespace arches::viewer
