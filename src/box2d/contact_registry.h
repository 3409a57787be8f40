// The history of the law-driven contacts of an embedded pile.
//
// b2Contact carries no user data and lives as long as the fat AABBs overlap, so
// the history (tangential spring, formation order) is kept here, keyed by the
// pair of ids (grain index, grain index or wall id) of its two fixtures, and a
// contact's life is exactly the span between Box2D's BeginContact and
// EndContact, which fire when "touching" changes.
//
// Events raised inside b2World::Step are queued and handed to the observer
// after the step (Box2D is locked then, and the observer may read the pile).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "arches/chronology.h"
#include "arches/configuration.h"

namespace arches::box2d::detail {

struct ContactRecord {
    int32_t i = 0;             // grain index
    int32_t j = 0;             // grain index (> i) or wall id (< 0)
    double zeta = 0.0;         // tangential spring [d]
    double fn = 0.0, ft = 0.0; // forces of the last evaluation [mg]
    bool sliding = false;
    int64_t formed_step = 0;
    uint64_t formed_order = 0;
};

class ContactRegistry {
public:
    /// A contact reported touching; returns its (new or adopted) record.
    ContactRecord& begin(int32_t a, int32_t b, int64_t step);
    /// A contact no longer touching (or destroyed).
    void end(int32_t a, int32_t b, int64_t step);
    ContactRecord* find(int32_t a, int32_t b);
    /// Grain `from` now has index `to` (a removal moved it): its live contacts end
    /// under the old ids and begin under the new ones, in formation order, with new
    /// formation numbers and their springs kept; pending histories follow it.
    void rename_grain(int32_t from, int32_t to, int64_t step);

    /// A history to adopt if the pair begins touching before drop_pending().
    void preload(const ContactState& contact);
    void drop_pending() { pending_.clear(); }

    void set_observer(ContactObserver* observer) { observer_ = observer; }
    /// Events are queued while `deferring` (inside Step) and sent by flush().
    void set_deferring(bool deferring) { deferring_ = deferring; }
    void flush();

    /// Live records sorted by (i, j).
    std::vector<const ContactRecord*> sorted() const;
    int64_t births() const { return births_; }
    int64_t deaths() const { return deaths_; }

private:
    static uint64_t key(int32_t i, int32_t j) {
        return (static_cast<uint64_t>(static_cast<uint32_t>(i)) << 32) | static_cast<uint32_t>(j);
    }
    void emit(const ContactEvent& event, bool adopted);

    std::unordered_map<uint64_t, ContactRecord> live_;
    std::unordered_map<uint64_t, ContactRecord> pending_;
    std::vector<ContactEvent> queued_, queued_adopted_;
    ContactObserver* observer_ = nullptr;
    bool deferring_ = false;
    uint64_t next_order_ = 0;
    int64_t births_ = 0, deaths_ = 0;
};

/// Orders a pair so that i is the lower grain index and walls come second.
inline void canonical_pair(int32_t& a, int32_t& b) {
    if (b >= 0 && (a < 0 || b < a)) {
        const int32_t t = a;
        a = b;
        b = t;
    }
}

}  // namespace arches::box2d::detail
