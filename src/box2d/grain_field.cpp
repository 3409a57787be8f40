// The fast path: grains in double precision beside an application's b2World.
#include "arches/box2d/grain_field.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "arches/contact_kinematics.h"
#include "arches/contact_law.h"
#include "arches/errors.h"
#include "arches/grain_kernel.h"
#include "fixture_coupling.h"
#include "frame_history.h"
#include "grain_scalars.h"
#include "world_sentinel.h"

namespace arches::box2d {

void validate(const GrainFieldDef& def) {
    validate(def.granular);
    if (!(def.fat_margin > 0.0 && def.fat_margin <= 10.0))
        throw InvalidParameter("grain_field.fat_margin", format_value(def.fat_margin), "in (0, 10] grain diameters");
    if (!(def.motion_lead_steps >= 0.0 && def.motion_lead_steps <= 1.0e6))
        throw InvalidParameter("grain_field.motion_lead_steps", format_value(def.motion_lead_steps),
                               "in [0, 1e6] grain steps");
    if (!(def.motion_lead_cap > 0.0 && def.motion_lead_cap <= 10.0))
        throw InvalidParameter("grain_field.motion_lead_cap", format_value(def.motion_lead_cap),
                               "in (0, 10] grain diameters");
    if (!(def.sleep.speed > 0.0 && std::isfinite(def.sleep.speed)))
        throw InvalidParameter("grain_field.sleep.speed", format_value(def.sleep.speed), "> 0 [sqrt(|g| d)]");
    if (!(def.sleep.time > 0.0 && std::isfinite(def.sleep.time)))
        throw InvalidParameter("grain_field.sleep.time", format_value(def.sleep.time), "> 0 [sqrt(d / |g|)]");
    if (!(def.sleep.wake_speed >= def.sleep.speed && std::isfinite(def.sleep.wake_speed)))
        throw InvalidParameter("grain_field.sleep.wake_speed", format_value(def.sleep.wake_speed),
                               ">= sleep.speed (" + format_value(def.sleep.speed) + ") [sqrt(|g| d)]");
    if (!(def.sleep.wake_force > 0.0 && std::isfinite(def.sleep.wake_force)))
        throw InvalidParameter("grain_field.sleep.wake_force", format_value(def.sleep.wake_force),
                               "> 0 [the grain's weight m |g|]");
    if (def.substeps_per_body_step < 1)
        throw InvalidParameter("grain_field.substeps_per_body_step", std::to_string(def.substeps_per_body_step),
                               ">= 1");
}

namespace {

// A bad grain index for the accessors (grain, grain_diameter, grain_mass, grain_asleep).
void check_grain_index(int32_t i, int32_t n) {
    if (i < 0 || i >= n)
        throw InvalidParameter("grain index", std::to_string(i), "0.." + std::to_string(n - 1) + " (a grain of the field)");
}

}  // namespace

struct GrainField::Impl final : KernelEvents, detail::FixtureEvents {
    GrainFieldDef def;
    b2World* world;
    ContactLawDef law;
    double dt;
    // The grains and their grain-grain contacts: the engine's machinery (grain store,
    // integrator, broadphase, candidate list, pair force loop with SIMD lanes), in
    // the world's units; its tree unit makes b2_aabbExtension the fat margin.
    GrainKernel kernel;
    // The grain-fixture contacts and the bodies' side of them (fixture_coupling.h).
    detail::FixtureCoupling fixtures;
    std::vector<int32_t> near;
    ContactObserver* observer = nullptr;
    uint64_t next_order = 0;
    int64_t births = 0, deaths = 0;
    int64_t steps = 0;
    // time() is law_time + (steps - law_step) dt: set_contact_law may change dt.
    int64_t law_step = 0;
    double law_time = 0.0;  // [time] at law_step
    double now() const { return law_time + static_cast<double>(steps - law_step) * dt; }
    // Velocities are half a kick short between the grain steps of one step() or
    // advance() call (the second half kick of a step and the first of the next run
    // in one pass, as in the engine); finish_kick() ends every call.
    bool kick_pending = false;
    FrameClock clock;
    detail::FrameHistory history;  // before the last grain step of the last advance
    // Catches a b2World::Step that is not the field's (docs/embedding.md, "Misuse"):
    // it would move the bodies without the grains' reactions and leave the grains behind.
    std::optional<detail::WorldStepSentinel> sentinel;
    // Kinematic bodies driven along a box pulse (set_body_pulse): z(t) = z0 + pulse.at(t).z.
    struct DrivenBody {
        b2Body* body;
        BoxPulse pulse;
        double z0;  // [length]
    };
    std::vector<DrivenBody> driven;

    Impl(b2World* w, const GrainFieldDef& d)
        : def(d), world(w), law(d.granular.contact_law), dt(d.granular.time_step), kernel(d.fat_margin * d.granular.grain_diameter / b2_aabbExtension, d.granular.grain_diameter, d.granular.grain_mass),
          fixtures(def, kernel, *this),
          clock(d.granular.time_step * d.substeps_per_body_step, d.granular.max_substeps_per_frame) {
        if (!world) throw InvalidParameter("world", "nullptr", "a b2World");
        validate(def);
        kernel.set_motion_lead(def.motion_lead_steps, def.motion_lead_cap * def.granular.grain_diameter);
        if (def.sleep.enabled) {
            const b2Vec2 gv = world->GetGravity();
            const double g = std::hypot(static_cast<double>(gv.x), static_cast<double>(gv.y)),
                         d = def.granular.grain_diameter;
            if (!(g > 0.0))
                throw InvalidParameter("grain_field.sleep.enabled", "true in a world without gravity",
                                       "a world with gravity: the sleep speeds are in sqrt(|g| d)");
            const double v = std::sqrt(g * d), wake_speed = def.sleep.wake_speed * v;
            fixtures.enable_sleep_rules(wake_speed, def.sleep.wake_force * g);
            kernel.enable_sleep(def.sleep.speed * v, def.sleep.time * std::sqrt(d / g), wake_speed);
        }
        sentinel.emplace(world);
    }

    int32_t n() const { return kernel.size(); }
    arches::detail::GrainDyn& dyn(int32_t i) { return kernel.dyn()[i]; }
    const arches::detail::GrainDyn& dyn(int32_t i) const { return kernel.dyn()[i]; }
    double radius_of(int32_t i) const { return kernel.shapes()[i].radius; }
    double mass_of(int32_t i) const { return kernel.shapes()[i].mass; }
    double theta_of(int32_t i) const { return kernel.theta()[i]; }

    void event(ContactEvent::Kind kind, uint64_t order, int32_t i, int32_t j) {
        if (kind == ContactEvent::Kind::Begin)
            ++births;
        else
            ++deaths;
        if (observer) observer->on_contact_event({kind, steps, order, i, j});
    }

    [[noreturn]] void fault(const char* kind, double overlap, int32_t i) const {
        std::ostringstream os;
        os << "grain field blew up at step " << steps << ": " << kind << " overlap " << overlap << " at grain " << i
           << " (max_overlap " << def.granular.max_overlap << ")";
        throw SimulationFault(os.str());
    }

    // forget_body: the body's contacts end now, its ids are retired, its pulse released.
    void forget(const b2Body* body) {
        fixtures.forget(body);
        release_pulse(body);
    }

    // set_body_pulse's body released (clear_body_pulse, forget_body).
    void release_pulse(const b2Body* body) {
        driven.erase(std::remove_if(driven.begin(), driven.end(), [&](const DrivenBody& b) { return b.body == body; }),
                     driven.end());
    }

    // ---- one grain step ----

    // The second half kick of the last step, with the forces of its evaluation.
    void finish_kick() {
        if (!kick_pending) return;
        kick_pending = false;
        kernel.finish_kick(dt);
    }

    // ---- the kernel's events (arches/grain_kernel.h), grain-grain contacts ----

    void begin_contact(int64_t& formed_step, uint64_t& formed_order, int32_t i, int32_t j) override {
        formed_step = steps;
        formed_order = next_order++;
        event(ContactEvent::Kind::Begin, formed_order, i, j);
    }
    void end_contact(double& zeta, double& fn, double& ft, uint8_t& sliding, uint64_t order, int32_t i,
                     int32_t j) override {
        zeta = fn = ft = 0.0;
        sliding = 0;
        event(ContactEvent::Kind::End, order, i, j);
    }
    [[noreturn]] void overlap_fault(const char* kind, double overlap, int32_t i) override {
        fault(kind, overlap, i);
    }

    // ---- the coupling's events (fixture_coupling.h), grain-fixture contacts ----

    uint64_t take_formation_order() override { return next_order++; }
    int64_t current_step() const override { return steps; }
    void fixture_event(ContactEvent::Kind kind, uint64_t order, int32_t grain, int32_t id) override {
        event(kind, order, grain, id);
    }
    [[noreturn]] void fixture_overlap_fault(double overlap, int32_t grain) override {
        fault("grain-fixture", overlap, grain);
    }

    // One grain step (the engine's: kicks and drift, candidate list, pair loop),
    // then the grain-fixture contacts with the bodies at `tau`. store_forces: keep
    // the pairs' F_n, F_t (the last grain step of a step() call, as the engine).
    void grain_step(double tau, double gx, double gz, bool store_forces) {
        kernel.kick_and_drift(dt, gx, gz, kick_pending);
        kick_pending = true;
        kernel.pair_forces(law, dt, def.granular.max_overlap, store_forces, *this);
        fixtures.contact_forces(tau, law, dt);
        kernel.update_sleep(dt);  // the wake rules, then who falls asleep (nothing with sleeping off)
        ++steps;
    }

    // ---- removal ----

    struct Moved {
        uint64_t order;
        bool pair;
        size_t at;  // index in the kernel's pairs or in the coupling's contacts
    };

    // Grain i removed, the last grain taking its index (GrainField::remove_grain).
    void remove(int32_t i) {
        const int32_t last = n() - 1;
        const std::vector<arches::detail::Pair>& P = kernel.pairs();
        arches::detail::PairFormation* const PF = kernel.formation_data();
        std::vector<std::pair<uint64_t, std::pair<int32_t, int32_t>>> ended;  // (order, (i, j))
        std::vector<Moved> moved;
        for (size_t k = 0; k < P.size(); ++k) {
            const arches::detail::Pair& p = P[k];
            if (!p.touching) continue;
            if (p.i == i || p.j == i)
                ended.push_back({PF[k].formed_order, {p.i, p.j}});
            else if (p.i == last || p.j == last)
                moved.push_back({PF[k].formed_order, true, k});
        }
        std::vector<detail::FixtureContact>& F = fixtures.contacts();
        for (size_t k = 0; k < F.size(); ++k) {
            const detail::FixtureContact& f = F[k];
            if (f.grain == i)
                ended.push_back({f.formed_order, {i, f.id}});
            else if (f.grain == last)
                moved.push_back({f.formed_order, false, k});
        }
        std::sort(ended.begin(), ended.end());
        for (const auto& e : ended) event(ContactEvent::Kind::End, e.first, e.second.first, e.second.second);
        // Its sleeping partners lose a contact: they wake (after the renaming below).
        std::vector<int32_t> partners;
        for (const auto& e : ended) {
            const int32_t other = e.second.first == i ? e.second.second : e.second.first;
            if (other >= 0) partners.push_back(other == last ? i : other);
        }
        // The moved grain's contacts, in formation order: End under the old index...
        std::sort(moved.begin(), moved.end(), [](const Moved& a, const Moved& b) { return a.order < b.order; });
        for (const Moved& m : moved) {
            if (m.pair)
                event(ContactEvent::Kind::End, m.order, P[m.at].i, P[m.at].j);
            else
                event(ContactEvent::Kind::End, m.order, last, F[m.at].id);
        }
        // ... then Begin under the new one with new numbers, springs kept (the kernel
        // renames the pairs in remove_swap; their formation data go with them).
        for (const Moved& m : moved) {
            const uint64_t order = next_order++;
            if (m.pair) {
                PF[m.at].formed_step = steps;
                PF[m.at].formed_order = order;
                const int32_t other = P[m.at].i == last ? P[m.at].j : P[m.at].i;
                event(ContactEvent::Kind::Begin, order, std::min(other, i), std::max(other, i));
            } else {
                detail::FixtureContact& f = F[m.at];
                f.formed_step = steps;
                f.formed_order = order;
                event(ContactEvent::Kind::Begin, order, i, f.id);
            }
        }
        fixtures.remove_grain(i, last);
        kernel.remove_swap(i);
        history.remove_swap(static_cast<size_t>(i), static_cast<size_t>(n()) + 1);
        for (const int32_t p : partners) kernel.wake(p);
    }

    // last: the last coupling step of a step() call (its last grain step stores the pair forces).
    void couple(bool last) {
        if (world->IsLocked()) throw InvalidParameter("GrainField::step", "inside b2World::Step", "a call between steps");
        if (sentinel->moved()) {
            sentinel->acknowledge();  // reported once: an application that catches this may go on
            throw InvalidParameter("b2World::Step",
                                   "called by the application (the field's sentinel body moved since the field's "
                                   "last world step)",
                                   "GrainField::step() or advance() only: a direct Step moves the bodies without the "
                                   "grains' reactions and leaves the grains where they were");
        }
        const int32_t K = def.substeps_per_body_step;
        // Driven bodies first, so that the grains see this step's velocity: each ends
        // the world step at z0 + z(t + K dt), exactly up to float positions.
        const double t_now = now(), T_step = K * dt;
        for (const DrivenBody& b : driven) {
            const double z_end = b.z0 + b.pulse.at(t_now + T_step).z;
            const b2Vec2 v = b.body->GetLinearVelocity();
            b.body->SetLinearVelocity(
                b2Vec2(v.x, static_cast<float>((z_end - static_cast<double>(b.body->GetPosition().y)) / T_step)));
        }
        fixtures.gather(*world);
        const b2Vec2 g = world->GetGravity();
        for (int32_t k = 1; k <= K; ++k) grain_step(k * dt, g.x, g.y, last && k == K);
        const double T = K * dt;
        fixtures.apply_reactions(T);
        sentinel->before_step();
        world->Step(static_cast<float>(T), def.granular.velocity_iterations, def.granular.position_iterations);
        sentinel->after_step();
    }
};

// ---------------------------------------------------------------------------

GrainField::GrainField(b2World* world, const GrainFieldDef& def) : impl_(std::make_unique<Impl>(world, def)) {}
GrainField::~GrainField() = default;

const GrainFieldDef& GrainField::def() const { return impl_->def; }
b2World* GrainField::world() const { return impl_->world; }

int32_t GrainField::add_grain(const GrainDef& g) {
    Impl& s = *impl_;
    const std::string idx = "grain " + std::to_string(s.n());
    const double d = g.diameter > 0.0 ? g.diameter : s.def.granular.grain_diameter;
    const double m = g.mass > 0.0 ? g.mass : s.def.granular.grain_mass;
    if (!(std::isfinite(g.x) && std::isfinite(g.z) && std::isfinite(g.vx) && std::isfinite(g.vz) &&
          std::isfinite(g.omega) && std::isfinite(g.theta)))
        throw InvalidParameter(idx + " state", "not finite", "finite position, velocity and angle");
    if (!(d > 0.0 && std::isfinite(d))) throw InvalidParameter(idx + ".diameter", format_value(d), "> 0");
    if (!(m > 0.0 && std::isfinite(m))) throw InvalidParameter(idx + ".mass", format_value(m), "> 0");
    if (m < s.def.granular.grain_mass) {
        // The time step was checked against GranularDef's mass: a lighter grain must pass too.
        GranularDef check = s.def.granular;
        check.grain_mass = m;
        validate(check);
    }
    const int32_t i = s.n();
    const b2Vec2 grav = s.world->GetGravity();
    // Its first half kick takes its weight only (its contacts are evaluated in its first step).
    s.kernel.add({g.x, g.z, g.vx, g.vz, g.omega, m * grav.x, m * grav.y, 0.0}, g.theta, d, m);
    return i;
}

void GrainField::add_configuration(const Configuration& c, double dx, double dz) {
    Impl& s = *impl_;
    if (s.n() > 0)
        throw InvalidParameter("add_configuration", std::to_string(s.n()) + " grains in the field",
                               "an empty field to load into");
    if (s.world->IsLocked())
        throw InvalidParameter("add_configuration", "inside b2World::Step", "a call between steps");
    const size_t N = c.grains.size();
    const bool sized = !c.diameters.empty() || !c.masses.empty();
    if (sized && (c.diameters.size() != N || c.masses.size() != N))
        throw InvalidParameter("configuration.diameters", std::to_string(c.diameters.size()) + " diameters and " +
                                                              std::to_string(c.masses.size()) + " masses",
                               "none, or one each for the " + std::to_string(N) + " grains");
    for (const ContactState& k : c.contacts)  // before any change
        if (k.i < 0 || static_cast<size_t>(k.i) >= N || k.j >= static_cast<int64_t>(N) || (k.j >= 0 && k.j <= k.i))
            throw InvalidParameter("configuration contact " + std::to_string(k.i) + "-" + std::to_string(k.j),
                                   "out of range", "grain indices i < j below " + std::to_string(N) +
                                                       " (or j a wall or body id)");
    for (size_t k = 0; k < N; ++k) {
        const GrainState& g = c.grains[k];
        add_grain({g.x + dx, g.z + dz, g.vx, g.vz, g.omega, g.theta, sized ? c.diameters[k] : c.grain_diameter,
                   sized ? c.masses[k] : c.grain_mass});
    }
    // The forces of the saved step on each grain (its weight is already there), for
    // its first half kick; the contacts' histories.
    std::vector<KernelContact> pairs;
    std::vector<const ContactState*> saved_fixture_contacts;
    for (const ContactState& k : c.contacts) {
        const ContactFrame f{k.nx, k.nz};
        const double Fx = f.force_x(k.normal_force, k.tangential_force),
                     Fz = f.force_z(k.normal_force, k.tangential_force);
        s.dyn(k.i).fx += Fx;
        s.dyn(k.i).fz += Fz;
        s.dyn(k.i).tq += s.radius_of(k.i) * k.tangential_force;
        if (k.j >= 0) {
            s.dyn(k.j).fx -= Fx;
            s.dyn(k.j).fz -= Fz;
            s.dyn(k.j).tq += s.radius_of(k.j) * k.tangential_force;
            pairs.push_back({k.i, k.j, k.zeta, k.normal_force, k.tangential_force, k.sliding, k.formed_step,
                             k.formed_order});
        } else {
            saved_fixture_contacts.push_back(&k);  // a fixture's (by id) or a wall of the paper's box
        }
    }
    s.kernel.restore_contacts(pairs);
    s.fixtures.restore(*s.world, saved_fixture_contacts);
    s.steps = c.step;
    s.law_step = c.step;
    s.law_time = c.time > 0.0 && std::isfinite(c.time) ? c.time : static_cast<double>(c.step) * s.dt;
    // Births of the restored contacts, in formation order.
    std::vector<std::pair<uint64_t, std::pair<int32_t, int32_t>>> born;
    for (const KernelContact& k : pairs) born.push_back({k.formed_order, {k.i, k.j}});
    for (const detail::FixtureContact& f : s.fixtures.contacts()) born.push_back({f.formed_order, {f.grain, f.id}});
    std::sort(born.begin(), born.end());
    for (const auto& b : born) {
        s.next_order = std::max(s.next_order, b.first + 1);
        s.event(ContactEvent::Kind::Begin, b.first, b.second.first, b.second.second);
    }
}

int32_t GrainField::grain_count() const { return impl_->n(); }

void GrainField::remove_grain(int32_t i) {
    Impl& s = *impl_;
    if (i < 0 || i >= s.n())
        throw InvalidParameter("remove_grain index", std::to_string(i),
                               "a grain index in [0, " + std::to_string(s.n()) + ")");
    s.remove(i);
}

bool GrainField::overlaps_grain(double x, double z, double r) const {
    Impl& s = *impl_;
    s.kernel.query(x - r, z - r, x + r, z + r, s.near);
    for (const int32_t g : s.near) {
        const double dx = s.dyn(g).x - x, dz = s.dyn(g).z - z, reach = r + s.radius_of(g);
        if (dx * dx + dz * dz < reach * reach) return true;
    }
    return false;
}

GrainState GrainField::grain(int32_t i) const {
    const Impl& s = *impl_;
    check_grain_index(i, s.n());
    return {s.dyn(i).x, s.dyn(i).z, s.theta_of(i), s.dyn(i).vx, s.dyn(i).vz, s.dyn(i).om};
}

double GrainField::grain_diameter(int32_t i) const {
    check_grain_index(i, impl_->n());
    return 2.0 * impl_->radius_of(i);
}

double GrainField::grain_mass(int32_t i) const {
    check_grain_index(i, impl_->n());
    return impl_->mass_of(i);
}

void GrainField::set_body_pulse(b2Body* body, const BoxPulse& pulse) {
    Impl& s = *impl_;
    if (!body || body->GetWorld() != s.world)
        throw InvalidParameter("set_body_pulse body", body ? "a body of another world" : "nullptr",
                               "a kinematic body of the field's world");
    if (body->GetType() != b2_kinematicBody)
        throw InvalidParameter("set_body_pulse body", body->GetType() == b2_dynamicBody ? "dynamic" : "static",
                               "a kinematic body (b2_kinematicBody): only its velocity is set, so a dynamic one "
                               "would also be moved by its forces and a static one never moves");
    if (!(std::isfinite(pulse.amplitude) && std::isfinite(pulse.start_time) && pulse.angular_frequency > 0.0 &&
          std::isfinite(pulse.angular_frequency)))
        throw InvalidParameter("set_body_pulse pulse", format_value(pulse.amplitude),
                               "a finite amplitude and start time and a finite angular frequency > 0");
    const double z0 = static_cast<double>(body->GetPosition().y) - pulse.at(time()).z;
    clear_body_pulse(body);
    s.driven.push_back({body, pulse, z0});
}

void GrainField::forget_body(const b2Body* body) {
    if (!body || body->GetWorld() != impl_->world)
        throw InvalidParameter("forget_body body", body ? "a body of another world" : "nullptr",
                               "a body of the field's world");
    if (impl_->world->IsLocked()) throw InvalidParameter("forget_body", "inside b2World::Step", "a call between steps");
    impl_->forget(body);
}

void GrainField::clear_body_pulse(b2Body* body) { impl_->release_pulse(body); }

void GrainField::step(int64_t couplings) {
    for (int64_t c = 0; c < couplings; ++c) impl_->couple(c + 1 == couplings);
    impl_->finish_kick();
}

int64_t GrainField::step_count() const { return impl_->steps; }
double GrainField::time() const { return impl_->now(); }

void GrainField::set_contact_law(const GranularDef& law) {
    Impl& s = *impl_;
    const GranularDef next = adopt_law(s.def.granular, law);  // before any change
    s.law_time = time();
    s.law_step = s.steps;
    s.def.granular = next;
    s.law = next.contact_law;
    s.dt = next.time_step;
    s.clock = FrameClock(next.time_step * s.def.substeps_per_body_step, next.max_substeps_per_frame);
    s.kernel.wake_all();  // every force changes
}

FrameReport GrainField::advance(double frame_dt) {
    Impl& s = *impl_;
    const FrameReport r = s.clock.advance(frame_dt);
    if (r.substeps > 1) step(r.substeps - 1);
    if (r.substeps >= 1) {
        s.history.record(static_cast<size_t>(s.n()), [&](size_t i) {
            return detail::FramePose{s.dyn(i).x, s.dyn(i).z, s.theta_of(i)};
        });
        step(1);
    }
    return r;
}

int64_t GrainField::dropped_steps_total() const { return impl_->clock.dropped_steps_total(); }

void GrainField::fill_positions(float* xz, double alpha) const {
    const Impl& s = *impl_;
    s.history.fill_positions(xz, static_cast<size_t>(s.n()), alpha,
                             [&](size_t i) { return detail::FramePosition{s.dyn(i).x, s.dyn(i).z}; });
}

void GrainField::fill_angles(float* angle, double alpha) const {
    const Impl& s = *impl_;
    s.history.fill_angles(angle, static_cast<size_t>(s.n()), alpha, [&](size_t i) { return s.theta_of(i); });
}

void GrainField::fill_diameters(float* diameter) const {
    const Impl& s = *impl_;
    for (int32_t i = 0; i < s.n(); ++i) diameter[i] = static_cast<float>(2.0 * s.radius_of(i));
}

void GrainField::fill_scalars(GranularPile::GrainScalar scalar, float* out) const {
    const Impl& s = *impl_;
    const size_t N = static_cast<size_t>(s.n());
    if (scalar == GranularPile::GrainScalar::Speed) {
        for (size_t i = 0; i < N; ++i) out[i] = static_cast<float>(std::hypot(s.dyn(i).vx, s.dyn(i).vz));
        return;
    }
    detail::fill_configuration_scalars(scalar, configuration(), out);
}

void GrainField::set_contact_observer(ContactObserver* observer) { impl_->observer = observer; }

Configuration GrainField::configuration() const {
    const Impl& s = *impl_;
    Configuration c;
    c.step = s.steps;
    c.time = time();
    c.grain_diameter = s.def.granular.grain_diameter;
    c.grain_mass = s.def.granular.grain_mass;
    bool poly = false;
    for (int32_t i = 0; i < s.n(); ++i) {
        c.grains.push_back({s.dyn(i).x, s.dyn(i).z, s.theta_of(i), s.dyn(i).vx, s.dyn(i).vz, s.dyn(i).om});
        poly = poly || 2.0 * s.radius_of(i) != c.grain_diameter || s.mass_of(i) != c.grain_mass;
    }
    if (poly) {
        for (int32_t i = 0; i < s.n(); ++i) {
            c.diameters.push_back(2.0 * s.radius_of(i));
            c.masses.push_back(s.mass_of(i));
        }
    }
    const std::vector<arches::detail::Pair>& P = s.kernel.pairs();
    for (size_t k = 0; k < P.size(); ++k) {
        const arches::detail::Pair& p = P[k];
        const arches::detail::PairFormation& q = s.kernel.formation()[k];
        if (!p.touching) continue;
        const double dx = s.dyn(p.j).x - s.dyn(p.i).x, dz = s.dyn(p.j).z - s.dyn(p.i).z, r = std::sqrt(dx * dx + dz * dz);
        if (!(r > 0.0)) continue;
        const ContactFrame n = frame_along<Normalise::ByDivision>(dx, dz, r);
        const double ov = pair_overlap(s.radius_of(p.i) + s.radius_of(p.j), r);
        const ContactPoint cp = contact_point(s.dyn(p.i).x, s.dyn(p.i).z, s.radius_of(p.i), ov, n.nx, n.nz);
        c.contacts.push_back({p.i, p.j, n.nx, n.nz, cp.x, cp.z, ov, p.zeta, q.fn, q.ft, p.sliding != 0,
                              q.formed_step, q.formed_order});
    }
    if (s.def.fixture_contacts_in_configuration)
        for (const BodyContact& b : body_contacts())
            c.contacts.push_back({b.grain, b.id, b.nx, b.nz, b.px, b.pz, b.overlap, b.zeta, b.normal_force,
                                  b.tangential_force, b.sliding, b.formed_step, b.formed_order});
    return c;
}

std::vector<BodyContact> GrainField::body_contacts() const {
    const detail::FixtureCoupling& f = impl_->fixtures;
    std::vector<BodyContact> out;
    out.reserve(f.contacts().size());
    for (size_t k = 0; k < f.contacts().size(); ++k) out.push_back(f.body_contact(k));
    return out;
}

void GrainField::body_reaction(const b2Body* body, double& fx, double& fz, double& torque) const {
    impl_->fixtures.reaction(body, fx, fz, torque);
}

int64_t GrainField::broadphase_moves() const { return impl_->kernel.reinsertions(); }

bool GrainField::grain_asleep(int32_t i) const {
    check_grain_index(i, impl_->n());
    return impl_->kernel.asleep(i);
}
int32_t GrainField::asleep_count() const { return impl_->kernel.asleep_count(); }
int64_t GrainField::sleeps_total() const { return impl_->kernel.sleeps_total(); }
int64_t GrainField::wakes_total() const { return impl_->kernel.wakes_total(); }
void GrainField::wake_grains() { impl_->kernel.wake_all(); }

GranularStats GrainField::stats() const {
    const Impl& s = *impl_;
    GranularStats st;
    st.grains = s.n();
    for (int32_t i = 0; i < s.n(); ++i) {
        const double m = s.mass_of(i), d = 2.0 * s.radius_of(i), I = m * d * d / 8.0;
        const double v2 = s.dyn(i).vx * s.dyn(i).vx + s.dyn(i).vz * s.dyn(i).vz;
        st.kinetic_energy += 0.5 * m * v2 + 0.5 * I * s.dyn(i).om * s.dyn(i).om;
        st.max_speed = std::max(st.max_speed, std::sqrt(v2));
    }
    for (const arches::detail::Pair& p : s.kernel.pairs()) {
        if (!p.touching) continue;
        ++st.contacts;
        if (p.sliding) ++st.sliding_contacts;
        const double dx = s.dyn(p.j).x - s.dyn(p.i).x, dz = s.dyn(p.j).z - s.dyn(p.i).z;
        st.max_overlap = std::max(st.max_overlap, s.radius_of(p.i) + s.radius_of(p.j) - std::sqrt(dx * dx + dz * dz));
    }
    for (const detail::FixtureContact& f : s.fixtures.contacts()) {
        ++st.contacts;
        ++st.wall_contacts;
        if (f.sliding) ++st.sliding_contacts;
        st.max_overlap = std::max(st.max_overlap, f.touch.overlap);
    }
    st.births_total = s.births;
    st.deaths_total = s.deaths;
    return st;
}

}  // namespace arches::box2d
