// The embedded pile: grain bodies, law-driven walls and the contact listener.
#include "arches/box2d/granular_pile.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>

#include "arches/errors.h"
#include "arches/pile.h"
#include "contact_geometry.h"
#include "contact_registry.h"
#include "frame_history.h"
#include "grain_scalars.h"
#include "world_sentinel.h"

namespace arches::box2d {

namespace {
// The engine's definition with the embedding's law, mass and dt, for the engine's time-step checks.
PileDef engine_def(const GranularDef& def) {
    PileDef engine;
    engine.grain_diameter = def.grain_diameter;
    engine.grain_mass = def.grain_mass;
    engine.box_width = def.grain_diameter;
    engine.time_step = def.time_step;
    engine.contact_law = def.contact_law;
    engine.max_overlap = def.max_overlap;
    engine.min_steps_per_contact = def.min_steps_per_contact;
    return engine;
}
}  // namespace

void validate(const GranularDef& def) {
    validate(def.contact_law);
    require_positive("granular.grain_diameter", def.grain_diameter);
    require_positive("granular.grain_mass", def.grain_mass);
    require_positive("granular.time_step", def.time_step);
    require_positive("granular.max_overlap", def.max_overlap);
    if (def.velocity_iterations < 1)
        throw InvalidParameter("granular.velocity_iterations", std::to_string(def.velocity_iterations), ">= 1");
    if (def.position_iterations < 0)
        throw InvalidParameter("granular.position_iterations", std::to_string(def.position_iterations), ">= 0");
    if (def.max_substeps_per_frame < 1)
        throw InvalidParameter("granular.max_substeps_per_frame", std::to_string(def.max_substeps_per_frame), ">= 1");
    // dt against the contact: the engine's own checks (steps per grain-grain contact,
    // tangential half period, dashpots resolved) on the same law, mass and dt.
    validate(engine_def(def));
}

struct GranularPile::Impl : public b2ContactListener {
    GranularDef def;
    b2World* world;
    double radius;  // GranularDef's grain's [d]
    std::vector<b2Body*> grains;
    // Each grain's radius [d] and mass [m], by index; polydisperse: some grain is not
    // GranularDef's (snapshots then carry every grain's size).
    std::vector<double> radii, masses;
    bool polydisperse = false;
    double smallest_mass;
    std::unordered_map<const b2Body*, int32_t> grain_of_body;
    std::unordered_map<const b2Fixture*, int32_t> id_of_fixture;  // grain index or wall id
    std::map<int32_t, detail::EdgeWall> walls;                    // by wall id
    detail::ContactRegistry registry;
    b2ContactListener* app_listener = nullptr;
    b2Body* box = nullptr;
    double box_width = 0.0;
    BoxPulse pulse;
    int64_t step = 0;
    // time() is law_time + (step - law_step) dt: set_contact_law may change dt, and
    // the time (of the box pulse, of configuration()) must go on from where it was.
    int64_t law_step = 0;
    double law_time = 0.0;            // [time] at law_step
    bool first_step_pending = false;  // histories preloaded, not yet adopted
    std::string fault;                // a blow-up seen inside Step (Box2D is locked there)
    // Steps of the world not made by this pile (docs/embedding.md, "Misuse"): law-driven
    // contact callbacks outside our Step, and a kinematic sentinel body without
    // fixtures that only our steps move back and forth between x = 0 and x = dt.
    bool in_step = false;
    int64_t foreign_callbacks = 0;
    bool foreign_reported = false;
    std::optional<detail::WorldStepSentinel> sentinel;  // created at the end of the constructor (world_sentinel.h)
    FrameClock clock;
    detail::FrameHistory history;  // before the last sub-step of the last advance

    Impl(b2World* w, const GranularDef& d)
        : def(d), world(w), radius(0.5 * d.grain_diameter), smallest_mass(d.grain_mass),
          clock(d.time_step, d.max_substeps_per_frame) {
        if (!world) throw InvalidParameter("world", "nullptr", "a b2World");
        validate(def);
        world->SetContinuousPhysics(false);
        world->SetContactListener(this);
        sentinel.emplace(world);
    }
    ~Impl() override {
        // The pile takes its bodies with it; the application's listener gets the
        // world back (and the EndContact of grains touching its bodies).
        registry.set_observer(nullptr);
        if (world->GetContactManager().m_contactListener == this) world->SetContactListener(app_listener);
        if (world->IsLocked()) return;  // destroyed from inside a callback: leave the bodies
        for (b2Body* b : grains) world->DestroyBody(b);
        if (box) world->DestroyBody(box);
        // the sentinel's body goes last, with the member
    }

    // A law-driven contact updated by a b2World::Step that is not ours: the contact
    // stays Box2D's (rigid), and the next step()/advance() throws.
    void note_foreign_step() {
        ++foreign_callbacks;
        if (foreign_reported) return;
        foreign_reported = true;
        std::fprintf(stderr,
                     "arches: b2World::Step was called directly on a world with a GranularPile: its grain contacts "
                     "were not applied; call GranularPile::step() or advance() instead\n");
    }

    // Both fixtures law-driven (grain-grain or grain-wall)? Sets their ids.
    bool law_driven(const b2Contact* c, int32_t& a, int32_t& b) const {
        auto fa = id_of_fixture.find(c->GetFixtureA());
        if (fa == id_of_fixture.end()) return false;
        auto fb = id_of_fixture.find(c->GetFixtureB());
        if (fb == id_of_fixture.end()) return false;
        a = fa->second;
        b = fb->second;
        return a >= 0 || b >= 0;  // two walls never meet (static/kinematic pairs have no contact)
    }

    void BeginContact(b2Contact* c) override {
        int32_t a, b;
        if (law_driven(c, a, b)) {
            if (in_step)
                registry.begin(a, b, step);
            else
                note_foreign_step();  // PreSolve makes the record in our next step
        } else if (app_listener) {
            app_listener->BeginContact(c);
        }
    }
    void EndContact(b2Contact* c) override {
        int32_t a, b;
        if (law_driven(c, a, b))
            registry.end(a, b, step);
        else if (app_listener)
            app_listener->EndContact(c);
    }
    void PostSolve(b2Contact* c, const b2ContactImpulse* impulse) override {
        if (app_listener) app_listener->PostSolve(c, impulse);  // never called for disabled contacts
    }

    void PreSolve(b2Contact* c, const b2Manifold* old_manifold) override {
        int32_t a, b;
        if (!law_driven(c, a, b)) {
            if (app_listener) app_listener->PreSolve(c, old_manifold);
            return;
        }
        if (!in_step) {
            note_foreign_step();
            return;
        }
        // Box2D re-enables every contact at each update: disabling here, every
        // step, keeps the contact out of the islands, the impulse solver and
        // the position solver.
        c->SetEnabled(false);
        detail::canonical_pair(a, b);
        detail::ContactRecord* r = registry.find(a, b);
        if (!r) r = &registry.begin(a, b, step);  // PreSolve without BeginContact cannot happen; be safe
        b2Body* bi = grains[a];
        b2Body* bj = b >= 0 ? grains[b] : walls.at(b).body;
        const double Ra = radii[a];
        const detail::ContactGeometry g =
            b >= 0 ? detail::grain_grain(*bi, *bj, Ra, radii[b]) : detail::grain_wall(*bi, walls.at(b), Ra);
        if (g.degenerate || !(g.overlap > 0.0)) {
            // Box2D's float test says touching, ours (in double, from the same
            // floats) says not: no force, history kept.
            r->fn = r->ft = 0.0;
            r->sliding = false;
            return;
        }
        if (!(g.overlap <= def.max_overlap) && fault.empty()) {
            std::ostringstream os;
            os << "embedded pile blew up at step " << step << ": overlap " << g.overlap << " between grain " << a
               << " and " << (b >= 0 ? "grain " : "wall ") << b;
            fault = os.str();
        }
        const ContactForces f = evaluate_contact(def.contact_law, {g.overlap, g.vn, g.vt}, r->zeta, def.time_step);
        r->zeta = f.zeta;
        r->fn = f.normal;
        r->ft = f.tangential;
        r->sliding = f.sliding;
        // Force on i: -F_n n + F_t t, t = (-n_z, n_x); torque R_i F_t on i, R_j F_t on j.
        const float fx = static_cast<float>(-f.normal * g.nx - f.tangential * g.nz);
        const float fz = static_cast<float>(-f.normal * g.nz + f.tangential * g.nx);
        bi->ApplyForceToCenter(b2Vec2(fx, fz), true);
        bi->ApplyTorque(static_cast<float>(Ra * f.tangential), true);
        if (b >= 0) {
            bj->ApplyForceToCenter(b2Vec2(-fx, -fz), true);
            bj->ApplyTorque(static_cast<float>(radii[b] * f.tangential), true);
        } else if (bj->GetType() == b2_dynamicBody) {
            bj->ApplyForce(b2Vec2(-fx, -fz), b2Vec2(static_cast<float>(g.px), static_cast<float>(g.pz)), true);
        }
    }

    void check_world() {
        if (foreign_callbacks > 0 || sentinel->moved()) {
            const std::string seen = foreign_callbacks > 0
                                         ? std::to_string(foreign_callbacks) + " grain contact updates outside the pile's steps"
                                         : "the pile's sentinel body moved since the pile's last step";
            foreign_callbacks = 0;  // reported once: an application that catches this may go on
            sentinel->acknowledge();
            throw InvalidParameter("b2World::Step", "called by the application (" + seen + ")",
                                   "GranularPile::step() or advance() only: a direct Step skips the contact law");
        }
        if (world->GetContinuousPhysics())
            throw InvalidParameter("b2World continuous physics", "on",
                                   "off: a TOI sub-step updates the granular contacts twice in one step");
        if (!world->GetAutoClearForces())
            throw InvalidParameter("b2World auto clear forces", "off",
                                   "on: the contact forces of one step would leak into the next");
        if (world->GetContactManager().m_contactListener != this)
            throw InvalidParameter("b2World contact listener", "replaced by the application",
                                   "the granular pile's; chain yours with set_application_listener");
    }

    void add_wall(b2Fixture* fixture, int32_t id) {
        if (!fixture) throw InvalidParameter("wall fixture", "nullptr", "an edge fixture");
        if (id >= 0) throw InvalidParameter("wall_id", std::to_string(id), "a negative id");
        if (walls.count(id)) throw InvalidParameter("wall_id", std::to_string(id), "an id not used by another wall");
        if (fixture->GetType() != b2Shape::e_edge)
            throw InvalidParameter("wall fixture shape", std::to_string(fixture->GetType()),
                                   "an edge (b2Shape::e_edge)");
        if (fixture->GetBody()->GetType() == b2_dynamicBody && grain_of_body.count(fixture->GetBody()))
            throw InvalidParameter("wall fixture", "a grain body", "a body that is not a grain");
        const auto* edge = static_cast<const b2EdgeShape*>(fixture->GetShape());
        detail::EdgeWall w;
        w.body = fixture->GetBody();
        w.ax = edge->m_vertex1.x;
        w.az = edge->m_vertex1.y;
        w.bx = edge->m_vertex2.x;
        w.bz = edge->m_vertex2.y;
        w.skin = edge->m_radius;
        walls[id] = w;
        id_of_fixture[fixture] = id;
    }

    double time_at(int64_t at_step) const {
        return law_time + static_cast<double>(at_step - law_step) * def.time_step;
    }

    ContactState state_of(const detail::ContactRecord& r) const {
        const detail::ContactGeometry g =
            r.j >= 0 ? detail::grain_grain(*grains[r.i], *grains[r.j], radii[r.i], radii[r.j])
                     : detail::grain_wall(*grains[r.i], walls.at(r.j), radii[r.i]);
        ContactState c{};
        c.i = r.i;
        c.j = r.j;
        c.nx = g.nx;
        c.nz = g.nz;
        c.px = g.px;
        c.pz = g.pz;
        c.overlap = g.overlap;
        c.zeta = r.zeta;
        c.normal_force = r.fn;
        c.tangential_force = r.ft;
        c.sliding = r.sliding;
        c.formed_step = r.formed_step;
        c.formed_order = r.formed_order;
        return c;
    }
};

// ---------------------------------------------------------------------------

GranularPile::GranularPile(b2World* world, const GranularDef& def) : impl_(std::make_unique<Impl>(world, def)) {}
GranularPile::~GranularPile() = default;

const GranularDef& GranularPile::def() const { return impl_->def; }
b2World* GranularPile::world() const { return impl_->world; }

b2Body* GranularPile::add_box(const BoxDef& box) {
    Impl& s = *impl_;
    if (s.box) throw InvalidParameter("box", "a second box", "at most one box per pile");
    if (!(box.width > s.def.grain_diameter && std::isfinite(box.width)))
        throw InvalidParameter("box.width", format_value(box.width), "a finite width > one grain diameter");
    if (!(box.wall_height > 0.0 && std::isfinite(box.wall_height)))
        throw InvalidParameter("box.wall_height", format_value(box.wall_height), "a finite height > 0");
    if (!(box.floor_overhang >= 0.0))
        throw InvalidParameter("box.floor_overhang", format_value(box.floor_overhang), ">= 0");
    b2BodyDef bd;
    bd.type = b2_kinematicBody;  // moved by set_box_pulse
    bd.position.Set(0.0f, 0.0f);
    bd.allowSleep = false;
    b2Body* body = s.world->CreateBody(&bd);
    const float L = static_cast<float>(box.width), H = static_cast<float>(box.wall_height);
    const float o = static_cast<float>(box.floor_overhang);
    const b2Vec2 ends[3][2] = {{{-o, 0.0f}, {L + o, 0.0f}}, {{0.0f, 0.0f}, {0.0f, H}}, {{L, 0.0f}, {L, H}}};
    const int32_t ids[3] = {kFloor, kLeftWall, kRightWall};
    for (int k = 0; k < 3; ++k) {
        b2EdgeShape edge;
        edge.SetTwoSided(ends[k][0], ends[k][1]);
        edge.m_radius = 0.0f;  // no skin: the wall surface is the segment itself
        b2FixtureDef fd;
        fd.shape = &edge;
        fd.friction = static_cast<float>(s.def.contact_law.friction);  // for the application's bodies
        s.add_wall(body->CreateFixture(&fd), ids[k]);
    }
    s.box = body;
    s.box_width = box.width;
    return body;
}

void GranularPile::add_wall(b2Fixture* edge_fixture, int32_t wall_id) { impl_->add_wall(edge_fixture, wall_id); }

int32_t GranularPile::add_grain(const GrainDef& g) {
    Impl& s = *impl_;
    const std::string idx = "grain " + std::to_string(s.grains.size());
    for (auto [v, name] : {std::pair{g.x, "x"}, {g.z, "z"}, {g.vx, "vx"}, {g.vz, "vz"}, {g.omega, "omega"},
                           {g.theta, "theta"}, {g.diameter, "diameter"}, {g.mass, "mass"}})
        require_finite(idx + "." + name, v);
    if (g.diameter < 0.0 || g.mass < 0.0)
        throw InvalidParameter(idx + (g.diameter < 0.0 ? ".diameter" : ".mass"),
                               format_value(g.diameter < 0.0 ? g.diameter : g.mass),
                               "> 0, or 0 for the pile's grain_diameter / grain_mass");
    if (s.world->IsLocked()) throw InvalidParameter("add_grain", "inside b2World::Step", "a call between steps");
    const double diameter = g.diameter == 0.0 ? s.def.grain_diameter : g.diameter;
    const double m = g.mass == 0.0 ? s.def.grain_mass : g.mass;
    if (m < s.smallest_mass) validate_time_step(engine_def(s.def), m);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(g.x), static_cast<float>(g.z));
    bd.angle = static_cast<float>(g.theta);
    bd.linearVelocity.Set(static_cast<float>(g.vx), static_cast<float>(g.vz));
    bd.angularVelocity = static_cast<float>(g.omega);
    bd.allowSleep = false;  // a sleeping grain stops updating its contacts
    bd.bullet = false;      // no TOI sub-steps
    bd.awake = true;
    b2Body* body = s.world->CreateBody(&bd);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(0.5 * diameter);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = 1.0f;
    fd.friction = static_cast<float>(s.def.contact_law.friction);  // against the application's bodies
    fd.restitution = 0.0f;
    b2Fixture* fixture = body->CreateFixture(&fd);
    b2MassData mass;  // exact m and I = m d^2 / 8, not rounded through a float density
    mass.mass = static_cast<float>(m);
    mass.center.SetZero();
    mass.I = static_cast<float>(m * diameter * diameter / 8.0);
    body->SetMassData(&mass);
    const int32_t i = static_cast<int32_t>(s.grains.size());
    s.grains.push_back(body);
    s.radii.push_back(0.5 * diameter);
    s.masses.push_back(m);
    s.polydisperse = s.polydisperse || diameter != s.def.grain_diameter || m != s.def.grain_mass;
    s.smallest_mass = std::min(s.smallest_mass, m);
    s.grain_of_body[body] = i;
    s.id_of_fixture[fixture] = i;
    return i;
}

void GranularPile::add_configuration(const Configuration& config) {
    Impl& s = *impl_;
    if (!s.grains.empty())
        throw InvalidParameter("pile", std::to_string(s.grains.size()) + " grains", "an empty pile to load into");
    if (std::fabs(config.grain_diameter - s.def.grain_diameter) > 1e-12)
        throw InvalidParameter("configuration.grain_diameter", format_value(config.grain_diameter),
                               format_value(s.def.grain_diameter) + " (the pile's)");
    validate_sizes(config);
    for (size_t k = 0; k < config.grains.size(); ++k) {
        const GrainState& g = config.grains[k];
        const bool sized = !config.diameters.empty();
        add_grain({g.x, g.z, g.vx, g.vz, g.omega, g.theta, sized ? config.diameters[k] : 0.0,
                   sized ? config.masses[k] : 0.0});
    }
    const int32_t n = static_cast<int32_t>(s.grains.size());
    for (const ContactState& c : config.contacts) {
        if (c.i < 0 || c.i >= n || c.j >= n || (c.j < 0 && !s.walls.count(c.j)))
            throw InvalidParameter("configuration contact", std::to_string(c.i) + "-" + std::to_string(c.j),
                                   "grain indices below " + std::to_string(n) + " or the id of a wall of this pile");
        s.registry.preload(c);
    }
    s.step = config.step;
    s.law_step = config.step;
    // The configuration's own time: it may come from another dt (a paper-law run
    // loaded into a soft pile). A dump carries none: then step x dt, as before.
    const bool timed = config.time > 0.0 && std::isfinite(config.time);
    s.law_time = timed ? config.time : static_cast<double>(config.step) * s.def.time_step;
    s.first_step_pending = true;
}

GranularDef adopt_law(const GranularDef& current, const GranularDef& law) {
    // Grains carry their mass and size: a law for other grains would be a different pile.
    if (law.grain_diameter != current.grain_diameter)
        throw InvalidParameter("set_contact_law grain_diameter", format_value(law.grain_diameter),
                               format_value(current.grain_diameter) + " (the pile's)");
    if (law.grain_mass != current.grain_mass)
        throw InvalidParameter("set_contact_law grain_mass", format_value(law.grain_mass),
                               format_value(current.grain_mass) + " (the pile's)");
    GranularDef next = current;
    next.contact_law = law.contact_law;
    next.time_step = law.time_step;
    next.max_overlap = law.max_overlap;
    validate(next);
    return next;
}

void GranularPile::set_contact_law(const GranularDef& law) {
    Impl& s = *impl_;
    if (s.world->IsLocked()) throw InvalidParameter("set_contact_law", "inside b2World::Step", "a call between steps");
    const GranularDef next = adopt_law(s.def, law);  // before any change: a refused law leaves the pile as it was
    s.law_time = s.time_at(s.step);
    s.law_step = s.step;
    s.def = next;
    s.clock = FrameClock(next.time_step, next.max_substeps_per_frame);
}

int32_t GranularPile::grain_count() const { return static_cast<int32_t>(impl_->grains.size()); }
b2Body* GranularPile::grain_body(int32_t i) const { return impl_->grains.at(static_cast<size_t>(i)); }
int32_t GranularPile::grain_index(const b2Body* body) const {
    auto it = impl_->grain_of_body.find(body);
    return it == impl_->grain_of_body.end() ? -1 : it->second;
}

void GranularPile::set_box_pulse(const BoxPulse& pulse) {
    if (!std::isfinite(pulse.amplitude) || !std::isfinite(pulse.start_time) || !(pulse.angular_frequency > 0.0))
        throw InvalidParameter("box pulse", format_value(pulse.amplitude),
                               "finite amplitude and start time, angular_frequency > 0");
    impl_->pulse = pulse;
}

void GranularPile::step(int64_t steps) {
    Impl& s = *impl_;
    s.check_world();
    const double dt = s.def.time_step;
    for (int64_t k = 0; k < steps; ++k) {
        if (s.box) {
            // Kinematic box: the velocity over the step that lands it on z(t + dt).
            const double z_next = s.pulse.at(s.time_at(s.step + 1)).z;
            const double vz = (z_next - static_cast<double>(s.box->GetPosition().y)) / dt;
            s.box->SetLinearVelocity(b2Vec2(0.0f, static_cast<float>(vz)));
        }
        ++s.step;
        s.sentinel->before_step();  // x: 0 <-> float(dt)
        s.registry.set_deferring(true);
        s.in_step = true;
        s.world->Step(static_cast<float>(dt), s.def.velocity_iterations, s.def.position_iterations);
        s.in_step = false;
        s.sentinel->after_step();
        s.registry.set_deferring(false);
        s.registry.flush();
        if (s.first_step_pending) {
            s.registry.drop_pending();  // histories not re-formed in the first step are gone
            s.first_step_pending = false;
        }
        if (!s.fault.empty()) throw SimulationFault(s.fault);
    }
}

FrameReport GranularPile::advance(double frame_dt) {
    Impl& s = *impl_;
    const FrameReport r = s.clock.advance(frame_dt);
    s.check_world();
    if (r.substeps > 1) step(r.substeps - 1);
    if (r.substeps >= 1) {
        // The state one sub-step before the frame's end, for prev + alpha (curr - prev).
        s.history.record(s.grains.size(), [&](size_t i) {
            const b2Vec2 p = s.grains[i]->GetPosition();
            return detail::FramePose{p.x, p.y, s.grains[i]->GetAngle()};
        });
        step(1);
    }
    return r;
}

int64_t GranularPile::dropped_steps_total() const { return impl_->clock.dropped_steps_total(); }

void GranularPile::fill_positions(float* xz, double alpha) const {
    const Impl& s = *impl_;
    s.history.fill_positions(xz, s.grains.size(), alpha, [&](size_t i) {
        const b2Vec2 p = s.grains[i]->GetPosition();
        return detail::FramePosition{p.x, p.y};
    });
}

void GranularPile::fill_angles(float* angle, double alpha) const {
    const Impl& s = *impl_;
    s.history.fill_angles(angle, s.grains.size(), alpha, [&](size_t i) { return s.grains[i]->GetAngle(); });
}

void GranularPile::fill_scalars(GrainScalar scalar, float* out) const {
    const Impl& s = *impl_;
    const size_t n = s.grains.size();
    if (scalar == GrainScalar::Speed) {
        for (size_t i = 0; i < n; ++i) out[i] = s.grains[i]->GetLinearVelocity().Length();
        return;
    }
    detail::fill_configuration_scalars(scalar, configuration(), out);
}

void GranularPile::remove_grain(int32_t i) {
    Impl& s = *impl_;
    const int32_t n = static_cast<int32_t>(s.grains.size());
    if (i < 0 || i >= n)
        throw InvalidParameter("remove_grain index", std::to_string(i), "a grain index in [0, " + std::to_string(n) + ")");
    if (s.world->IsLocked()) throw InvalidParameter("remove_grain", "inside b2World::Step", "a call between steps");
    b2Body* gone = s.grains[static_cast<size_t>(i)];
    const b2Fixture* gone_fixture = gone->GetFixtureList();
    s.world->DestroyBody(gone);  // EndContact for each of its touching contacts (End events, now)
    s.grain_of_body.erase(gone);
    s.id_of_fixture.erase(gone_fixture);
    const int32_t last = n - 1;
    if (i != last) {
        b2Body* moved = s.grains[static_cast<size_t>(last)];
        s.grains[static_cast<size_t>(i)] = moved;
        s.radii[static_cast<size_t>(i)] = s.radii[static_cast<size_t>(last)];
        s.masses[static_cast<size_t>(i)] = s.masses[static_cast<size_t>(last)];
        s.grain_of_body[moved] = i;
        s.id_of_fixture[moved->GetFixtureList()] = i;
        s.registry.rename_grain(last, i, s.step);
    }
    s.history.remove_swap(static_cast<size_t>(i), static_cast<size_t>(n));
    s.grains.pop_back();
    s.radii.pop_back();
    s.masses.pop_back();
}

int64_t GranularPile::step_count() const { return impl_->step; }
double GranularPile::time() const { return impl_->time_at(impl_->step); }

void GranularPile::set_application_listener(b2ContactListener* listener) { impl_->app_listener = listener; }
void GranularPile::set_contact_observer(ContactObserver* observer) { impl_->registry.set_observer(observer); }

Configuration GranularPile::configuration() const {
    const Impl& s = *impl_;
    Configuration c;
    c.step = s.step;
    c.time = time();
    c.box_width = s.box_width;
    c.box_z = s.box ? s.box->GetPosition().y : 0.0;
    c.box_vz = s.box ? s.box->GetLinearVelocity().y : 0.0;
    c.grain_diameter = s.def.grain_diameter;
    c.grain_mass = s.def.grain_mass;
    c.grains.reserve(s.grains.size());
    for (const b2Body* b : s.grains)
        c.grains.push_back({b->GetPosition().x, b->GetPosition().y, b->GetAngle(), b->GetLinearVelocity().x,
                            b->GetLinearVelocity().y, b->GetAngularVelocity()});
    for (const detail::ContactRecord* r : s.registry.sorted()) c.contacts.push_back(s.state_of(*r));
    if (s.polydisperse) {
        for (const double R : s.radii) c.diameters.push_back(2.0 * R);
        c.masses = s.masses;
    }
    return c;
}

GranularStats GranularPile::stats() const {
    const Impl& s = *impl_;
    GranularStats st;
    st.grains = static_cast<int32_t>(s.grains.size());
    for (size_t k = 0; k < s.grains.size(); ++k) {
        const b2Body* b = s.grains[k];
        // 2 R_k is the diameter's bits (R_k = d_k / 2 exactly).
        const double m = s.masses[k], d = 2.0 * s.radii[k], I = m * d * d / 8.0;
        const double vx = b->GetLinearVelocity().x, vz = b->GetLinearVelocity().y, w = b->GetAngularVelocity();
        const double v2 = vx * vx + vz * vz;
        st.kinetic_energy += 0.5 * m * v2 + 0.5 * I * w * w;
        st.max_speed = std::max(st.max_speed, std::sqrt(v2));
    }
    for (const detail::ContactRecord* r : s.registry.sorted()) {
        ++st.contacts;
        if (r->j < 0) ++st.wall_contacts;
        if (r->sliding) ++st.sliding_contacts;
        st.max_overlap = std::max(st.max_overlap, s.state_of(*r).overlap);
    }
    st.births_total = s.registry.births();
    st.deaths_total = s.registry.deaths();
    return st;
}

}  // namespace arches::box2d
