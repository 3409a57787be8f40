// The candidate pair list: the merge of the broadphase's new pairs, the
// row-by-row rewrite after a few re-insertions, the two index lists the pair loop
// walks, and the check of the invariant. candidate_list.h documents the layout
// (rows, spans, holes) and each function.
#include "candidate_list.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace arches::detail {

namespace {

// A hole: the spare entry of row `row`, key (row, row), which no pair has.
Pair hole(int32_t row) { return Pair{row, row, 0.0, 0, 0}; }
bool is_hole(const Pair& p) { return p.i == p.j; }
// A newly reported pair: no history, not touching.
Pair new_pair(uint64_t key) {
    Pair p{};
    p.i = key_i(key);
    p.j = key_j(key);
    return p;
}
// Whether a listed entry stays a candidate: touching or with fat boxes overlapping,
// and not a hole (whose boxes, those of (i, i), overlap trivially). Without a
// branch: merge_all() asks it of every entry, and its outcome is data-dependent.
size_t kept(const Pair& p, const FloatBox* FB) {
    return static_cast<size_t>(((p.touching != 0) | overlaps(FB[p.i], FB[p.j])) & !is_hole(p));
}
}  // namespace

void CandidateList::update(Broadphase& broadphase, const std::vector<MovedGrain>& moved, int32_t grains) {
    grains_ = grains;
    broadphase.new_pairs(scratch_keys_);
    const bool incremental = !rebuild_ && moved.size() * 10 <= static_cast<size_t>(grains);
    if (!incremental || !update_rows(broadphase, moved)) merge_all(broadphase, rebuild_ ? 0 : row_slack_);
    rebuild_ = false;
#ifndef NDEBUG
    validate();
#endif
}

void CandidateList::merge_all(const Broadphase& broadphase, uint32_t slack) {
    const size_t old_count = pairs_.size(), key_count = scratch_keys_.size();
    // The scratch vectors only grow (no zero-fill of the whole list each time),
    // and every pair is written and then kept or not without a branch: which
    // are touching is a coin flip (two thirds). This full merge runs only when
    // the list is rebuilt or update_rows() cannot rewrite the moved grains' rows in place.
    const size_t need = old_count + key_count;
    if (scratch_pairs_.size() < need) scratch_pairs_.resize(need);
    if (scratch_formation_.size() < need) scratch_formation_.resize(need);
    Pair* const SP = scratch_pairs_.data();
    PairFormation* const SF = scratch_formation_.data();
    const Pair* const OP = pairs_.data();
    const PairFormation* const OF = formation_.data();
    const uint64_t* const K = scratch_keys_.data();
    const FloatBox* const FB = broadphase.size() > 0 ? &broadphase.fat(0) : nullptr;
    size_t m = 0, a = 0;
    for (size_t b = 0;; ++b) {
        const uint64_t kb = b < key_count ? K[b] : UINT64_MAX;
        // The old pairs below the next new key: long runs, so this exit is predicted.
        for (; a < old_count; ++a) {
            if (pair_key(OP[a].i, OP[a].j) >= kb) break;
            SP[m] = OP[a];
            SF[m] = OF[a];
            m += kept(OP[a], FB);
        }
        if (b == key_count) break;
        if (a < old_count && pair_key(OP[a].i, OP[a].j) == kb) {
            // Reported again: the old pair, with its history.
            SP[m] = OP[a];
            SF[m] = OF[a];
            m += kept(OP[a], FB);
            ++a;
        } else {
            SP[m] = new_pair(kb);
            SF[m] = PairFormation{};
            m += kept(SP[m], FB);
        }
    }
    const int32_t N = grains_;
    row_start_.resize(static_cast<size_t>(N) + 1);
    if (slack == 0) {
        scratch_pairs_.resize(m);
        scratch_formation_.resize(m);
        pairs_.swap(scratch_pairs_);
        formation_.swap(scratch_formation_);
        size_t k = 0;
        for (int32_t r = 0; r < N; ++r) {
            row_start_[r] = static_cast<uint32_t>(k);
            while (k < m && pairs_[k].i == r) ++k;
        }
    } else {
        // The old list is no longer needed: lay the merged one out in its place.
        pairs_.resize(m + static_cast<size_t>(N) * slack);
        formation_.resize(pairs_.size());
        Pair* const D = pairs_.data();
        PairFormation* const DF = formation_.data();
        size_t w = 0, k = 0;
        for (int32_t r = 0; r < N; ++r) {
            row_start_[r] = static_cast<uint32_t>(w);
            for (uint32_t h = 0; h < slack; ++h, ++w) {
                D[w] = hole(r);
                DF[w] = PairFormation{};
            }
            for (; k < m && SP[k].i == r; ++k, ++w) {
                D[w] = SP[k];
                DF[w] = SF[k];
            }
        }
    }
    row_start_[N] = static_cast<uint32_t>(pairs_.size());
    index_pairs();
}

bool CandidateList::update_rows(Broadphase& broadphase, const std::vector<MovedGrain>& moved) {
    // The touched rows, ascending without duplicates, through a bit a row (a sort of
    // the ~10 rows each moved grain names cost more than the moves' tree queries
    // when hundreds of grains move in a step).
    const size_t words = (static_cast<size_t>(grains_) + 63) / 64;
    if (touched_mask_.size() < words) touched_mask_.resize(words, 0);
    uint64_t* const mask = touched_mask_.data();
    auto touch = [mask](int32_t r) { mask[static_cast<uint32_t>(r) >> 6] |= uint64_t{1} << (r & 63); };
    for (const MovedGrain& mg : moved) {
        touch(mg.slot);
        query_hits_.clear();
        broadphase.query(mg.old_fat, query_hits_);
        for (const int32_t i : query_hits_)
            if (i < mg.slot) touch(i);
    }
    const uint64_t* const K = scratch_keys_.data();
    const size_t key_count = scratch_keys_.size();
    for (size_t b = 0; b < key_count; ++b) touch(key_i(K[b]));
    touched_rows_.clear();
    for (size_t w = 0; w < words; ++w) {
        for (uint64_t bits = mask[w]; bits != 0; bits &= bits - 1)
            touched_rows_.push_back(static_cast<int32_t>(w * 64 + static_cast<size_t>(__builtin_ctzll(bits))));
        mask[w] = 0;
    }

    // Each row's new pairs: its old pairs kept or not, as in merge_all(), merged
    // with its reported keys (both sorted by j; keys are sorted by (i, j) and
    // every key's row is among the touched rows).
    const FloatBox* const FB = &broadphase.fat(0);
    row_edits_.clear();
    row_pairs_.clear();
    row_formation_.clear();
    const int32_t N = grains_;
    size_t b = 0;
    for (const int32_t r : touched_rows_) {
        const uint32_t lo = row_start_[r];
        uint32_t hi = row_start_[r + 1];
        const uint32_t begin = static_cast<uint32_t>(row_pairs_.size());
        uint32_t a = lo;
        while (a < hi && is_hole(pairs_[a])) ++a;  // the leading holes
        for (;;) {
            const uint64_t ka = a < hi ? pair_key(pairs_[a].i, pairs_[a].j) : UINT64_MAX;
            const uint64_t kb = b < key_count && key_i(K[b]) == r ? K[b] : UINT64_MAX;
            if (ka == UINT64_MAX && kb == UINT64_MAX) break;
            if (ka <= kb) {
                const Pair& p = pairs_[a];
                if (kept(p, FB)) {
                    row_pairs_.push_back(p);
                    row_formation_.push_back(formation_[a]);
                }
                ++a;
                if (ka == kb) ++b;  // reported again: the old pair, with its history
            } else {
                row_pairs_.push_back(new_pair(kb));
                row_formation_.push_back(PairFormation{});
                ++b;
            }
        }
        const uint32_t count = static_cast<uint32_t>(row_pairs_.size()) - begin;
        if (count > hi - lo) {
            // The row outgrew its span: it takes over the next row's leading holes,
            // which follow its span, if there are enough (the next row, if touched,
            // is read after this one, from its shortened span). Else a full merge,
            // which lays row_start out anew.
            const uint32_t need = count - (hi - lo);
            if (r + 1 >= N) return false;
            const uint32_t next_hi = row_start_[r + 2];
            uint32_t spare = 0;
            while (spare < need && hi + spare < next_hi && is_hole(pairs_[hi + spare])) ++spare;
            if (spare < need) return false;
            hi += need;
            row_start_[r + 1] = hi;
        }
        row_edits_.push_back({r, lo, hi, begin, count});
    }
    for (const RowEdit& e : row_edits_) {
        const uint32_t first = e.hi - e.count;
        for (uint32_t k = e.lo; k < first; ++k) {
            pairs_[k] = hole(e.row);
            formation_[k] = PairFormation{};
        }
        std::copy_n(row_pairs_.begin() + e.begin, e.count, pairs_.begin() + first);
        std::copy_n(row_formation_.begin() + e.begin, e.count, formation_.begin() + first);
    }
    splice_index(gap_index_, gap_count_, 0);
    splice_index(contact_index_, contact_count_, 1);
    return true;
}

void CandidateList::splice_index(std::vector<uint32_t>& list, size_t& count, uint8_t touching) {
    size_t cap = count;
    for (const RowEdit& e : row_edits_) cap += e.count;
    if (scratch_index_.size() < std::max(cap, list.size())) scratch_index_.resize(std::max(cap, list.size()));
    uint32_t* const dst = scratch_index_.data();
    const uint32_t* const L = list.data();
    size_t m = 0, a = 0;
    for (const RowEdit& e : row_edits_) {
        const size_t lo = static_cast<size_t>(std::lower_bound(L + a, L + count, e.lo) - L);
        std::memcpy(dst + m, L + a, (lo - a) * sizeof(uint32_t));
        m += lo - a;
        a = static_cast<size_t>(std::lower_bound(L + lo, L + count, e.hi) - L);
        const uint32_t first = e.hi - e.count;
        for (uint32_t t = 0; t < e.count; ++t)
            if (row_pairs_[e.begin + t].touching == touching) dst[m++] = first + t;
    }
    std::memcpy(dst + m, L + a, (count - a) * sizeof(uint32_t));
    m += count - a;
    list.swap(scratch_index_);
    count = m;
}

void CandidateList::index_pairs() {
    const size_t count = pairs_.size();
    if (gap_index_.size() < count) gap_index_.resize(count);
    if (contact_index_.size() < count) contact_index_.resize(count);
    uint32_t* const GI = gap_index_.data();
    uint32_t* const CI = contact_index_.data();
    const Pair* const P = pairs_.data();
    size_t gaps = 0, contacts = 0;
    for (size_t k = 0; k < count; ++k) {
        const size_t t = P[k].touching != 0 ? 1 : 0;  // never a hole
        const size_t live = is_hole(P[k]) ? 0 : 1;
        GI[gaps] = static_cast<uint32_t>(k);
        CI[contacts] = static_cast<uint32_t>(k);
        gaps += live - t;
        contacts += t;
    }
    gap_count_ = gaps;
    contact_count_ = contacts;
}

void CandidateList::move_indices(std::vector<uint32_t>& list, size_t& count, const std::vector<uint32_t>& out,
                                 const std::vector<uint32_t>& in) {
    const size_t n = count - out.size() + in.size();
    if (scratch_index_.size() < std::max(n, list.size())) scratch_index_.resize(std::max(n, list.size()));
    uint32_t* const dst = scratch_index_.data();
    const uint32_t* const L = list.data();
    // Event by event: the run of the list up to it is copied whole (a few events
    // a step against ~3 candidates a grain).
    size_t m = 0, a = 0, o = 0, b = 0;
    auto copy_run = [&](size_t end) {
        std::memcpy(dst + m, L + a, (end - a) * sizeof(uint32_t));
        m += end - a;
        a = end;
    };
    while (o < out.size() || b < in.size()) {
        const bool take_out = b == in.size() || (o < out.size() && out[o] < in[b]);
        const uint32_t key = take_out ? out[o] : in[b];
        copy_run(static_cast<size_t>(std::lower_bound(L + a, L + count, key) - L));
        if (take_out) {
            ++a;  // L[a] == key
            ++o;
        } else {
            dst[m++] = in[b++];
        }
    }
    copy_run(count);
    list.swap(scratch_index_);
    count = m;
}

void CandidateList::relabel(const std::vector<int32_t>& to) {
    struct Carried {
        uint64_t key;
        Pair pair;
        PairFormation formation;
    };
    std::vector<Carried> carried;
    for (size_t k = 0; k < pairs_.size(); ++k) {
        if (!pairs_[k].touching) continue;
        if (to[pairs_[k].i] < 0 || to[pairs_[k].j] < 0) continue;  // a removed grain's (GrainKernel)
        Pair p = pairs_[k];
        p.i = to[p.i];
        p.j = to[p.j];
        if (p.j < p.i) std::swap(p.i, p.j);
        carried.push_back({pair_key(p.i, p.j), p, formation_[k]});
    }
    std::sort(carried.begin(), carried.end(), [](const Carried& a, const Carried& b) { return a.key < b.key; });
    pairs_.clear();
    formation_.clear();
    for (const Carried& m : carried) {
        pairs_.push_back(m.pair);
        formation_.push_back(m.formation);
    }
    rebuild_ = true;
}

void CandidateList::move_events(const std::vector<uint32_t>& born, const std::vector<uint32_t>& died) {
    move_indices(contact_index_, contact_count_, died, born);
    move_indices(gap_index_, gap_count_, born, died);
#ifndef NDEBUG
    validate();
#endif
}

void CandidateList::reindex() {
    index_pairs();
#ifndef NDEBUG
    validate();
#endif
}

size_t CandidateList::find(int32_t i, int32_t j) const {
    const uint64_t key = pair_key(i, j);
    const auto it = std::lower_bound(pairs_.begin(), pairs_.end(), key,
                                     [](const Pair& p, uint64_t k) { return pair_key(p.i, p.j) < k; });
    if (it == pairs_.end() || pair_key(it->i, it->j) != key) return pairs_.size();
    return static_cast<size_t>(it - pairs_.begin());
}

std::string CandidateList::broken_invariant() const {
    if (rebuild_) return "";  // grains added or the broadphase rebuilt: the next update merges anew
    const int32_t N = grains_;
    const auto fail = [](const std::string& what, size_t at) { return what + " (entry " + std::to_string(at) + ")"; };
    if (row_start_.size() != static_cast<size_t>(N) + 1)
        return fail("row_start has not N + 1 entries", row_start_.size());
    if (row_start_[0] != 0 || row_start_[N] != pairs_.size()) return fail("row_start does not span the pairs", 0);
    if (formation_.size() != pairs_.size()) return fail("formation is not parallel to pairs", formation_.size());
    size_t listed = 0;
    for (int32_t r = 0; r < N; ++r) {
        if (row_start_[r] > row_start_[r + 1])
            return fail("row_start descends at row " + std::to_string(r), row_start_[r]);
        bool in_holes = true;
        for (size_t k = row_start_[r]; k < row_start_[r + 1]; ++k) {
            const Pair& p = pairs_[k];
            if (is_hole(p)) {
                if (!in_holes || p.i != r) return fail("a hole that does not lead row " + std::to_string(r), k);
                if (p.touching) return fail("a touching hole", k);
                continue;
            }
            in_holes = false;
            if (p.i != r || p.j <= r || p.j >= N) return fail("a pair outside its row " + std::to_string(r), k);
            if (k > row_start_[r] && !is_hole(pairs_[k - 1]) && pairs_[k - 1].j >= p.j)
                return fail("row " + std::to_string(r) + " not strictly ascending in j", k);
            ++listed;
        }
    }
    const auto check_list = [&](const std::vector<uint32_t>& list, size_t count, bool touching,
                                const char* name) -> std::string {
        if (count > list.size()) return fail(std::string(name) + " count beyond its vector", count);
        for (size_t a = 0; a < count; ++a) {
            const uint32_t k = list[a];
            if (k >= pairs_.size()) return fail(std::string(name) + " names no entry", a);
            if (a > 0 && list[a - 1] >= k) return fail(std::string(name) + " not strictly ascending", a);
            if (is_hole(pairs_[k])) return fail(std::string(name) + " names a hole", a);
            if ((pairs_[k].touching != 0) != touching)
                return fail(std::string(name) + " names an entry of the other list", a);
        }
        return "";
    };
    if (std::string e = check_list(gap_index_, gap_count_, false, "gap_index"); !e.empty()) return e;
    if (std::string e = check_list(contact_index_, contact_count_, true, "contact_index"); !e.empty()) return e;
    if (gap_count_ + contact_count_ != listed)
        return fail("the index lists do not name every pair", gap_count_ + contact_count_);
    return "";
}

void CandidateList::validate() const {
    if (const std::string broken = broken_invariant(); !broken.empty())
        throw std::logic_error("candidate list invariant broken: " + broken);
}

}  // namespace arches::detail
