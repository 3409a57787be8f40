// The emitter and the sink of an embedded pile.
#include "arches/box2d/emitter.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "arches/box2d/grain_field.h"
#include "arches/box2d/granular_pile.h"
#include "arches/errors.h"

namespace arches::box2d {
namespace {

// Is a disk of radius r at (x, z) free of grains and of other fixtures' boxes?
// The grains of a GranularPile are bodies of the world; those of a GrainField are
// not (the field answers for them, and the world's fixtures are all obstacles).
class FreePlace : public b2QueryCallback {
public:
    FreePlace(const GranularPile* pile, double x, double z, double r, const b2AABB& box)
        : pile_(pile), x_(x), z_(z), r_(r), box_(box) {}
    bool ReportFixture(b2Fixture* f) override {
        if (pile_ && pile_->grain_index(f->GetBody()) >= 0) {
            const b2Vec2 c = f->GetBody()->GetPosition();
            // Centres r + R_i apart: d for grains of the pile's one size (its circle
            // radius d / 2 is exact in float for the reduced d = 1).
            const double dx = c.x - x_, dz = c.y - z_, reach = r_ + static_cast<double>(f->GetShape()->m_radius);
            if (dx * dx + dz * dz < reach * reach) free_ = false;
        } else {
            for (int32 k = 0; k < f->GetShape()->GetChildCount(); ++k)
                if (b2TestOverlap(box_, f->GetAABB(k))) free_ = false;
        }
        return free_;  // stop at the first obstacle
    }
    bool free() const { return free_; }

private:
    const GranularPile* pile_;
    double x_, z_, r_;
    b2AABB box_;
    bool free_ = true;
};

bool free_place(const GranularPile& pile, double x, double z, double r, const b2AABB& box) {
    FreePlace query(&pile, x, z, r, box);
    pile.world()->QueryAABB(&query, box);
    return query.free();
}
bool free_place(const GrainField& field, double x, double z, double r, const b2AABB& box) {
    if (field.overlaps_grain(x, z, r)) return false;  // centres r + R_i apart, as for the pile
    FreePlace query(nullptr, x, z, r, box);
    field.world()->QueryAABB(&query, box);
    return query.free();
}
double grain_diameter(const GranularPile& pile) { return pile.def().grain_diameter; }
double grain_diameter(const GrainField& field) { return field.def().granular.grain_diameter; }
double grain_mass(const GranularPile& pile) { return pile.def().grain_mass; }
double grain_mass(const GrainField& field) { return field.def().granular.grain_mass; }
b2Vec2 grain_position(const GranularPile& pile, int32_t i) { return pile.grain_body(i)->GetPosition(); }
b2Vec2 grain_position(const GrainField& field, int32_t i) {
    const GrainState g = field.grain(i);
    return b2Vec2(static_cast<float>(g.x), static_cast<float>(g.z));
}

}  // namespace

void validate(const EmitterDef& d) {
    for (auto [v, name] : {std::pair{d.region.x_min, "emitter.region.x_min"}, {d.region.x_max, "emitter.region.x_max"},
                           {d.region.z_min, "emitter.region.z_min"}, {d.region.z_max, "emitter.region.z_max"},
                           {d.vx, "emitter.vx"}, {d.vz, "emitter.vz"}})
        require_finite(name, v);
    if (!(d.region.x_max > d.region.x_min))
        throw InvalidParameter("emitter.region.x_max", format_value(d.region.x_max),
                               "> x_min = " + format_value(d.region.x_min));
    if (!(d.region.z_max > d.region.z_min))
        throw InvalidParameter("emitter.region.z_max", format_value(d.region.z_max),
                               "> z_min = " + format_value(d.region.z_min));
    require_non_negative("emitter.rate", d.rate);
    if (d.attempts < 1) throw InvalidParameter("emitter.attempts", std::to_string(d.attempts), ">= 1");
    if (d.max_grains < -1)
        throw InvalidParameter("emitter.max_grains", std::to_string(d.max_grains), ">= 0, or -1 for no limit");
    try {
        validate(d.sizes);
    } catch (const InvalidParameter& e) {  // the same check, under the emitter's key
        const std::string field = e.parameter().substr(e.parameter().find('.') + 1);  // size_distribution.ratio
        throw InvalidParameter("emitter.sizes." + field, e.value(), e.expected());
    }
}

Emitter::Emitter(const EmitterDef& def) : def_(def), state_(def.seed) { validate(def_); }

double Emitter::uniform() {
    // SplitMix64 (Steele, Lea & Flood 2014): the same stream on every platform,
    // unlike std::uniform_real_distribution. The top 53 bits give [0, 1).
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
}

template <class Grains>
int32_t Emitter::emit(Grains& pile, double elapsed) {
    require_non_negative("emitter elapsed time", elapsed);
    due_ += def_.rate * elapsed;
    const double whole = std::floor(due_ + 1e-9);  // rounding slack, as FrameClock's
    due_ = std::max(0.0, due_ - whole);
    int64_t n = static_cast<int64_t>(whole);
    if (def_.max_grains >= 0) n = std::min<int64_t>(n, def_.max_grains - emitted_ - skipped_);
    const Region& g = def_.region;
    const bool sized = def_.sizes.kind != SizeDistributionKind::Monodisperse;
    int32_t added = 0;
    for (int64_t k = 0; k < n; ++k) {
        // The grain's size first (one draw, none for one size), then its placements.
        const double relative = sized ? relative_diameter(def_.sizes, uniform()) : 1.0;
        const double diameter = grain_diameter(pile) * relative;
        const double mass = def_.mass == MassRule::Area ? grain_mass(pile) * relative * relative : grain_mass(pile);
        const double r = 0.5 * diameter;
        bool placed = false;
        for (int32_t a = 0; a < def_.attempts && !placed; ++a) {
            // Centres in the region shrunk by a radius (the whole region if it is narrower).
            const double x_lo = std::min(g.x_min + r, 0.5 * (g.x_min + g.x_max));
            const double z_lo = std::min(g.z_min + r, 0.5 * (g.z_min + g.z_max));
            const double x = x_lo + uniform() * (g.x_max + g.x_min - 2.0 * x_lo);
            const double z = z_lo + uniform() * (g.z_max + g.z_min - 2.0 * z_lo);
            b2AABB box;
            box.lowerBound.Set(static_cast<float>(x - r), static_cast<float>(z - r));
            box.upperBound.Set(static_cast<float>(x + r), static_cast<float>(z + r));
            if (!free_place(pile, x, z, r, box)) continue;
            GrainDef grain{x, z, def_.vx, def_.vz};
            if (sized) {  // 0: the pile's own, so one size keeps its grains as they were
                grain.diameter = diameter;
                grain.mass = mass;
            }
            pile.add_grain(grain);
            placed = true;
        }
        if (placed) {
            ++emitted_;
            ++added;
        } else {
            ++skipped_;
        }
    }
    return added;
}

int32_t Emitter::update(GranularPile& pile, double elapsed) { return emit(pile, elapsed); }
int32_t Emitter::update(GrainField& field, double elapsed) { return emit(field, elapsed); }

namespace {
template <class Grains>
int32_t remove_in(Grains& pile, const Region& region) {
    // From the last grain down: remove_grain moves the last grain (already looked
    // at) into the hole.
    int32_t removed = 0;
    for (int32_t i = pile.grain_count() - 1; i >= 0; --i) {
        const b2Vec2 p = grain_position(pile, i);
        if (p.x >= region.x_min && p.x <= region.x_max && p.y >= region.z_min && p.y <= region.z_max) {
            pile.remove_grain(i);
            ++removed;
        }
    }
    return removed;
}
}  // namespace

int32_t remove_grains_in(GranularPile& pile, const Region& region) { return remove_in(pile, region); }
int32_t remove_grains_in(GrainField& field, const Region& region) { return remove_in(field, region); }

}  // namespace arches::box2d
