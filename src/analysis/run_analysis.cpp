// One PointAnalysis per chain, pooled per point (see arches/run_analysis.h).
#include "arches/run_analysis.h"

#include <algorithm>

#include "arches/errors.h"

namespace arches {

RunAnalysis::RunAnalysis(std::vector<double> gammas, int32_t replicas, const PointAnalysisDef& def)
    : replicas_(replicas) {
    if (replicas < 1) throw InvalidParameter("replicas", std::to_string(replicas), "an integer >= 1");
    chains_.resize(gammas.size());
    for (size_t k = 0; k < gammas.size(); ++k) {
        chains_[k].reserve(static_cast<size_t>(replicas));
        for (int32_t r = 0; r < replicas; ++r) chains_[k].emplace_back(gammas[k], def);
    }
}

PointAnalysis& RunAnalysis::at(const ChainId& chain) {
    if (chain.point >= chains_.size() || chain.replica < 0 || chain.replica >= replicas_)
        throw InvalidParameter("recorded tap chain", chain_directory_name(chain),
                               "a point below " + std::to_string(chains_.size()) + " and a replica below " +
                                   std::to_string(replicas_));
    return chains_[chain.point][static_cast<size_t>(chain.replica)];
}

const PointAnalysis& RunAnalysis::chain(const ChainId& chain) const { return const_cast<RunAnalysis*>(this)->at(chain); }

void RunAnalysis::on_recorded_tap(const ChainId& chain, int tap, const Configuration& config) {
    at(chain).add(config, tap);
}

std::vector<PointResult> RunAnalysis::summarize() const {
    std::vector<PointResult> out;
    for (const auto& replicas : chains_) {
        std::vector<const PointAnalysis*> with_taps;
        for (const PointAnalysis& p : replicas)
            if (p.taps() > 0) with_taps.push_back(&p);
        if (!with_taps.empty()) out.push_back(PointAnalysis::pool(with_taps));
    }
    return out;
}

namespace {

class ForwardingObserver : public RecordedTapObserver {
public:
    ForwardingObserver(RunAnalysis& run, const ChainId& chain) : run_(run), chain_(chain) {}
    void on_recorded_tap(const ChainId& chain, int tap, const Configuration& config) override {
        if (chain != chain_)
            throw InvalidParameter("recorded tap chain", chain_directory_name(chain),
                                   chain_directory_name(chain_) + " (this observer's chain)");
        run_.on_recorded_tap(chain, tap, config);
    }

private:
    RunAnalysis& run_;
    ChainId chain_;
};

}  // namespace

std::unique_ptr<RecordedTapObserver> RunAnalysis::chain_observer(const ChainId& chain) {
    at(chain);  // validates
    return std::make_unique<ForwardingObserver>(*this, chain);
}

}  // namespace arches
