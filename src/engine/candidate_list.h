// The candidate pair list: the grain pairs whose broadphase fat boxes overlap, or
// that touch, each with its contact history, and the two index lists the force
// loop walks.
//
// Invariant (checked by validate(), in a debug build after every update(),
// move_events() and reindex()):
//   - rows: row_start has N + 1 entries, ascending, from 0 to pairs.size(); row r,
//     the pairs (r, j > r), owns the span [row_start[r], row_start[r + 1]) of
//     `pairs`: leading holes, then its pairs sorted by j, strictly ascending.
//     A hole is an entry with i == j == r, not touching (no pair has that key,
//     and (r, r) keeps the list sorted by (i, j));
//   - formation is parallel to pairs;
//   - index lists: gap_index[0, gap_count) and contact_index[0, contact_count)
//     are strictly ascending and name every entry that is not a hole exactly
//     once between them, the not-touching ones in the gaps and the touching ones
//     in the contacts (as of the start of a step; the force loop moves its births
//     and deaths with move_events()).
// While needs_rebuild() (grains added, the broadphase rebuilt) the layout is not
// kept, and the next update() lays the list out anew; validate() is vacuous then.
//
// Both ways of updating, the rewrite of the moved grains' rows inside their spans
// and the full merge, give the same candidates in the same order (holes aside),
// hence the same bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "arches/grain_records.h"
#include "arches/pile_memory.h"
#include "broadphase.h"

namespace arches::detail {

// A grain re-inserted into the broadphase since the last update(), with the fat
// box it had before: its old partners overlap that box.
struct MovedGrain {
    int32_t slot;
    FloatBox old_fat;
};

class CandidateList {
public:
    // Holes a row gets in a full merge after a row outgrew its span: one is enough
    // for a grain to gain a partner in a step, and the list grows by N entries
    // (a third at ~3 candidates a grain).
    static constexpr uint32_t kRowSlack = 1;
    // Holes a row gets in a full merge [entries], kRowSlack unless set: a host whose
    // re-inserted grains gain several partners at once (motion-predictive fat boxes,
    // GrainKernel::set_motion_lead) sets more, so that a row rarely outgrows its span
    // (each time it does, the whole list is merged). The layout only: the
    // candidates and their order are the same for any slack.
    void set_row_slack(uint32_t holes) { row_slack_ = holes; }

    // The list after the broadphase re-inserted the `moved` grains (N grains in
    // all): newly reported pairs merged in, pairs whose fat boxes no longer overlap
    // dropped (never a touching one: a touching pair's tight boxes, hence fat
    // boxes, overlap). Only the pairs of moved grains can change, so only their
    // rows and their partners' rows are rewritten, unless the list needs a rebuild,
    // a tenth of the grains moved, or a row outgrew its span and the next row's
    // holes; then the whole list is merged.
    void update(Broadphase& broadphase, const std::vector<MovedGrain>& moved, int32_t grains);

    // The next update() merges the whole list (grains were added, or the
    // broadphase was rebuilt).
    void invalidate() { rebuild_ = true; }
    bool needs_rebuild() const { return rebuild_; }

    // After the slots were permuted (old slot s is now to[s]), with the broadphase
    // to be rebuilt: only the touching pairs are kept, relabelled, with their
    // history; the next update() adds the others (every pair is new to a rebuilt
    // tree). A grain with to[s] < 0 is removed (GrainKernel::remove_swap): its
    // pairs are dropped. (The pile's permutations never remove one.)
    void relabel(const std::vector<int32_t>& to);

    // After a pair loop with births (not touching at the start of the step, touching
    // now) and deaths (the reverse), both ascending: the born move from the gap
    // list to the contact list, the dead back, by merges of the index lists.
    void move_events(const std::vector<uint32_t>& born, const std::vector<uint32_t>& died);

    // The index lists from the touching flags (after a restore set them).
    void reindex();

    // Position of pair (i, j), i < j, in the list, or size() if it is not a candidate.
    size_t find(int32_t i, int32_t j) const;

    // "" if the invariant above holds, else the first part that fails.
    std::string broken_invariant() const;
    // Throws std::logic_error naming the broken invariant.
    void validate() const;

    // Entries, holes included.
    size_t size() const { return pairs_.size(); }
    // Candidates (entries that are not holes).
    size_t live() const { return gap_count_ + contact_count_; }
    const std::vector<Pair>& pairs() const { return pairs_; }
    Pair* pair_data() { return pairs_.data(); }
    const std::vector<PairFormation>& formation() const { return formation_; }
    PairFormation* formation_data() { return formation_.data(); }
    const uint32_t* gaps() const { return gap_index_.data(); }
    size_t gap_count() const { return gap_count_; }
    const uint32_t* contacts() const { return contact_index_.data(); }
    size_t contact_count() const { return contact_count_; }

    // f(name, group, vector) for every container, for the memory report.
    template <class F>
    void for_each_container(F&& f) const {
        using G = PileMemoryGroup;
        f("pairs (Pair)", G::PairList, pairs_);
        f("formation (PairFormation)", G::Formation, formation_);
        f("gap_index", G::PairList, gap_index_);
        f("contact_index", G::PairList, contact_index_);
        f("row_start", G::PairList, row_start_);
        f("scratch_keys", G::Scratch, scratch_keys_);
        f("scratch_pairs", G::Scratch, scratch_pairs_);
        f("scratch_formation", G::Scratch, scratch_formation_);
        f("scratch_index", G::Scratch, scratch_index_);
        f("touched_rows", G::Scratch, touched_rows_);
        f("touched_mask", G::Scratch, touched_mask_);
        f("query_hits", G::Scratch, query_hits_);
        f("row_edits (RowEdit)", G::Scratch, row_edits_);
        f("row_pairs (Pair)", G::Scratch, row_pairs_);
        f("row_formation (PairFormation)", G::Scratch, row_formation_);
    }

private:
    struct RowEdit {
        int32_t row;
        uint32_t lo, hi;        // the row's span
        uint32_t begin, count;  // its new pairs in row_pairs_ / row_formation_
    };

    // The whole list: old pairs kept or not, reported ones merged in, holes dropped;
    // then laid out with `slack` holes leading every row.
    void merge_all(const Broadphase& broadphase, uint32_t slack);

    // The rows that can change after the re-insertion of the `moved` grains, each
    // rewritten inside its span: the moved grains' own rows; the rows of their
    // partners of lower slot, old (whose fat boxes overlap the moved grain's old
    // one; the broadphase finds them) or new (reported). Returns false, having
    // changed nothing but row_start_ (which merge_all() rebuilds), when a row
    // outgrows its span and the next row's leading holes.
    bool update_rows(Broadphase& broadphase, const std::vector<MovedGrain>& moved);

    // After update_rows(): the entries of `list` inside each edited span replaced by
    // the positions of the span's new pairs with touching == `touching`. The list's
    // runs between spans are copied whole.
    void splice_index(std::vector<uint32_t>& list, size_t& count, uint8_t touching);

    // gap_index_ and contact_index_ from the touching flags (holes in neither),
    // without a branch.
    void index_pairs();

    // list' = (list without `out`) merged with `in`; all three ascending, `out` a
    // subset of list, `in` disjoint from it. The new list replaces the old one in
    // `list` (swapped with scratch_index_), its length in `count`.
    void move_indices(std::vector<uint32_t>& list, size_t& count, const std::vector<uint32_t>& out,
                      const std::vector<uint32_t>& in);

    int32_t grains_ = 0;  // N of the last update()
    uint32_t row_slack_ = kRowSlack;
    bool rebuild_ = true;
    std::vector<Pair> pairs_;               // candidates sorted by (i, j), and holes
    std::vector<PairFormation> formation_;  // parallel to pairs_
    std::vector<uint32_t> row_start_;       // N + 1 entries
    // The candidates split by "touching?" as of the start of the step, each list in
    // ascending k: the pair loop walks the gaps (is one born?) and then the
    // contacts (does one die?), so neither walk has a coin-flip branch on
    // "touches?". Rebuilt from the touching flags by index_pairs() after a full
    // merge; update_rows() splices in the rows it rewrote (splice_index()), and
    // after a step with births or deaths only those entries move (move_events()).
    // The vectors only grow (their first *_count_ entries are the lists), so that
    // rebuilding them never zero-fills.
    std::vector<uint32_t> gap_index_, contact_index_;
    size_t gap_count_ = 0, contact_count_ = 0;
    // Scratch of update(), reused (they keep their high-water capacity).
    std::vector<uint64_t> scratch_keys_;
    std::vector<Pair> scratch_pairs_;
    std::vector<PairFormation> scratch_formation_;
    std::vector<uint32_t> scratch_index_;
    std::vector<int32_t> touched_rows_, query_hits_;
    std::vector<uint64_t> touched_mask_;  // update_rows(): a bit a row, zero between calls
    std::vector<RowEdit> row_edits_;
    std::vector<Pair> row_pairs_;
    std::vector<PairFormation> row_formation_;
};

}  // namespace arches::detail
