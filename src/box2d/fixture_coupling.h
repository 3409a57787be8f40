// The grain-fixture half of a GrainField (arches/box2d/grain_field.h): the
// application's fixtures, gathered from the b2World once per coupling step; every
// grain's contacts with their children, found with the grain kernel's broadphase and
// kept with their history (tangential spring, formation step and order) from one
// grain step to the next; the paper's contact law on them, its force on the grains
// and its impulse on the bodies; and, after the coupling step, those impulses given
// back to the bodies as forces. The grain-grain contacts are the kernel's.
//
// The bodies move at their velocity of the coupling step's start during its grain
// steps (Box2D moves them after the grains, in one b2World::Step), so a grain step
// at `tau` [time] into the coupling step sees each body at start + v tau.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "arches/box2d/grain_field.h"
#include "arches/contact_law.h"
#include "arches/grain_kernel.h"
#include "fixture_geometry.h"

namespace arches::box2d::detail {

/// A touching grain-fixture contact and its history, keyed by (fixture id, grain).
struct FixtureContact {
    uint64_t key = 0;
    int32_t grain = 0, id = 0, slot = 0;  ///< id: ContactEvent::j; slot: the child's index this coupling step
    double zeta = 0.0, fn = 0.0, ft = 0.0;  ///< tangential spring [length], forces on the grain [force]
    double rest_fn = 0.0;  ///< F_n at the last step its grain was awake [force] (sleeping's force rule)
    int64_t formed_step = 0;
    uint64_t formed_order = 0;
    uint8_t sliding = 0;
    FixtureTouch touch;
};

/// The field's side: one formation-order counter and step count for both kinds of
/// contact, and where their events go.
class FixtureEvents {
public:
    virtual uint64_t take_formation_order() = 0;
    virtual int64_t current_step() const = 0;
    virtual void fixture_event(ContactEvent::Kind kind, uint64_t order, int32_t grain, int32_t id) = 0;
    [[noreturn]] virtual void fixture_overlap_fault(double overlap, int32_t grain) = 0;

protected:
    ~FixtureEvents() = default;
};

class FixtureCoupling {
public:
    /// `def` (its filter, surface and max_overlap), `kernel` and `events` are the
    /// field's and outlive the coupling; `def` is read at each use, so a new contact
    /// law (GrainField::set_contact_law) applies from the next grain step.
    FixtureCoupling(const GrainFieldDef& def, GrainKernel& kernel, FixtureEvents& events);

    /// Sleeping's fixture rules (GrainFieldDef::sleep): a touched body moving faster
    /// than wake_speed [length/time], an overlap changing by more than wake_speed dt, or
    /// a force changing by more than wake_force_per_mass m_i [force] wakes the grain.
    void enable_sleep_rules(double wake_speed, double wake_force_per_mass);

    /// The world's colliding fixtures and their bodies' poses at the coupling step's start.
    void gather(b2World& world);
    /// One grain step's grain-fixture contacts, the bodies `tau` [time] after the
    /// coupling step's start: begun, continued (history kept) or ended; their forces
    /// added to the grains' and their impulses over dt to the bodies'.
    void contact_forces(double tau, const ContactLawDef& law, double dt);
    /// After the coupling step's grain steps (T = their time [time]): each body's
    /// impulse as a mean force and torque, kept for reaction() and applied to the
    /// dynamic bodies before their b2World::Step.
    void apply_reactions(double T);

    /// GrainField::add_configuration's grain-fixture and grain-wall contacts, kept with
    /// their history where a fixture child of `world` has the contact's id and touches
    /// the grain now, and a wall of the paper's box (a run's frame: kFloor, kLeftWall,
    /// kRightWall) where a child touches the grain now along the saved normal (within
    /// 2.6 degrees). The others begin afresh in the next step.
    void restore(b2World& world, const std::vector<const ContactState*>& saved);
    /// GrainField::forget_body: ends the contacts of `body`'s fixtures now (their grains
    /// wake) and retires their ids.
    void forget(const b2Body* body);
    /// GrainField::remove_grain's last step: the contacts of `grain` dropped and those of
    /// `last` renamed to `grain` (their events are the field's, which orders them with
    /// the grain-grain ones).
    void remove_grain(int32_t grain, int32_t last);

    /// The live contacts, ordered by key; mutable for remove_grain's renumbering.
    const std::vector<FixtureContact>& contacts() const { return contacts_; }
    std::vector<FixtureContact>& contacts() { return contacts_; }
    /// contacts()[k] as the public BodyContact.
    BodyContact body_contact(size_t k) const;
    /// The mean force [force] and torque [force length] the grains put on `body` over the
    /// last coupling step; false (and zeros) if none.
    bool reaction(const b2Body* body, double& fx, double& fz, double& torque) const;

private:
    // A fixture child as one coupling step sees it.
    struct Child {
        const b2Fixture* fixture;
        int32_t child;
        int32_t id;    // ContactEvent::j
        int32_t body;  // slot in bodies_
        ShapeChild shape;
    };
    // A body in one coupling step: its pose at the start, the impulse of the grains.
    struct BodySlot {
        b2Body* body;
        BodyPose start;
        double jx, jz, l;  // linear [force time] and angular [force length time] impulse about the centre
    };
    // Fixture -> its child 0's number k, and the gather that last saw it. Box2D reuses a
    // destroyed fixture's memory for the next one, so an entry lives only while its
    // fixture is seen: one missing from a gather is retired, and a fixture at that
    // address later is another fixture, with new ids (and so no contact history).
    struct FixtureIds {
        int32_t first;
        int64_t seen;
    };
    // The grains near each fixture child (by its slot in children_) as of the last
    // query: reused while the child, its bounds and the grains' fat boxes
    // (GrainKernel::tree_version) are the same, e.g. a static ground under a pile
    // that sleeps or settles.
    struct NearGrains {
        const b2Fixture* fixture = nullptr;
        int32_t child = -1;
        double lo_x = 0.0, lo_z = 0.0, hi_x = 0.0, hi_z = 0.0;
        uint64_t version = 0;
        std::vector<int32_t> grains;
    };
    struct Reaction {
        double fx, fz, tq;
    };

    static uint64_t key_of(int32_t id, int32_t grain);
    bool collides(const b2Fixture& f) const;
    void pose_bodies(double tau);
    bool touching(size_t c, int32_t g, FixtureContact& fc) const;
    const std::vector<int32_t>& grains_near(size_t c, double lo_x, double lo_z, double hi_x, double hi_z);
    void end_contact(size_t k);
    void apply_force(FixtureContact& c, const BodyPose& pose, const ContactLawDef& law, double dt);
    bool sleeping() const { return def_.sleep.enabled; }

    const GrainFieldDef& def_;
    GrainKernel& kernel_;
    FixtureEvents& events_;
    double wake_speed_ = 0.0;           // [length/time]
    double wake_force_per_mass_ = 0.0;  // [length/time^2]
    std::vector<FixtureContact> contacts_, touching_now_;
    std::unordered_map<const b2Fixture*, FixtureIds> first_child_id_;
    int32_t next_child_id_ = 0;
    int64_t gathers_ = 0;
    std::vector<Child> children_;
    std::vector<BodySlot> bodies_;
    std::vector<BodyPose> poses_;  // of the bodies, this grain step
    std::vector<NearGrains> near_cache_;
    std::unordered_map<const b2Body*, Reaction> reactions_;
};

}  // namespace arches::box2d::detail
