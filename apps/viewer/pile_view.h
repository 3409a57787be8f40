// Draws a Configuration as coloured triangles (gl_batch.h: no vertex limit):
// disks coloured by Tr sigma or by arch membership, arches as segments between the
// centres of grains joined by mutually stabilizing contacts, contact forces as
// lines whose width is proportional to F_n relative to the pile's mean contact
// force, and the application's boxes as polygons.
#pragma once

#include <box2d/box2d.h>
#include <imgui.h>

#include <vector>

#include "arches/configuration.h"
#include "gl_batch.h"
#include "view_transform.h"

namespace arches::viewer {

enum class ColourBy { StressTrace, ArchMembership };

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

/// Adds the pile to `batch` through `view`, the side walls drawn up to `wall_top`
/// [d]; updates `scale`.
void draw_pile(TriangleBatch& batch, const WorldToScreen& view, double wall_top, const Configuration& c,
               const std::vector<b2Body*>& boxes, const ViewOptions& options, ColourScale& scale);

/// An ImGui window with the colour legend: the ramp from 0 to scale.value, or the
/// arch palette.
void draw_legend(const ViewOptions& options, const ColourScale& scale);

}  // namespace arches::viewer
