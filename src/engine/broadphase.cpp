#include "broadphase.h"

#include <algorithm>
#include <cmath>

namespace arches::detail {

namespace {
float round_down(double v) {
    float f = static_cast<float>(v);
    if (static_cast<double>(f) > v) f = std::nextafter(f, -INFINITY);
    return f;
}
float round_up(double v) {
    float f = static_cast<float>(v);
    if (static_cast<double>(f) < v) f = std::nextafter(f, INFINITY);
    return f;
}
b2AABB to_b2(const FloatBox& b) {
    b2AABB a;
    a.lowerBound.Set(b.lo_x, b.lo_z);
    a.upperBound.Set(b.hi_x, b.hi_z);
    return a;
}
FloatBox from_b2(const b2AABB& a) {
    return {a.lowerBound.x, a.lowerBound.y, a.upperBound.x, a.upperBound.y};
}
void* user_data(int32_t i) { return reinterpret_cast<void*>(static_cast<intptr_t>(i) + 1); }
int32_t grain_of(void* p) { return static_cast<int32_t>(reinterpret_cast<intptr_t>(p) - 1); }
}  // namespace

FloatBox tight_box(double x, double z, double radius) {
    return {round_down(x - radius), round_down(z - radius), round_up(x + radius), round_up(z + radius)};
}

void Broadphase::add(const FloatBox& anchor, float lead_x, float lead_z) {
    const int32_t i = size();
    const bool lead = lead_x != 0.0f || lead_z != 0.0f;
    // With a lead, the proxy is created beside its anchor and then moved onto it:
    // CreateProxy has no displacement, and MoveProxy re-inserts (with the fat box's
    // arithmetic of move()) only a proxy whose fat box does not contain the anchor.
    FloatBox start = anchor;
    if (lead) {
        const float w = (anchor.hi_x - anchor.lo_x) + 4.0f * b2_aabbExtension;
        start.lo_x += w + w;
        start.hi_x += w + w;
    }
    const int32_t id = tree_.CreateProxy(to_b2(start), user_data(i));
    if (lead) tree_.MoveProxy(id, to_b2(anchor), b2Vec2(lead_x / b2_aabbMultiplier, lead_z / b2_aabbMultiplier));
    proxy_.push_back(id);
    anchor_.push_back(anchor);
    lead_.push_back({lead_x, lead_z});
    fat_.push_back(from_b2(tree_.GetFatAABB(id)));
}

void Broadphase::move(int32_t i, const FloatBox& anchor, float lead_x, float lead_z) {
    // Zero lead: the fat box is exactly anchor +- b2_aabbExtension, the same
    // arithmetic CreateProxy does, so a rebuilt tree reproduces it exactly. A lead
    // goes through Box2D's displacement, which Box2D multiplies by b2_aabbMultiplier
    // (a power of two: lead / 4 * 4 is exact); add() reproduces that box too.
    tree_.MoveProxy(proxy_[i], to_b2(anchor), b2Vec2(lead_x / b2_aabbMultiplier, lead_z / b2_aabbMultiplier));
    anchor_[i] = anchor;
    lead_[i] = {lead_x, lead_z};
    fat_[i] = from_b2(tree_.GetFatAABB(proxy_[i]));
    ++moves_;
}

void Broadphase::clear() {
    for (const int32_t id : proxy_) tree_.DestroyProxy(id);
    proxy_.clear();
    anchor_.clear();
    lead_.clear();
    fat_.clear();
}

void Broadphase::AddPair(void* user_a, void* user_b) {
    int32_t a = grain_of(user_a), b = grain_of(user_b);
    if (a == b) return;
    if (a > b) std::swap(a, b);
    sink_->push_back(pair_key(a, b));
}

void Broadphase::new_pairs(std::vector<uint64_t>& out) {
    out.clear();
    sink_ = &out;
    tree_.UpdatePairs(this);
    sink_ = nullptr;
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

void Broadphase::query(const FloatBox& box, std::vector<int32_t>& out) {
    query_sink_ = &out;
    tree_.Query(this, to_b2(box));
    query_sink_ = nullptr;
}

bool Broadphase::QueryCallback(int32_t proxy_id) {
    query_sink_->push_back(grain_of(tree_.GetUserData(proxy_id)));
    return true;
}

}  // namespace arches::detail
