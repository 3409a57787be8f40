#include "contact_registry.h"

#include <algorithm>

namespace arches::box2d::detail {

ContactRecord& ContactRegistry::begin(int32_t a, int32_t b, int64_t step) {
    canonical_pair(a, b);
    const uint64_t k = key(a, b);
    ++births_;
    auto adopted = pending_.find(k);
    if (adopted != pending_.end()) {
        ContactRecord& r = live_[k] = adopted->second;
        pending_.erase(adopted);
        emit({ContactEvent::Kind::Begin, r.formed_step, r.formed_order, a, b}, true);
        return r;
    }
    ContactRecord& r = live_[k];
    r = ContactRecord{};
    r.i = a;
    r.j = b;
    r.formed_step = step;
    r.formed_order = next_order_++;
    emit({ContactEvent::Kind::Begin, step, r.formed_order, a, b}, false);
    return r;
}

void ContactRegistry::end(int32_t a, int32_t b, int64_t step) {
    canonical_pair(a, b);
    auto it = live_.find(key(a, b));
    if (it == live_.end()) return;  // e.g. a body destroyed before its first step
    ++deaths_;
    emit({ContactEvent::Kind::End, step, it->second.formed_order, a, b}, false);
    live_.erase(it);
}

ContactRecord* ContactRegistry::find(int32_t a, int32_t b) {
    canonical_pair(a, b);
    auto it = live_.find(key(a, b));
    return it == live_.end() ? nullptr : &it->second;
}

void ContactRegistry::rename_grain(int32_t from, int32_t to, int64_t step) {
    auto take = [&](std::unordered_map<uint64_t, ContactRecord>& records) {
        std::vector<ContactRecord> out;
        for (auto it = records.begin(); it != records.end();) {
            if (it->second.i == from || it->second.j == from || it->second.i == to || it->second.j == to) {
                if (it->second.i == from || it->second.j == from) out.push_back(it->second);
                it = records.erase(it);
            } else {
                ++it;
            }
        }
        std::sort(out.begin(), out.end(),
                  [](const ContactRecord& x, const ContactRecord& y) { return x.formed_order < y.formed_order; });
        for (ContactRecord& r : out) {
            int32_t a = r.i == from ? to : r.i, b = r.j == from ? to : r.j;
            canonical_pair(a, b);
            r.i = a;
            r.j = b;
        }
        return out;
    };
    for (ContactRecord& r : take(pending_)) pending_[key(r.i, r.j)] = r;
    std::vector<ContactRecord> moved = take(live_);
    for (const ContactRecord& r : moved) {
        ++deaths_;
        const int32_t oi = r.i == to ? from : r.i, oj = r.j == to ? from : r.j;
        int32_t a = oi, b = oj;
        canonical_pair(a, b);
        emit({ContactEvent::Kind::End, step, r.formed_order, a, b}, false);
    }
    for (ContactRecord& r : moved) {
        ++births_;
        r.formed_step = step;
        r.formed_order = next_order_++;
        live_[key(r.i, r.j)] = r;
        emit({ContactEvent::Kind::Begin, step, r.formed_order, r.i, r.j}, false);
    }
}

void ContactRegistry::preload(const ContactState& c) {
    int32_t a = c.i, b = c.j;
    canonical_pair(a, b);
    ContactRecord r;
    r.i = a;
    r.j = b;
    r.zeta = c.zeta;
    r.fn = c.normal_force;
    r.ft = c.tangential_force;
    r.sliding = c.sliding;
    r.formed_step = c.formed_step;
    r.formed_order = c.formed_order;
    pending_[key(a, b)] = r;
    next_order_ = std::max(next_order_, c.formed_order + 1);
}

void ContactRegistry::emit(const ContactEvent& e, bool adopted) {
    if (!observer_) return;
    if (!deferring_) {
        observer_->on_contact_event(e);
        return;
    }
    (adopted ? queued_adopted_ : queued_).push_back(e);
}

void ContactRegistry::flush() {
    // Adopted births are older than any birth of this step: they go first, in
    // their original order, so an observer always sees births in increasing order.
    std::sort(queued_adopted_.begin(), queued_adopted_.end(),
              [](const ContactEvent& x, const ContactEvent& y) { return x.order < y.order; });
    if (observer_) {
        for (const ContactEvent& e : queued_adopted_) observer_->on_contact_event(e);
        for (const ContactEvent& e : queued_) observer_->on_contact_event(e);
    }
    queued_adopted_.clear();
    queued_.clear();
}

std::vector<const ContactRecord*> ContactRegistry::sorted() const {
    std::vector<const ContactRecord*> out;
    out.reserve(live_.size());
    for (const auto& kv : live_) out.push_back(&kv.second);
    std::sort(out.begin(), out.end(), [](const ContactRecord* x, const ContactRecord* y) {
        return x->i != y->i ? x->i < y->i : x->j < y->j;
    });
    return out;
}

}  // namespace arches::box2d::detail
