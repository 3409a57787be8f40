#include "arches/chronology.h"

#include <algorithm>

namespace arches {

ContactChronology::ContactChronology(int32_t grain_count, bool keep_log)
    : live_(static_cast<size_t>(grain_count)), keep_log_(keep_log) {}

void ContactChronology::on_contact_event(const ContactEvent& e) {
    if (keep_log_) log_.push_back(e);
    const int32_t need = std::max(e.i, e.j) + 1;
    if (need > static_cast<int32_t>(live_.size())) live_.resize(need);
    auto add = [&](int32_t a, int32_t other) { live_[a].push_back({e.order, other}); };
    auto remove = [&](int32_t a) {
        auto& v = live_[a];
        v.erase(std::remove_if(v.begin(), v.end(), [&](const Live& l) { return l.order == e.order; }), v.end());
    };
    if (e.kind == ContactEvent::Kind::Begin) {
        ++births_;
        add(e.i, e.j);
        if (e.j >= 0) add(e.j, e.i);
    } else {
        ++deaths_;
        remove(e.i);
        if (e.j >= 0) remove(e.j);
    }
}

std::vector<int32_t> ContactChronology::contacts_in_formation_order(int32_t i) const {
    std::vector<int32_t> out;
    if (i < 0 || i >= static_cast<int32_t>(live_.size())) return out;
    // Births arrive in increasing order, so each list is already sorted.
    for (const Live& l : live_[i]) out.push_back(l.other);
    return out;
}

}  // namespace arches
