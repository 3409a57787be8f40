// Contact chronology: the order in which contacts are born and die.
//
// The arch analysis needs, for every grain, its current contacts in order of
// formation (a contact that breaks and re-forms is a new contact). The engine
// reports each birth and death to a ContactObserver in a deterministic order
// (pairs in ascending (i, j) order, each grain's walls after its pairs... see
// docs/model.md); ContactChronology is an observer that records them.
#pragma once

#include <cstdint>
#include <vector>

namespace arches {

struct ContactEvent {
    enum class Kind : uint8_t { Begin, End };
    Kind kind;
    int64_t step;     ///< step at which the event happened
    uint64_t order;   ///< formation sequence number of the contact
    int32_t i;        ///< grain index
    int32_t j;        ///< grain index (> i) or WallId
};

/// Receives contact births and deaths. Called from inside the step: it must not
/// call back into the pile.
class ContactObserver {
public:
    virtual ~ContactObserver() = default;
    virtual void on_contact_event(const ContactEvent& event) = 0;
};

/// Records events and keeps, per grain, the live contacts in formation order.
class ContactChronology : public ContactObserver {
public:
    explicit ContactChronology(int32_t grain_count = 0, bool keep_log = true);
    void on_contact_event(const ContactEvent& event) override;

    /// Live contacts of grain `i`, oldest first (the other party: grain or WallId).
    std::vector<int32_t> contacts_in_formation_order(int32_t i) const;
    /// The full log since construction or the last clear_log() (if keep_log).
    const std::vector<ContactEvent>& log() const { return log_; }
    void clear_log() { log_.clear(); }
    int64_t births() const { return births_; }
    int64_t deaths() const { return deaths_; }

private:
    struct Live {
        uint64_t order;
        int32_t other;
    };
    std::vector<std::vector<Live>> live_;
    std::vector<ContactEvent> log_;
    bool keep_log_;
    int64_t births_ = 0;
    int64_t deaths_ = 0;
};

}  // namespace arches
