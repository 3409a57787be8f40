#include "field_scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "arches/box_motion.h"
#include "arches/errors.h"
#include "arches/rng.h"
#include "arches/supports.h"

namespace arches::viewer {

const box2d::GranularDef& default_field_law() {
    static const box2d::GranularDef law = box2d::game_preset();
    return law;
}

namespace {
// A fresh pile's triangular lattice. Measured at N = 600 (game preset): pitch 1.05 d
// settles to 6e-4 m g d a grain in 10 time units; 1.1 d still rang at 4e-3 after 15,
// and a square lattice of 1.1 d (34 % taller than the pile) bounced for 20.
constexpr double kPitch = 1.05;       // neighbours' distance [d]
constexpr double kShift = 0.01;       // largest shift of a site, per axis [d]: pitch - 2 sqrt(2) shift > 1
constexpr double kStartSpeed = 0.05;  // largest start velocity, per component [sqrt(gd)]
const double kRow = 0.5 * std::sqrt(3.0) * kPitch;  // the rows' distance [d]
constexpr double kHeadroom = 20.0;    // the container's walls above the lattice's top [d]: taps and boxes
}  // namespace

void validate(const FieldDef& def) {
    if (def.start) {
        if (!(def.start->box_width >= 3.0 && std::isfinite(def.start->box_width)))
            throw InvalidParameter("--load", "a frame of box width " + format_value(def.start->box_width),
                                   "a frame of a box at least 3 d wide (--path field builds its container from it)");
        if (def.start->grains.empty()) throw InvalidParameter("--load", "a frame without grains", "N >= 1");
    } else if (def.grains < 1) {
        throw InvalidParameter("--grains", std::to_string(def.grains), "N >= 1 (--path field)");
    }
    if (!(def.box_width == 0.0 || def.box_width >= 3.0))
        throw InvalidParameter("--box-width", format_value(def.box_width),
                               "L >= 3 d, or 0 for 12.39 N/512 d (--path field)");
    if (!(def.presettle_time >= 0.0 && std::isfinite(def.presettle_time)))
        throw InvalidParameter("--presettle", format_value(def.presettle_time), "a time >= 0 [sqrt(d/g)]");
}

FieldScene::FieldScene(const FieldDef& def) {
    validate(def);
    width_ = def.start                ? def.start->box_width
             : def.box_width > 0.0    ? def.box_width
                                      : std::max(3.0, field_box_width(def.grains));
    box2d::GrainFieldDef fd;
    fd.granular = def.law;
    fd.fat_margin = def.fat_margin;
    fd.motion_lead_steps = def.motion_lead_steps;
    fd.sleep = def.sleep;
    field_ = std::make_unique<box2d::GrainField>(&world_, fd);

    // Sites from 0.5 d + the gap off the walls; odd rows shifted by half a pitch.
    const double gap = kPitch - 1.0;
    const int32_t columns = 1 + static_cast<int32_t>(std::floor((width_ - 1.0 - 2.0 * gap - 0.5 * kPitch) / kPitch));
    const int32_t rows = (def.grains + columns - 1) / columns;
    if (def.start) {  // the walls kHeadroom above the loaded frame's highest centre
        double top = 0.0;
        for (const GrainState& g : def.start->grains) top = std::max(top, g.z - def.start->box_z);
        height_ = top + kHeadroom;
    } else {
        height_ = 0.5 + gap + (rows - 1) * kRow + kHeadroom;
    }

    // The container: a kinematic chain U, inside on the chain's right (one-sided
    // edges); no skin, so the walls are the drawn segments (a chain's
    // b2_polygonRadius, reset by CreateFixture's copy, is cleared on the fixture).
    b2BodyDef bd;
    bd.type = b2_kinematicBody;
    container_ = world_.CreateBody(&bd);
    const float L = static_cast<float>(width_), H = static_cast<float>(height_);
    const b2Vec2 u[4] = {b2Vec2(L, H), b2Vec2(L, 0.0f), b2Vec2(0.0f, 0.0f), b2Vec2(0.0f, H)};
    b2ChainShape chain;
    chain.CreateChain(u, 4, b2Vec2(L, H + 1.0f), b2Vec2(0.0f, H + 1.0f));
    container_->CreateFixture(&chain, 0.0f)->GetShape()->m_radius = 0.0f;

    Rng rng(def.seed);
    if (def.start) field_->add_configuration(*def.start, 0.0, -def.start->box_z);
    for (int32_t k = 0; !def.start && k < def.grains; ++k) {
        box2d::GrainDef g;
        const int32_t row = k / columns, column = k % columns;
        g.x = 0.5 + gap + (column + (row % 2 ? 0.5 : 0.0)) * kPitch + rng.uniform(-kShift, kShift);
        g.z = 0.5 + gap + row * kRow + rng.uniform(-kShift, kShift);
        g.vx = rng.uniform(-kStartSpeed, kStartSpeed);
        g.vz = rng.uniform(-kStartSpeed, kStartSpeed);
        field_->add_grain(g);
    }
    field_->step(static_cast<int64_t>(std::llround(def.presettle_time / def.law.time_step)));
    refresh_positions();
}

FieldScene::~FieldScene() {
    drag_.release();
    field_.reset();  // before the world it reads
}

void FieldScene::refresh_positions() {
    xz_.resize(2 * static_cast<size_t>(field_->grain_count()));
    field_->fill_positions(xz_.data());
    diameters_.resize(static_cast<size_t>(field_->grain_count()));
    field_->fill_diameters(diameters_.data());  // a loaded polydisperse frame: each grain its size
}

void FieldScene::step(int64_t steps) {
    drag_.follow(static_cast<double>(steps) * law().time_step);  // the target moves with the frame's time
    field_->step(steps);
    refresh_positions();
}

void FieldScene::tap(double gamma) {
    if (tapping()) return;
    const BoxPulse pulse = BoxPulse::tap(gamma, field_->time());
    field_->set_body_pulse(container_, pulse);
    tap_end_ = pulse.end_time();
}
bool FieldScene::tapping() const { return field_->time() < tap_end_; }

void FieldScene::drop_box(double x) { boxes_.push_back(drop_demo_box(world_, x, top_z())); }

bool FieldScene::grab(b2Vec2 point) {
    release();
    if (drag_.grab(point)) return true;  // a box
    // The grain whose disk holds the point (the nearest centre if several).
    int32_t found = -1;
    double best = INFINITY;
    for (int32_t i = 0; i < field_->grain_count(); ++i) {
        const double dx = xz_[2 * i] - point.x, dz = xz_[2 * i + 1] - point.y, d2 = dx * dx + dz * dz;
        const double ri = 0.5 * diameters_[static_cast<size_t>(i)];
        if (d2 <= ri * ri && d2 < best) {
            best = d2;
            found = i;
        }
    }
    if (found < 0) return false;
    const GrainState g = field_->grain(found);
    // Its own size and mass (a loaded frame may hold grains of several), exact, so
    // that the grain returned on release is the one taken.
    held_diameter_ = field_->grain_diameter(found);
    held_mass_ = field_->grain_mass(found);
    const double r = 0.5 * held_diameter_;
    field_->remove_grain(found);
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(g.x), static_cast<float>(g.z));
    bd.angle = static_cast<float>(g.theta);
    bd.linearVelocity.Set(static_cast<float>(g.vx), static_cast<float>(g.vz));
    bd.angularVelocity = static_cast<float>(g.omega);
    held_ = world_.CreateBody(&bd);
    b2CircleShape disk;
    disk.m_radius = static_cast<float>(r);
    b2FixtureDef fix;
    fix.shape = &disk;
    // The grain's mass m (I = m d^2 / 8, a disk's): density m / (pi r^2).
    fix.density = static_cast<float>(held_mass_ / (M_PI * r * r));
    fix.friction = 0.5f;
    held_->CreateFixture(&fix);
    refresh_positions();
    if (drag_.grab(point)) return true;
    return_held_grain();  // not expected: the disk holds the point
    return false;
}

void FieldScene::release() {
    drag_.release();
    return_held_grain();
}

void FieldScene::return_held_grain() {
    if (!held_) return;
    box2d::GrainDef g;
    g.x = held_->GetPosition().x;
    g.z = held_->GetPosition().y;
    g.theta = held_->GetAngle();
    g.vx = held_->GetLinearVelocity().x;
    g.vz = held_->GetLinearVelocity().y;
    g.omega = held_->GetAngularVelocity();
    g.diameter = held_diameter_;
    g.mass = held_mass_;
    field_->forget_body(held_);  // the next grab's disk may take this one's memory
    world_.DestroyBody(held_);
    held_ = nullptr;
    field_->add_grain(g);
    refresh_positions();
}

SceneCounts FieldScene::counts() const {
    const box2d::GranularStats s = field_->stats();
    SceneCounts n;
    n.time = time();
    n.grains = s.grains;
    n.contacts = s.contacts;
    n.births = s.births_total;
    const size_t count = xz_.size() / 2;
    for (size_t i = 0; i < count; ++i) n.mean_z += xz_[2 * i + 1];
    if (count > 0) n.mean_z /= static_cast<double>(count);
    n.top_z = top_z();
    return n;
}

double FieldScene::top_z() const {
    double top = 0.0;
    for (size_t i = 1; i < xz_.size(); i += 2) top = std::max<double>(top, xz_[i]);
    return top;
}

WorldRect FieldScene::extent() const {
    std::vector<b2Body*> bodies = boxes_;
    if (held_) bodies.push_back(held_);  // a dragged grain stays in view
    return fit_extent(width_, top_z(), bodies);
}

void FieldScene::draw(TriangleBatch& batch, const WorldToScreen& view, double /*wall_top*/, const ViewOptions& o,
                      ColourScale& scale) {
    const size_t count = xz_.size() / 2;
    scalars_.resize(count);
    using Scalar = box2d::GranularPile::GrainScalar;
    field_->fill_scalars(o.colour == ColourBy::StressTrace      ? Scalar::StressTrace
                         : o.colour == ColourBy::ArchMembership ? Scalar::ArchId
                                                                : Scalar::Speed,
                         scalars_.data());
    const std::vector<Rgba> fill = grain_colours(o.colour, scalars_, scale);
    const float half_px = static_cast<float>(0.5 * view.pixels_per_length());  // a diameter to a radius [px]
    disks_.resize(count);
    for (size_t i = 0; i < count; ++i) {
        const ImVec2 p = view.to_screen(xz_[2 * i], xz_[2 * i + 1]);
        disks_[i] = {p.x, p.y, half_px * diameters_[i], fill[i]};
    }
    add_grain_points(batch, disks_);
    if (o.show_arches || o.show_forces) {
        // The analysis of the live configuration (grain-fixture contacts included):
        // off by default on this path, as at 20 000 grains it costs more than the step.
        const Configuration c = field_->configuration();
        draw_contact_overlays(batch, view, c, find_arches(c, find_supports(c)), o);
    }
    std::vector<b2Body*> bodies = boxes_;
    bodies.push_back(container_);
    if (held_) bodies.push_back(held_);
    draw_bodies(batch, view, bodies);
}

}  // namespace arches::viewer
