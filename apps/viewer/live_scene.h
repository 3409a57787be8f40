// What the viewer's frame loop needs of a live scene, whichever path simulates
// it: the PreSolve path (demo_scene.h: every grain a b2Body, GranularPile) or the
// fast path (field_scene.h: the grains in a GrainField beside the b2World). Both
// work in reduced units (d = m = g = 1), so the view, the mouse and the scripted
// options (--center, --drag-from, ...) are in grain diameters on either path.
#pragma once

#include <box2d/box2d.h>

#include <cstdint>

#include "arches/box2d/granular_def.h"
#include "gl_batch.h"
#include "pile_view.h"
#include "view_transform.h"

namespace arches::viewer {

/// The read-out's numbers of one frame.
struct SceneCounts {
    double time = 0.0;           ///< [sqrt(d/g)]
    int64_t grains = 0;
    int64_t contacts = 0;        ///< touching contacts, grain-grain and grain-wall or grain-body
    int64_t births = 0;          ///< contact births since the scene started
    int64_t arches = -1;         ///< arches found (-1: not computed on this path)
    int64_t grains_in_arches = -1;
    double mean_z = 0.0;         ///< the grains' mean height [d] (world z: the floor at rest is at 0)
    double top_z = 0.0;          ///< the highest grain centre [d]
};

class LiveScene {
public:
    virtual ~LiveScene() = default;
    /// "pile" or "field": the --path value that built it.
    virtual const char* path() const = 0;

    /// `steps` grain steps of law().time_step (the field: coupling steps, one grain
    /// step and one b2World::Step each).
    virtual void step(int64_t steps) = 0;
    /// Half-sine tap of intensity Gamma starting now (the paper's nu = pi/2); ignored
    /// while a tap is running.
    virtual void tap(double gamma) = 0;
    virtual bool tapping() const = 0;
    /// A rigid box (Box2D's own body) dropped from above the pile at x [d].
    virtual void drop_box(double x) = 0;

    /// Mouse drag of what is under `point` [d]: false if nothing draggable is there.
    virtual bool grab(b2Vec2 point) = 0;
    virtual void drag_to(b2Vec2 target) = 0;
    virtual void release() = 0;
    virtual bool dragging() const = 0;

    /// Another contact law (reduced units); throws InvalidParameter, changing nothing, if refused.
    virtual void set_contact_law(const box2d::GranularDef& law) = 0;
    /// The law in use, in reduced units.
    virtual const box2d::GranularDef& law() const = 0;

    virtual double time() const = 0;
    virtual double box_width() const = 0;  ///< [d]
    virtual SceneCounts counts() const = 0;
    /// What the automatic fit of the view must show [d].
    virtual WorldRect extent() const = 0;
    /// Adds the scene to `batch` (walls up to `wall_top` [d] where the path draws
    /// them itself); updates `scale`.
    virtual void draw(TriangleBatch& batch, const WorldToScreen& view, double wall_top, const ViewOptions& options,
                      ColourScale& scale) = 0;
};

/// The box both paths drop: 2 d x 1.2 d, density 2 (4.8 m, a few grains' weight),
/// 3 d above `top` [d] at x, tilted 0.2 rad so that it lands on a corner.
b2Body* drop_demo_box(b2World& world, double x, double top);

}  // namespace arches::viewer
