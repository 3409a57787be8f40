#include "grain_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace arches::box2d::detail {

namespace {
// Outward rounding to float, so the float box always holds the double disk.
float below(double v) {
    const float f = static_cast<float>(v);
    return static_cast<double>(f) > v ? std::nextafter(f, -INFINITY) : f;
}
float above(double v) {
    const float f = static_cast<float>(v);
    return static_cast<double>(f) < v ? std::nextafter(f, INFINITY) : f;
}
// A proxy's user data points at its grain index, in a deque (stable addresses), so
// that a removal can renumber the moved grain's proxy (Box2D 2.4.1 has no SetUserData).
int32_t untag(void* p) { return *static_cast<const int32_t*>(p); }
uint64_t key(int32_t i, int32_t j) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(i)) << 32) | static_cast<uint32_t>(j);
}
}  // namespace

GrainTree::Box GrainTree::tight(double x, double z, double radius) const {
    return {below((x - radius) * scale_), below((z - radius) * scale_), above((x + radius) * scale_),
            above((z + radius) * scale_)};
}

void GrainTree::set_stay(int32_t i, double radius) {
    // The fat box in world units, shrunk by the radius and by a margin far above the
    // rounding of x * scale (1e-16 relative), so that a centre inside the stay box
    // has its tight box inside the fat one.
    const Box& f = fat_[static_cast<size_t>(i)];
    const double eps = 1e-7 / scale_;
    stay_[static_cast<size_t>(i)] = {f.lo_x / scale_ + radius + eps, f.lo_z / scale_ + radius + eps,
                                     f.hi_x / scale_ - radius - eps, f.hi_z / scale_ - radius - eps};
}

void GrainTree::add(double x, double z, double radius) {
    const int32_t i = size();
    const Box b = tight(x, z, radius);
    b2AABB a;
    a.lowerBound.Set(b.lo_x, b.lo_z);
    a.upperBound.Set(b.hi_x, b.hi_z);
    index_of_.push_back(i);
    const int32_t id = tree_.CreateProxy(a, &index_of_.back());
    const b2AABB& fat = tree_.GetFatAABB(id);
    proxy_.push_back(id);
    slot_.push_back(&index_of_.back());
    fat_.push_back({fat.lowerBound.x, fat.lowerBound.y, fat.upperBound.x, fat.upperBound.y});
    stay_.push_back({});
    moved_.push_back(1);
    reported_ = true;
    set_stay(i, radius);
}

void GrainTree::move(const FieldGrain* g, const double* radius) {
    const int32_t n = size();
    for (int32_t i = 0; i < n; ++i) {
        const Stay& s = stay_[static_cast<size_t>(i)];
        const double x = g[i].x, z = g[i].z;
        if (x >= s.lo_x && x <= s.hi_x && z >= s.lo_z && z <= s.hi_z) continue;
        const Box b = tight(x, z, radius[i]);
        b2AABB a;
        a.lowerBound.Set(b.lo_x, b.lo_z);
        a.upperBound.Set(b.hi_x, b.hi_z);
        // Zero displacement: the fat box is the tight one +- b2_aabbExtension.
        tree_.MoveProxy(proxy_[static_cast<size_t>(i)], a, b2Vec2(0.0f, 0.0f));
        const b2AABB& fat = tree_.GetFatAABB(proxy_[static_cast<size_t>(i)]);
        fat_[static_cast<size_t>(i)] = {fat.lowerBound.x, fat.lowerBound.y, fat.upperBound.x, fat.upperBound.y};
        set_stay(i, radius[i]);
        moved_[static_cast<size_t>(i)] = 1;
        reported_ = true;
    }
}

void GrainTree::AddPair(void* a, void* b) {
    int32_t i = untag(a), j = untag(b);
    if (i == j) return;
    if (i > j) std::swap(i, j);
    new_pairs_.push_back(key(i, j));
}

bool GrainTree::QueryCallback(int32_t proxy) {
    query_out_->push_back(untag(tree_.GetUserData(proxy)));
    return true;
}

void GrainTree::update_pairs(std::vector<FieldPair>& pairs, std::vector<PairRecord>& records) {
    if (!reported_) return;
    reported_ = false;
    new_pairs_.clear();
    tree_.UpdatePairs(this);
    // Only the pairs not listed yet: a moved grain reports its old partners too. With
    // none, the list stays as it is (stale pairs, which only cost a distance test,
    // wait for the next merge: the moved flags are kept until then).
    auto listed = [&](uint64_t k) {
        const auto it = std::lower_bound(pairs.begin(), pairs.end(), k, [](const FieldPair& p, uint64_t x) {
            return key(p.i, p.j) < x;
        });
        return it != pairs.end() && key(it->i, it->j) == k;
    };
    new_pairs_.erase(std::remove_if(new_pairs_.begin(), new_pairs_.end(), listed), new_pairs_.end());
    if (new_pairs_.empty()) return;
    std::sort(new_pairs_.begin(), new_pairs_.end());
    new_pairs_.erase(std::unique(new_pairs_.begin(), new_pairs_.end()), new_pairs_.end());
    auto stale = [&](const FieldPair& p) -> bool {
        if (p.touching || !(moved_[static_cast<size_t>(p.i)] | moved_[static_cast<size_t>(p.j)])) return false;
        const Box &a = fat_[static_cast<size_t>(p.i)], &b = fat_[static_cast<size_t>(p.j)];
        return (b.lo_x > a.hi_x) | (b.lo_z > a.hi_z) | (a.lo_x > b.hi_x) | (a.lo_z > b.hi_z);
    };
    merged_.clear();
    merged_records_.clear();
    merged_.reserve(pairs.size() + new_pairs_.size());
    merged_records_.reserve(pairs.size() + new_pairs_.size());
    size_t k = 0;
    auto add_new_below = [&](uint64_t limit) {
        for (; k < new_pairs_.size() && new_pairs_[k] < limit; ++k) {
            FieldPair q;
            q.i = static_cast<int32_t>(new_pairs_[k] >> 32);
            q.j = static_cast<int32_t>(new_pairs_[k] & 0xffffffffu);
            merged_.push_back(q);
            merged_records_.push_back({});
        }
    };
    for (size_t m = 0; m < pairs.size(); ++m) {
        const FieldPair& p = pairs[m];
        const uint64_t pk = key(p.i, p.j);
        add_new_below(pk);
        if (k < new_pairs_.size() && new_pairs_[k] == pk) ++k;
        if (stale(p)) continue;
        merged_.push_back(p);
        merged_records_.push_back(records[m]);
    }
    add_new_below(UINT64_MAX);  // no pair has that key (i < j)
    pairs.swap(merged_);
    records.swap(merged_records_);
    std::fill(moved_.begin(), moved_.end(), 0);
}

void GrainTree::remove_swap(int32_t i) {
    const size_t k = static_cast<size_t>(i), last = proxy_.size() - 1;
    tree_.DestroyProxy(proxy_[k]);
    if (k != last) {
        proxy_[k] = proxy_[last];
        slot_[k] = slot_[last];
        *slot_[k] = i;
        fat_[k] = fat_[last];
        stay_[k] = stay_[last];
        moved_[k] = moved_[last];
    }
    proxy_.pop_back();
    slot_.pop_back();
    fat_.pop_back();
    stay_.pop_back();
    moved_.pop_back();
}

void GrainTree::query(double lo_x, double lo_z, double hi_x, double hi_z, std::vector<int32_t>& out) {
    b2AABB a;
    a.lowerBound.Set(below(lo_x * scale_), below(lo_z * scale_));
    a.upperBound.Set(above(hi_x * scale_), above(hi_z * scale_));
    out.clear();
    query_out_ = &out;
    tree_.Query(this, a);
    query_out_ = nullptr;
    std::sort(out.begin(), out.end());
}

}  // namespace arches::box2d::detail
