// The grain-fixture contacts of a GrainField (see fixture_coupling.h).
#include "fixture_coupling.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "arches/contact_kinematics.h"

namespace arches::box2d::detail {

namespace {

// A body's pose `tau` [time] after the coupling step's start: velocity held.
BodyPose pose_at(const BodyPose& start, double tau, double angle0) {
    BodyPose p = start;
    p.cx += p.vx * tau;
    p.cz += p.vz * tau;
    const double a = angle0 + p.w * tau;
    p.cos = std::cos(a);
    p.sin = std::sin(a);
    return p;
}

bool by_key(const FixtureContact& a, const FixtureContact& b) { return a.key < b.key; }

// A saved contact with a wall of the paper's box goes on as the contact with the
// fixture child that touches its grain now along a normal within about 2.6 degrees of
// the saved one (cos = 0.999): the application's wall in the same place. An
// application's box of edges or a chain matches to float rounding; a wall tilted
// by more, or none there, leaves the contact to begin afresh.
constexpr double kSameSurfaceCosine = 0.999;

}  // namespace

FixtureCoupling::FixtureCoupling(const GrainFieldDef& def, GrainKernel& kernel, FixtureEvents& events)
    : def_(def), kernel_(kernel), events_(events) {}

void FixtureCoupling::enable_sleep_rules(double wake_speed, double wake_force_per_mass) {
    wake_speed_ = wake_speed;
    wake_force_per_mass_ = wake_force_per_mass;
}

uint64_t FixtureCoupling::key_of(int32_t id, int32_t grain) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(kFirstFixtureContact - id)) << 32) |
           static_cast<uint32_t>(grain);
}

// Box2D's filter rule (b2ContactFilter::ShouldCollide) between the grains and f.
bool FixtureCoupling::collides(const b2Fixture& f) const {
    if (f.IsSensor()) return false;
    const b2Filter& g = f.GetFilterData();
    if (g.groupIndex == def_.group_index && g.groupIndex != 0) return g.groupIndex > 0;
    return (g.maskBits & def_.category_bits) != 0 && (g.categoryBits & def_.mask_bits) != 0;
}

void FixtureCoupling::gather(b2World& world) {
    children_.clear();
    bodies_.clear();
    ++gathers_;
    for (b2Body* b = world.GetBodyList(); b; b = b->GetNext()) {
        const int32_t slot = static_cast<int32_t>(bodies_.size());
        bool any = false;
        for (const b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
            if (!collides(*f)) continue;
            auto it = first_child_id_.find(f);
            if (it == first_child_id_.end()) {
                it = first_child_id_.emplace(f, FixtureIds{next_child_id_, 0}).first;
                next_child_id_ += f->GetShape()->GetChildCount();
            }
            it->second.seen = gathers_;
            for (int32_t c = 0; c < f->GetShape()->GetChildCount(); ++c) {
                ShapeChild shape = shape_child(*f->GetShape(), c);
                // The drawn outline: polygons and edges without Box2D's skin (a circle's is its radius).
                if (def_.fixture_surface == FixtureSurface::Drawn && shape.kind != ShapeChild::Kind::Circle)
                    shape.skin = 0.0;
                children_.push_back({f, c, kFirstFixtureContact - (it->second.first + c), slot, shape});
            }
            any = true;
        }
        if (!any) continue;
        BodySlot s{b, {}, 0.0, 0.0, 0.0};
        const b2Vec2 c = b->GetWorldCenter(), lc = b->GetLocalCenter(), v = b->GetLinearVelocity();
        const double a = b->GetAngle();
        s.start = {c.x, c.y, std::cos(a), std::sin(a), lc.x, lc.y, v.x, v.y, b->GetAngularVelocity()};
        bodies_.push_back(s);
    }
    // Retire the fixtures this gather did not see (destroyed, or filtered out):
    // their contacts end in this step's merge, as they are not touching now.
    for (auto it = first_child_id_.begin(); it != first_child_id_.end();)
        it = it->second.seen == gathers_ ? std::next(it) : first_child_id_.erase(it);
}

void FixtureCoupling::pose_bodies(double tau) {
    poses_.resize(bodies_.size());
    for (size_t b = 0; b < bodies_.size(); ++b)
        poses_[b] = pose_at(bodies_[b].start, tau, bodies_[b].body->GetAngle());
}

// Whether grain g touches fixture child c (at poses_); if so, fc is that contact
// without its history (key, grain, id, slot, geometry).
bool FixtureCoupling::touching(size_t c, int32_t g, FixtureContact& fc) const {
    const Child& ch = children_[c];
    const arches::detail::GrainDyn& d = kernel_.dyn()[g];
    FixtureTouch t;
    if (!touch(ch.shape, poses_[static_cast<size_t>(ch.body)], d.x, d.z, kernel_.shapes()[g].radius, t)) return false;
    fc.key = key_of(ch.id, g);
    fc.grain = g;
    fc.id = ch.id;
    fc.slot = static_cast<int32_t>(c);
    fc.touch = t;
    return true;
}

const std::vector<int32_t>& FixtureCoupling::grains_near(size_t c, double lo_x, double lo_z, double hi_x,
                                                         double hi_z) {
    if (near_cache_.size() < children_.size()) near_cache_.resize(children_.size());
    NearGrains& q = near_cache_[c];
    const Child& ch = children_[c];
    const uint64_t v = kernel_.tree_version();
    if (q.fixture != ch.fixture || q.child != ch.child || q.version != v || q.lo_x != lo_x || q.lo_z != lo_z ||
        q.hi_x != hi_x || q.hi_z != hi_z) {
        kernel_.query(lo_x, lo_z, hi_x, hi_z, q.grains);
        q.fixture = ch.fixture;
        q.child = ch.child;
        q.lo_x = lo_x;
        q.lo_z = lo_z;
        q.hi_x = hi_x;
        q.hi_z = hi_z;
        q.version = v;
    }
    return q.grains;
}

void FixtureCoupling::restore(b2World& world, const std::vector<const ContactState*>& saved) {
    gather(world);
    contacts_.clear();
    pose_bodies(0.0);
    std::vector<uint64_t> taken;  // keys restored so far: one saved contact per (child, grain)
    auto adopt = [&](const ContactState& k, FixtureContact fc) {
        if (std::find(taken.begin(), taken.end(), fc.key) != taken.end()) return;
        taken.push_back(fc.key);
        fc.zeta = k.zeta;
        fc.fn = k.normal_force;
        fc.ft = k.tangential_force;
        fc.sliding = k.sliding ? 1 : 0;
        fc.formed_step = k.formed_step;
        fc.formed_order = k.formed_order;
        contacts_.push_back(fc);
    };
    for (const ContactState* k : saved) {
        if (is_body_contact(k->j)) {
            // A fixture child of a world built in the same order has the saved id.
            for (size_t c = 0; c < children_.size(); ++c) {
                if (children_[c].id != k->j) continue;
                FixtureContact fc{};
                if (touching(c, k->i, fc)) adopt(*k, fc);
                break;
            }
            continue;
        }
        // A wall of the paper's box (a run's frame): the child that touches the grain now
        // along the saved normal, i.e. the application's wall in the same place.
        FixtureContact best{};
        bool found = false;
        double best_dot = kSameSurfaceCosine;
        for (size_t c = 0; c < children_.size(); ++c) {
            FixtureContact fc{};
            if (!touching(c, k->i, fc)) continue;
            const double dot = fc.touch.nx * k->nx + fc.touch.nz * k->nz;
            if (dot >= best_dot) {
                best_dot = dot;
                best = fc;
                found = true;
            }
        }
        if (found) adopt(*k, best);
    }
    std::sort(contacts_.begin(), contacts_.end(), by_key);
}

void FixtureCoupling::forget(const b2Body* body) {
    std::vector<std::pair<int32_t, int32_t>> ranges;  // [lo, hi] of the contact ids
    for (const b2Fixture* f = body->GetFixtureList(); f; f = f->GetNext()) {
        const auto it = first_child_id_.find(f);
        if (it == first_child_id_.end()) continue;
        const int32_t first = it->second.first, count = f->GetShape()->GetChildCount();
        ranges.push_back({kFirstFixtureContact - (first + count - 1), kFirstFixtureContact - first});
        first_child_id_.erase(it);
    }
    auto forgotten = [&](const FixtureContact& c) {
        for (const auto& r : ranges)
            if (c.id >= r.first && c.id <= r.second) return true;
        return false;
    };
    std::vector<FixtureContact> kept;
    kept.reserve(contacts_.size());
    for (const FixtureContact& c : contacts_) {
        if (forgotten(c)) {
            events_.fixture_event(ContactEvent::Kind::End, c.formed_order, c.grain, c.id);
            kernel_.wake(c.grain);  // its support is gone
        } else
            kept.push_back(c);
    }
    contacts_.swap(kept);
    reactions_.erase(body);
}

void FixtureCoupling::remove_grain(int32_t grain, int32_t last) {
    std::vector<FixtureContact> kept;
    for (const FixtureContact& f : contacts_) {
        if (f.grain == grain) continue;
        kept.push_back(f);
        if (f.grain == last) {
            kept.back().grain = grain;
            kept.back().key = key_of(f.id, grain);
        }
    }
    std::sort(kept.begin(), kept.end(), by_key);
    contacts_.swap(kept);
}

void FixtureCoupling::contact_forces(double tau, const ContactLawDef& law, double dt) {
    touching_now_.clear();
    pose_bodies(tau);
    for (size_t c = 0; c < children_.size(); ++c) {
        double lo_x, lo_z, hi_x, hi_z;
        bounds(children_[c].shape, poses_[static_cast<size_t>(children_[c].body)], lo_x, lo_z, hi_x, hi_z);
        for (const int32_t g : grains_near(c, lo_x, lo_z, hi_x, hi_z)) {
            FixtureContact fc{};
            if (touching(c, g, fc)) touching_now_.push_back(fc);
        }
    }
    std::sort(touching_now_.begin(), touching_now_.end(), by_key);
    // Merge with the live contacts: continued ones keep their history, the others end or begin.
    size_t k = 0;
    for (FixtureContact& now : touching_now_) {
        for (; k < contacts_.size() && contacts_[k].key < now.key; ++k) end_contact(k);
        if (k < contacts_.size() && contacts_[k].key == now.key) {
            now.zeta = contacts_[k].zeta;
            now.formed_step = contacts_[k].formed_step;
            now.formed_order = contacts_[k].formed_order;
            now.rest_fn = contacts_[k].rest_fn;
            // A sleeping grain is at rest: an overlap that changes means a body that
            // moved (also one set by SetTransform, which has no velocity).
            if (sleeping() && std::abs(now.touch.overlap - contacts_[k].touch.overlap) > wake_speed_ * dt)
                kernel_.request_wake(now.grain);
            ++k;
        } else {
            now.formed_step = events_.current_step();
            now.formed_order = events_.take_formation_order();
            events_.fixture_event(ContactEvent::Kind::Begin, now.formed_order, now.grain, now.id);
            kernel_.request_wake(now.grain);
        }
        apply_force(now, poses_[static_cast<size_t>(children_[static_cast<size_t>(now.slot)].body)], law, dt);
    }
    for (; k < contacts_.size(); ++k) end_contact(k);
    contacts_.swap(touching_now_);
}

void FixtureCoupling::end_contact(size_t k) {
    const FixtureContact& c = contacts_[k];
    events_.fixture_event(ContactEvent::Kind::End, c.formed_order, c.grain, c.id);
    kernel_.request_wake(c.grain);
}

void FixtureCoupling::apply_force(FixtureContact& c, const BodyPose& pose, const ContactLawDef& law, double dt) {
    const int32_t g = c.grain;
    arches::detail::GrainDyn& d = kernel_.dyn()[g];
    const double R = kernel_.shapes()[g].radius;
    const ContactFrame nf{c.touch.nx, c.touch.nz};
    if (!(c.touch.overlap <= def_.granular.max_overlap)) events_.fixture_overlap_fault(c.touch.overlap, g);
    const ContactPoint p = contact_point(d.x, d.z, R, c.touch.overlap, nf.nx, nf.nz);
    // The body's material point at the contact: v + w x (p - c).
    const double rx = p.x - pose.cx, rz = p.z - pose.cz;
    const double bvx = pose.vx - pose.w * rz, bvz = pose.vz + pose.w * rx;
    if (sleeping() && bvx * bvx + bvz * bvz > wake_speed_ * wake_speed_) kernel_.request_wake(g);
    const ContactKinematics k = contact_kinematics(nf, c.touch.overlap, d.vx - bvx, d.vz - bvz, R * d.om);
    const ContactForces f = evaluate_contact(law, k, c.zeta, dt);
    if (sleeping()) {
        // A force that creeps while its grain sleeps (a body pressing slower than
        // wake_speed) wakes it once the change passes wake_force of its weight.
        if (!kernel_.asleep(g))
            c.rest_fn = f.normal;
        else if (std::abs(f.normal - c.rest_fn) > wake_force_per_mass_ * kernel_.shapes()[g].mass)
            kernel_.request_wake(g);
    }
    c.zeta = f.zeta;
    c.fn = f.normal;
    c.ft = f.tangential;
    c.sliding = f.sliding;
    const double Fx = nf.force_x(f.normal, f.tangential), Fz = nf.force_z(f.normal, f.tangential);
    d.fx += Fx;
    d.fz += Fz;
    d.tq += R * f.tangential;
    BodySlot& b = bodies_[static_cast<size_t>(children_[static_cast<size_t>(c.slot)].body)];
    b.jx -= Fx * dt;
    b.jz -= Fz * dt;
    b.l -= (rx * Fz - rz * Fx) * dt;
}

void FixtureCoupling::apply_reactions(double T) {
    reactions_.clear();
    for (const BodySlot& b : bodies_) {
        if (b.jx == 0.0 && b.jz == 0.0 && b.l == 0.0) continue;
        reactions_[b.body] = {b.jx / T, b.jz / T, b.l / T};
        if (b.body->GetType() != b2_dynamicBody) continue;
        b.body->ApplyForceToCenter(b2Vec2(static_cast<float>(b.jx / T), static_cast<float>(b.jz / T)), true);
        b.body->ApplyTorque(static_cast<float>(b.l / T), true);
    }
}

BodyContact FixtureCoupling::body_contact(size_t k) const {
    const FixtureContact& f = contacts_[k];
    const arches::detail::GrainDyn& d = kernel_.dyn()[f.grain];
    BodyContact b;
    b.grain = f.grain;
    const Child& ch = children_[static_cast<size_t>(f.slot)];
    b.fixture = ch.fixture;
    b.child = ch.child;
    b.id = f.id;
    b.nx = f.touch.nx;
    b.nz = f.touch.nz;
    b.overlap = f.touch.overlap;
    const ContactPoint cp = contact_point(d.x, d.z, kernel_.shapes()[f.grain].radius, b.overlap, b.nx, b.nz);
    b.px = cp.x;
    b.pz = cp.z;
    b.zeta = f.zeta;
    b.normal_force = f.fn;
    b.tangential_force = f.ft;
    b.sliding = f.sliding != 0;
    b.formed_step = f.formed_step;
    b.formed_order = f.formed_order;
    return b;
}

bool FixtureCoupling::reaction(const b2Body* body, double& fx, double& fz, double& torque) const {
    const auto it = reactions_.find(body);
    fx = fz = torque = 0.0;
    if (it == reactions_.end()) return false;
    fx = it->second.fx;
    fz = it->second.fz;
    torque = it->second.tq;
    return true;
}

}  // namespace arches::box2d::detail
