// The candidate pair list of Pile::Impl: the merge of the broadphase's new pairs,
// the row-by-row rewrite after a few re-insertions, and the two index lists the
// pair loop walks. pile_impl.h documents each function and the layout (rows,
// spans, holes).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pile_impl.h"

namespace arches {

namespace {
using detail::FloatBox;
using detail::Pair;

// A hole: the spare entry of row `row`, key (row, row), which no pair has.
Pair hole(int32_t row) { return Pair{row, row, 0.0, 0, 0}; }
bool is_hole(const Pair& p) { return p.i == p.j; }
// A newly reported pair: no history, not touching.
Pair new_pair(uint64_t key) {
    Pair p{};
    p.i = detail::key_i(key);
    p.j = detail::key_j(key);
    return p;
}
// Whether a listed entry stays a candidate: touching or with fat boxes overlapping,
// and not a hole (whose boxes, those of (i, i), overlap trivially). Without a
// branch: merge_all() asks it of every entry, and its outcome is data-dependent.
size_t kept(const Pair& p, const FloatBox* FB) {
    return static_cast<size_t>(((p.touching != 0) | detail::overlaps(FB[p.i], FB[p.j])) & !is_hole(p));
}
}  // namespace

void Pile::Impl::update_pairs() {
    broadphase.new_pairs(scratch_keys);
    const bool incremental = !rebuild_pairs && moved.size() * 10 <= static_cast<size_t>(n());
    if (!incremental || !update_rows()) merge_all(rebuild_pairs ? 0 : kRowSlack);
    moved.clear();
    rebuild_pairs = false;
    broadphase_dirty = false;
#ifndef NDEBUG
    if (const std::string broken = validate_candidates(); !broken.empty()) {
        std::fprintf(stderr, "arches: candidate list invariant broken at step %lld: %s\n",
                     static_cast<long long>(step), broken.c_str());
        std::abort();
    }
#endif
}

void Pile::Impl::merge_all(uint32_t slack) {
    const size_t old_count = pairs.size(), key_count = scratch_keys.size();
    // The scratch vectors only grow (no zero-fill of the whole list each time),
    // and every pair is written and then kept or not without a branch: which
    // are touching is a coin flip (two thirds). This full merge runs only when
    // the list is rebuilt or update_rows() cannot rewrite the moved grains' rows in place.
    const size_t need = old_count + key_count;
    if (scratch_pairs.size() < need) scratch_pairs.resize(need);
    if (scratch_formation.size() < need) scratch_formation.resize(need);
    Pair* const SP = scratch_pairs.data();
    PairFormation* const SF = scratch_formation.data();
    const Pair* const OP = pairs.data();
    const PairFormation* const OF = formation.data();
    const uint64_t* const K = scratch_keys.data();
    const FloatBox* const FB = broadphase.size() > 0 ? &broadphase.fat(0) : nullptr;
    size_t m = 0, a = 0;
    for (size_t b = 0;; ++b) {
        const uint64_t kb = b < key_count ? K[b] : UINT64_MAX;
        // The old pairs below the next new key: long runs, so this exit is predicted.
        for (; a < old_count; ++a) {
            if (detail::pair_key(OP[a].i, OP[a].j) >= kb) break;
            SP[m] = OP[a];
            SF[m] = OF[a];
            m += kept(OP[a], FB);
        }
        if (b == key_count) break;
        if (a < old_count && detail::pair_key(OP[a].i, OP[a].j) == kb) {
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
    const int32_t N = n();
    row_start.resize(static_cast<size_t>(N) + 1);
    if (slack == 0) {
        scratch_pairs.resize(m);
        scratch_formation.resize(m);
        pairs.swap(scratch_pairs);
        formation.swap(scratch_formation);
        size_t k = 0;
        for (int32_t r = 0; r < N; ++r) {
            row_start[r] = static_cast<uint32_t>(k);
            while (k < m && pairs[k].i == r) ++k;
        }
    } else {
        // The old list is no longer needed: lay the merged one out in its place.
        pairs.resize(m + static_cast<size_t>(N) * slack);
        formation.resize(pairs.size());
        Pair* const D = pairs.data();
        PairFormation* const DF = formation.data();
        size_t w = 0, k = 0;
        for (int32_t r = 0; r < N; ++r) {
            row_start[r] = static_cast<uint32_t>(w);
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
    row_start[N] = static_cast<uint32_t>(pairs.size());
    index_pairs();
}

bool Pile::Impl::update_rows() {
    touched_rows.clear();
    for (const MovedGrain& mg : moved) {
        touched_rows.push_back(mg.slot);
        query_hits.clear();
        broadphase.query(mg.old_fat, query_hits);
        for (const int32_t i : query_hits)
            if (i < mg.slot) touched_rows.push_back(i);
    }
    const uint64_t* const K = scratch_keys.data();
    const size_t key_count = scratch_keys.size();
    for (size_t b = 0; b < key_count; ++b) touched_rows.push_back(detail::key_i(K[b]));
    std::sort(touched_rows.begin(), touched_rows.end());
    touched_rows.erase(std::unique(touched_rows.begin(), touched_rows.end()), touched_rows.end());

    // Each row's new pairs: its old pairs kept or not, as in merge_all(), merged
    // with its reported keys (both sorted by j; keys are sorted by (i, j) and
    // every key's row is among the touched rows).
    const FloatBox* const FB = &broadphase.fat(0);
    row_edits.clear();
    row_pairs.clear();
    row_formation.clear();
    const int32_t N = n();
    size_t b = 0;
    for (const int32_t r : touched_rows) {
        const uint32_t lo = row_start[r];
        uint32_t hi = row_start[r + 1];
        const uint32_t begin = static_cast<uint32_t>(row_pairs.size());
        uint32_t a = lo;
        while (a < hi && is_hole(pairs[a])) ++a;  // the leading holes
        for (;;) {
            const uint64_t ka = a < hi ? detail::pair_key(pairs[a].i, pairs[a].j) : UINT64_MAX;
            const uint64_t kb = b < key_count && detail::key_i(K[b]) == r ? K[b] : UINT64_MAX;
            if (ka == UINT64_MAX && kb == UINT64_MAX) break;
            if (ka <= kb) {
                const Pair& p = pairs[a];
                if (kept(p, FB)) {
                    row_pairs.push_back(p);
                    row_formation.push_back(formation[a]);
                }
                ++a;
                if (ka == kb) ++b;  // reported again: the old pair, with its history
            } else {
                row_pairs.push_back(new_pair(kb));
                row_formation.push_back(PairFormation{});
                ++b;
            }
        }
        const uint32_t count = static_cast<uint32_t>(row_pairs.size()) - begin;
        if (count > hi - lo) {
            // The row outgrew its span: it takes over the next row's leading holes,
            // which follow its span, if there are enough (the next row, if touched,
            // is read after this one, from its shortened span). Else a full merge,
            // which lays row_start out anew.
            const uint32_t need = count - (hi - lo);
            if (r + 1 >= N) return false;
            const uint32_t next_hi = row_start[r + 2];
            uint32_t spare = 0;
            while (spare < need && hi + spare < next_hi && is_hole(pairs[hi + spare])) ++spare;
            if (spare < need) return false;
            hi += need;
            row_start[r + 1] = hi;
        }
        row_edits.push_back({r, lo, hi, begin, count});
    }
    for (const RowEdit& e : row_edits) {
        const uint32_t first = e.hi - e.count;
        for (uint32_t k = e.lo; k < first; ++k) {
            pairs[k] = hole(e.row);
            formation[k] = PairFormation{};
        }
        std::copy_n(row_pairs.begin() + e.begin, e.count, pairs.begin() + first);
        std::copy_n(row_formation.begin() + e.begin, e.count, formation.begin() + first);
    }
    splice_index(gap_index, gap_count, 0);
    splice_index(contact_index, contact_count, 1);
    return true;
}

void Pile::Impl::splice_index(std::vector<uint32_t>& list, size_t& count, uint8_t touching) {
    size_t cap = count;
    for (const RowEdit& e : row_edits) cap += e.count;
    if (scratch_index.size() < std::max(cap, list.size())) scratch_index.resize(std::max(cap, list.size()));
    uint32_t* const dst = scratch_index.data();
    const uint32_t* const L = list.data();
    size_t m = 0, a = 0;
    for (const RowEdit& e : row_edits) {
        const size_t lo = static_cast<size_t>(std::lower_bound(L + a, L + count, e.lo) - L);
        std::memcpy(dst + m, L + a, (lo - a) * sizeof(uint32_t));
        m += lo - a;
        a = static_cast<size_t>(std::lower_bound(L + lo, L + count, e.hi) - L);
        const uint32_t first = e.hi - e.count;
        for (uint32_t t = 0; t < e.count; ++t)
            if (row_pairs[e.begin + t].touching == touching) dst[m++] = first + t;
    }
    std::memcpy(dst + m, L + a, (count - a) * sizeof(uint32_t));
    m += count - a;
    list.swap(scratch_index);
    count = m;
}

void Pile::Impl::index_pairs() {
    const size_t count = pairs.size();
    if (gap_index.size() < count) gap_index.resize(count);
    if (contact_index.size() < count) contact_index.resize(count);
    uint32_t* const GI = gap_index.data();
    uint32_t* const CI = contact_index.data();
    const Pair* const P = pairs.data();
    size_t gaps = 0, contacts = 0;
    for (size_t k = 0; k < count; ++k) {
        const size_t t = P[k].touching != 0 ? 1 : 0;  // never a hole
        const size_t live = is_hole(P[k]) ? 0 : 1;
        GI[gaps] = static_cast<uint32_t>(k);
        CI[contacts] = static_cast<uint32_t>(k);
        gaps += live - t;
        contacts += t;
    }
    gap_count = gaps;
    contact_count = contacts;
}

void Pile::Impl::move_indices(std::vector<uint32_t>& list, size_t& count, const std::vector<uint32_t>& out,
                               const std::vector<uint32_t>& in) {
    const size_t n = count - out.size() + in.size();
    if (scratch_index.size() < std::max(n, list.size())) scratch_index.resize(std::max(n, list.size()));
    uint32_t* const dst = scratch_index.data();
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
    list.swap(scratch_index);
    count = m;
}

std::string Pile::Impl::validate_candidates() const {
    if (rebuild_pairs) return "";  // grains added or the broadphase rebuilt: the next update merges anew
    const int32_t N = n();
    const auto fail = [](const std::string& what, size_t at) { return what + " (entry " + std::to_string(at) + ")"; };
    if (row_start.size() != static_cast<size_t>(N) + 1) return fail("row_start has not N + 1 entries", row_start.size());
    if (row_start[0] != 0 || row_start[N] != pairs.size()) return fail("row_start does not span the pairs", 0);
    if (formation.size() != pairs.size()) return fail("formation is not parallel to pairs", formation.size());
    size_t listed = 0;
    for (int32_t r = 0; r < N; ++r) {
        if (row_start[r] > row_start[r + 1]) return fail("row_start descends at row " + std::to_string(r), row_start[r]);
        bool in_holes = true;
        for (size_t k = row_start[r]; k < row_start[r + 1]; ++k) {
            const Pair& p = pairs[k];
            if (is_hole(p)) {
                if (!in_holes || p.i != r) return fail("a hole that does not lead row " + std::to_string(r), k);
                if (p.touching) return fail("a touching hole", k);
                continue;
            }
            in_holes = false;
            if (p.i != r || p.j <= r || p.j >= N) return fail("a pair outside its row " + std::to_string(r), k);
            if (k > row_start[r] && !is_hole(pairs[k - 1]) && pairs[k - 1].j >= p.j)
                return fail("row " + std::to_string(r) + " not strictly ascending in j", k);
            ++listed;
        }
    }
    const auto check_list = [&](const std::vector<uint32_t>& list, size_t count, bool touching,
                                const char* name) -> std::string {
        if (count > list.size()) return fail(std::string(name) + " count beyond its vector", count);
        for (size_t a = 0; a < count; ++a) {
            const uint32_t k = list[a];
            if (k >= pairs.size()) return fail(std::string(name) + " names no entry", a);
            if (a > 0 && list[a - 1] >= k) return fail(std::string(name) + " not strictly ascending", a);
            if (is_hole(pairs[k])) return fail(std::string(name) + " names a hole", a);
            if ((pairs[k].touching != 0) != touching) return fail(std::string(name) + " names an entry of the other list", a);
        }
        return "";
    };
    if (std::string e = check_list(gap_index, gap_count, false, "gap_index"); !e.empty()) return e;
    if (std::string e = check_list(contact_index, contact_count, true, "contact_index"); !e.empty()) return e;
    if (gap_count + contact_count != listed) return fail("the index lists do not name every pair", gap_count + contact_count);
    return "";
}

std::string Pile::validate_candidate_list() const { return impl_->validate_candidates(); }

}  // namespace arches
