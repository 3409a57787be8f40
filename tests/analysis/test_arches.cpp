// MSCs and arches on hand-made configurations, and none in a sequential deposit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "arches/arch_finder.h"
#include "arches/rng.h"
#include "arches/supports.h"
#include "hand_made_configuration.h"

namespace arches {
namespace {

using test::HandMadeConfiguration;
using test::bridge_over_gap;
using test::polar;

TEST(Arches, TwoDiskArchBetweenWalls) {
    // Two grains side by side spanning a box two diameters wide, held by the
    // walls: every contact point is level with the centres, which counts as
    // below, so each grain is supported by its wall and its neighbour.
    HandMadeConfiguration h(2.0);
    const int a = h.grain(0.5, 5.0), b = h.grain(1.5, 5.0);
    h.contact(a, kLeftWall, 0);
    h.contact(b, kRightWall, 1);
    h.contact(a, b, 2);
    const Supports s = find_supports(h.get());
    const ArchStructure arches = find_arches(h.get(), s);
    EXPECT_EQ(s.grains[a].other[0], kLeftWall);
    EXPECT_EQ(s.grains[a].other[1], b);
    EXPECT_EQ(arches.msc_count, 1);
    ASSERT_EQ(arches.arches.size(), 1u);
    EXPECT_EQ(arches.arches[0].size(), 2);
    EXPECT_EQ(arches.grains_in_arches, 2);
    EXPECT_DOUBLE_EQ(arches.arches[0].span, 2.0);  // centres 1 apart, + d
    EXPECT_EQ(arches.is_msc[2], 1);                // the grain-grain contact
    EXPECT_EQ(arches.is_msc[0] + arches.is_msc[1], 0);  // walls never form an MSC
}

TEST(Arches, ThreeDiskArchBetweenWalls) {
    HandMadeConfiguration h(3.0);
    for (int k = 0; k < 3; ++k) h.grain(0.5 + k, 7.0);
    h.contact(0, kLeftWall, 0);
    h.contact(2, kRightWall, 1);
    h.contact(0, 1, 2);
    h.contact(1, 2, 3);
    const ArchStructure arches = find_arches(h.get(), find_supports(h.get()));
    ASSERT_EQ(arches.arches.size(), 1u);
    EXPECT_EQ(arches.arches[0].size(), 3);
    EXPECT_EQ(arches.msc_count, 2);
    EXPECT_DOUBLE_EQ(arches.arches[0].span, 3.0);
}

TEST(Arches, ThreeDiskArchOnBases) {
    HandMadeConfiguration h = bridge_over_gap();
    const Supports s = find_supports(h.get());
    EXPECT_EQ(s.grains[2].other[0], 0);  // A on X and B
    EXPECT_EQ(s.grains[2].other[1], 3);
    EXPECT_EQ(s.grains[3].other[0], 2);  // B on A and C
    EXPECT_EQ(s.grains[3].other[1], 4);
    EXPECT_EQ(s.grains[0].count, 1);     // X on the floor alone
    const ArchStructure arches = find_arches(h.get(), s);
    ASSERT_EQ(arches.arches.size(), 1u);
    EXPECT_EQ(arches.arches[0].grains, (std::vector<int32_t>{2, 3, 4}));
    EXPECT_EQ(arches.arch_of_grain[0], -1);  // bases are not in the arch
    EXPECT_EQ(arches.msc_count, 2);
    EXPECT_NEAR(arches.arches[0].span, 2.0 * std::cos(M_PI / 6.0) + 1.0, 1e-12);
}

// Geometric sequential deposition (Visscher-Bolsterli): disks dropped one at a
// time at random x fall vertically, then roll down over the disk they hit
// until a second contact (disk, wall) makes them stable, or they reach the
// floor. Every contact is born when the upper disk lands, so the recorded
// formation order is exactly that of a sequential deposit.
class SequentialDeposit {
public:
    explicit SequentialDeposit(double width) : h_(width) {}
    const HandMadeConfiguration& configuration() const { return h_; }
    int placed() const { return static_cast<int>(h_.get().grains.size()); }

    /// Drops a disk at x; returns false (nothing placed) in rare jammed cases.
    bool drop(double x) {
        double z = 1e9;
        int on = fall(x, z);
        std::vector<int32_t> contacts;  // grain indices or WallIds, in order of birth
        if (on < 0) return place(x, 0.5, {kFloor});
        contacts.push_back(on);
        const double dir = x >= grains()[on].x ? 1.0 : -1.0;
        for (int guard = 0; guard < 100; ++guard) {
            const GrainState& j = grains()[on];
            double phi = std::atan2(z - j.z, x - j.x);   // in (0, pi)
            const double stop = dir > 0 ? 0.0 : M_PI;    // the equator on the rolling side
            double best = stop;
            int hit = kNone;
            auto consider = [&](double angle, int what) {
                if (!(angle > 0.0 && angle < M_PI)) return;
                if (dir > 0 ? (angle < phi - 1e-12 && angle > best) : (angle > phi + 1e-12 && angle < best)) {
                    best = angle;
                    hit = what;
                }
            };
            for (int k = 0; k < placed(); ++k) {
                if (k == on) continue;
                const GrainState& g = grains()[k];
                const double dx = g.x - j.x, dz = g.z - j.z, dist = std::hypot(dx, dz);
                if (dist >= 2.0 || dist < 1e-9) continue;
                const double base = std::atan2(dz, dx), half = std::acos(0.5 * dist);
                consider(base + half, k);
                consider(base - half, k);
            }
            const double wall = dir > 0 ? width() - 0.5 : 0.5;
            if (std::fabs(wall - j.x) < 1.0) consider(std::acos(wall - j.x), dir > 0 ? kRightWall : kLeftWall);
            x = j.x + std::cos(best);
            z = j.z + std::sin(best);
            if (hit == kNone) {  // left the disk at its equator: fall again
                on = fall(x, z);
                if (on < 0) {
                    contacts.assign(1, kFloor);  // the old contact is gone
                    return place(x, 0.5, contacts);
                }
                contacts.assign(1, on);
                continue;
            }
            if (hit < 0) {  // a side wall: stable against it
                contacts.push_back(hit);
                return place(x, z, contacts);
            }
            const GrainState& k = grains()[hit];
            if (k.z > z) return false;  // jammed under an overhang: not a clean deposit
            if (std::min(j.x, k.x) <= x && x <= std::max(j.x, k.x)) {
                contacts.push_back(hit);
                return place(x, z, contacts);
            }
            contacts.assign(1, hit);  // rolls on over the lower disk, leaving the first
            on = hit;
        }
        return false;
    }

private:
    static constexpr int kNone = -100;
    const std::vector<GrainState>& grains() const { return h_.get().grains; }
    double width() const { return h_.get().box_width; }
    // Falls vertically from (x, z); returns the disk hit (z updated) or -1 for the floor.
    int fall(double x, double& z) {
        int best = -1;
        double top = 0.5;
        for (int k = 0; k < placed(); ++k) {
            const double dx = std::fabs(grains()[k].x - x);
            if (dx >= 1.0) continue;
            const double zc = grains()[k].z + std::sqrt(1.0 - dx * dx);
            if (zc <= z + 1e-12 && zc > top) {
                top = zc;
                best = k;
            }
        }
        z = top;
        return best;
    }
    bool place(double x, double z, const std::vector<int32_t>& contacts) {
        const int g = h_.grain(x, z);
        for (int32_t c : contacts) h_.contact(g, c, order_++);
        return true;
    }
    HandMadeConfiguration h_;
    uint64_t order_ = 0;
};

TEST(Arches, NoArchInASequentiallyDepositedColumn) {
    // Every grain's supports were complete before anything landed on it, so no
    // grain can be supported by a later one: no MSC. Floor neighbours touching
    // side by side and wall contacts must not create any either.
    SequentialDeposit deposit(6.39);
    Rng rng(21);
    while (deposit.placed() < 120) deposit.drop(rng.uniform(0.5, 6.39 - 0.5));
    const Configuration& config = deposit.configuration().get();
    const Supports s = find_supports(config);
    const ArchStructure arches = find_arches(config, s);
    EXPECT_EQ(s.rattlers, 0);
    EXPECT_EQ(arches.msc_count, 0);
    EXPECT_TRUE(arches.arches.empty());
    // The deposit is a real pile, ~17 layers: packing fraction of random sequential deposits.
    double top = 0.0;
    for (const GrainState& g : config.grains) top = std::max(top, g.z);
    EXPECT_GT(top, 12.0);
    // The same snapshot with every birth order reversed (a history in which
    // grains were held by the ones above before those below arrived) has
    // arches: the result above comes from the chronology, not the geometry.
    Configuration reversed = config;
    for (ContactState& c : reversed.contacts) c.formed_order = 1000000 - c.formed_order;
    EXPECT_GT(find_arches(reversed, find_supports(reversed)).msc_count, 5);
}

}  // namespace
}  // namespace arches

namespace arches {
namespace {

TEST(Arches, ArchOfTwoSizesBetweenWalls) {
    // Small (d = 1), large (d = 1.4), small, side by side at one height in a box
    // exactly 1 + 1.4 + 1 = 3.4 wide: every contact point is level with the
    // centres, so each grain is held by its two level neighbours (wall or grain),
    // as in the monodisperse arch; the span is the box.
    HandMadeConfiguration h(3.4);
    const int a = h.grain(0.5, 4.0, 1.0), b = h.grain(1.7, 4.0, 1.4), c = h.grain(2.9, 4.0, 1.0);
    h.contact(a, kLeftWall, 0);
    h.contact(c, kRightWall, 1);
    h.contact(a, b, 2);
    h.contact(b, c, 3);
    for (const ContactState& k : h.get().contacts) EXPECT_NEAR(k.overlap, 0.0, 1e-12);
    EXPECT_NEAR(h.get().contacts[2].px, 1.0, 1e-12);  // the small-large contact point: 0.5 from a's centre
    const Supports s = find_supports(h.get());
    EXPECT_EQ(s.grains[a].other[0], kLeftWall);
    EXPECT_EQ(s.grains[a].other[1], b);
    EXPECT_EQ(s.grains[b].other[0], a);
    EXPECT_EQ(s.grains[b].other[1], c);
    const ArchStructure arches = find_arches(h.get(), s);
    ASSERT_EQ(arches.arches.size(), 1u);
    EXPECT_EQ(arches.arches[0].size(), 3);
    EXPECT_EQ(arches.msc_count, 2);
    EXPECT_NEAR(arches.arches[0].span, 3.4, 1e-12);  // left edge 0 to right edge 3.4
}

}  // namespace
}  // namespace arches
