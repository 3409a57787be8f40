// RunOptions::next_chain (arches/sweep.h), the dynamic assignment behind
// arches_mpi, without MPI: two run directories fed from one shared counter, in
// whatever order the threads take the points, merge into the same bytes as one
// whole run; a bad point source stops the run with a RunError.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include <nlohmann/json.hpp>

#include "arches/run_merge.h"
#include "arches/scenario.h"
#include "arches/sweep.h"
#include "cli_runner.h"

using namespace arches_test;
using nlohmann::json;

namespace {


arches::RunOptions options(const fs::path& out) {
    arches::RunOptions opt;
    opt.out_dir = out.string();
    opt.quiet = true;
    return opt;
}

}  // namespace

TEST(DynamicAssignment, TwoDirectoriesFedByOneCounterMergeToTheWholeRun) {
    const fs::path dir = fresh_dir("dynamic");
    const fs::path sc_path = write_file(dir / "tiny.json", tiny_scenario("[3.0, 5.0, 8.0]", 0, 2, "", 2));
    const arches::Scenario sc = arches::load_scenario(sc_path.string());
    arches::run_sweep(sc, options(dir / "whole"));

    // Two "ranks" in two threads take the next free chain whenever they finish one.
    std::atomic<size_t> next{0};
    auto rank = [&](int r) {
        arches::RunOptions opt = options(dir / ("rank_" + std::to_string(r)));
        opt.assignment = "test rank " + std::to_string(r);
        opt.next_chain = [&](size_t& c) { return (c = next++) < sc.chain_count(); };
        arches::run_sweep(sc, opt);
    };
    std::thread other(rank, 1);
    rank(0);
    other.join();
    // Every chain is done in exactly one of the two directories, whichever it is.
    int done = 0;
    for (int r = 0; r < 2; ++r) {
        const json s = json::parse(read_bytes(dir / ("rank_" + std::to_string(r)) / "summary.json"));
        EXPECT_EQ(s["shard"], "test rank " + std::to_string(r));
        EXPECT_EQ(s["status"], "complete");
        for (const json& p : s["points"])
            for (const json& c : p["replicas"]) {
                const std::string st = c["status"];
                EXPECT_TRUE(st == "done" || st == "other shard") << st;
                done += st == "done";
            }
    }
    EXPECT_EQ(done, 6);
    arches::merge_runs({(dir / "rank_0").string(), (dir / "rank_1").string()}, (dir / "merged").string());
    // A chain depends only on its Gamma and seed: same bytes, whichever thread ran it.
    const auto ref = tree(dir / "whole", kTimedFiles);
    EXPECT_EQ(ref.size(), tree(dir / "merged", kTimedFiles).size());
    // scenario.resolved.json + 3 points x (point.json + 2 replicas x (taps, frames, dump, chain.json))
    EXPECT_GE(ref.size(), 1u + 3u * (1u + 2u * 4u));
    EXPECT_EQ(tree(dir / "merged", kTimedFiles), ref);

    // Resuming a directory under another label (here as a --shard) is refused.
    arches::RunOptions wrong = options(dir / "rank_0");
    wrong.resume = true;
    EXPECT_THROW(arches::run_sweep(sc, wrong), arches::RunError);
    fs::remove_all(dir);
}

TEST(DynamicAssignment, ABadPointSourceOrAChainedSweepIsARunError) {
    const fs::path dir = fresh_dir("dynamic_bad");
    const fs::path sc_path = write_file(dir / "tiny.json", tiny_scenario("[3.0, 5.0]", 0, 1));
    const arches::Scenario sc = arches::load_scenario(sc_path.string());
    // The same chain twice: the second hand-out stops the run, naming the chain.
    arches::RunOptions twice = options(dir / "twice");
    int calls = 0;
    twice.next_chain = [&](size_t& c) { c = 1; return calls++ < 2; };
    try {
        arches::run_sweep(sc, twice);
        ADD_FAILURE() << "no RunError";
    } catch (const arches::RunError& e) {
        EXPECT_NE(std::string(e.what()).find("chain 1 was handed out"), std::string::npos) << e.what();
    }
    EXPECT_EQ(json::parse(read_bytes(dir / "twice" / "summary.json"))["status"], "failed");
    // A chain outside the sweep.
    arches::RunOptions outside = options(dir / "outside");
    outside.next_chain = [](size_t& c) { c = 7; return true; };
    EXPECT_THROW(arches::run_sweep(sc, outside), arches::RunError);
    // start = "previous" chains the points: no dynamic assignment, nothing written.
    const arches::Scenario chained = arches::load_scenario(sc_path.string(), {"protocol.start=previous"});
    arches::RunOptions prev = options(dir / "prev");
    prev.next_chain = [](size_t&) { return false; };
    EXPECT_THROW(arches::run_sweep(chained, prev), arches::RunError);
    EXPECT_FALSE(fs::exists(dir / "prev"));
    fs::remove_all(dir);
}
