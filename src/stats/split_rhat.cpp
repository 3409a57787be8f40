// Rank-normalised split-R-hat (see arches/split_rhat.h).
#include "arches/split_rhat.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "arches/errors.h"
#include "arches/normal_distribution.h"

namespace arches {
namespace {

// Classic R-hat of the draws z laid out as m consecutive chains of n draws.
double classic_rhat(const std::vector<double>& z, size_t m, size_t n) {
    std::vector<double> means(m);
    double w = 0.0;
    for (size_t j = 0; j < m; ++j) {
        double s = 0.0;
        for (size_t t = 0; t < n; ++t) s += z[j * n + t];
        means[j] = s / static_cast<double>(n);
        double ss = 0.0;
        for (size_t t = 0; t < n; ++t) ss += (z[j * n + t] - means[j]) * (z[j * n + t] - means[j]);
        w += ss / static_cast<double>(n - 1);
    }
    w /= static_cast<double>(m);
    const double grand = std::accumulate(means.begin(), means.end(), 0.0) / static_cast<double>(m);
    double b = 0.0;
    for (double mj : means) b += (mj - grand) * (mj - grand);
    b *= static_cast<double>(n) / static_cast<double>(m - 1);
    if (!(w > 0.0)) return b > 0.0 ? std::numeric_limits<double>::infinity() : 1.0;
    const double nn = static_cast<double>(n);
    return std::sqrt(((nn - 1.0) / nn * w + b / nn) / w);
}

double median_of(std::vector<double> v) {
    const size_t h = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h), v.end());
    const double upper = v[h];
    if (v.size() % 2 == 1) return upper;
    const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(h));
    return 0.5 * (lower + upper);
}

}  // namespace

std::vector<double> rank_normalized_scores(const std::vector<double>& draws) {
    const size_t s = draws.size();
    std::vector<size_t> order(s);
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return draws[a] < draws[b]; });
    std::vector<double> z(s);
    const double denom = static_cast<double>(s) + 0.25;
    for (size_t i = 0; i < s;) {
        size_t j = i + 1;
        while (j < s && draws[order[j]] == draws[order[i]]) ++j;
        // Ranks i+1 .. j (1-based) are tied: each gets their mean (i + 1 + j) / 2.
        const double rank = 0.5 * static_cast<double>(i + 1 + j);
        const double score = normal_quantile((rank - 0.375) / denom);
        for (size_t k = i; k < j; ++k) z[order[k]] = score;
        i = j;
    }
    return z;
}

RhatDiagnostic split_rhat(const std::vector<std::vector<double>>& chains) {
    if (chains.empty()) throw InvalidParameter("split_rhat chains.size()", "0", ">= 1 chain");
    size_t shortest = chains[0].size();
    size_t total = 0;
    for (size_t j = 0; j < chains.size(); ++j) {
        shortest = std::min(shortest, chains[j].size());
        total += chains[j].size();
    }
    if (shortest < 4) {
        size_t j = 0;
        while (chains[j].size() != shortest) ++j;
        throw InvalidParameter("split_rhat chains[" + std::to_string(j) + "].size()", std::to_string(shortest),
                               ">= 4 draws (two halves of at least 2)");
    }
    const size_t n = shortest / 2;
    const size_t m = 2 * chains.size();
    // Split chains laid out consecutively: chain j gives draws [0, n) and [N - n, N).
    std::vector<double> draws;
    draws.reserve(m * n);
    for (size_t j = 0; j < chains.size(); ++j) {
        for (size_t t = 0; t < shortest; ++t) {
            const double x = chains[j][t];
            if (!std::isfinite(x))
                throw InvalidParameter("split_rhat chains[" + std::to_string(j) + "][" + std::to_string(t) + "]",
                                       format_value(x), "a finite number");
        }
        draws.insert(draws.end(), chains[j].begin(), chains[j].begin() + static_cast<std::ptrdiff_t>(n));
        draws.insert(draws.end(), chains[j].begin() + static_cast<std::ptrdiff_t>(shortest - n),
                     chains[j].begin() + static_cast<std::ptrdiff_t>(shortest));
    }
    RhatDiagnostic out;
    out.split_chains = static_cast<int32_t>(m);
    out.draws_per_split_chain = static_cast<int64_t>(n);
    out.draws_dropped = static_cast<int64_t>(total - draws.size());
    out.bulk = classic_rhat(rank_normalized_scores(draws), m, n);
    const double med = median_of(draws);
    std::vector<double> folded(draws.size());
    for (size_t i = 0; i < draws.size(); ++i) folded[i] = std::fabs(draws[i] - med);
    out.folded = classic_rhat(rank_normalized_scores(folded), m, n);
    out.rhat = std::max(out.bulk, out.folded);
    return out;
}

double split_rhat_or_nan(const std::vector<std::vector<double>>& chains) {
    if (chains.empty()) return std::numeric_limits<double>::quiet_NaN();
    for (const auto& chain : chains) {
        if (chain.size() < 4) return std::numeric_limits<double>::quiet_NaN();
        for (double x : chain)
            if (!std::isfinite(x)) return std::numeric_limits<double>::quiet_NaN();
    }
    return split_rhat(chains).rhat;
}

}  // namespace arches
