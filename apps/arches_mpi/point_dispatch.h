// Dynamic assignment of sweep points to MPI ranks: rank 0 holds the pool of
// free points, and whichever rank finishes a point first gets the next one.
//
// Rank 0 computes points too; a dispatcher thread on rank 0 answers the other
// ranks' requests while its main thread simulates. During the run that thread
// is the only one on rank 0 that calls MPI (MPI_THREAD_SERIALIZED suffices).
// Which rank runs which point changes nothing in the results: each point
// depends only on its own Gamma and seed (docs/scale_out.md).
//
// Messages (MPI_COMM_WORLD, one long each): rank r -> 0 kRequest (asks for a
// point), 0 -> r kAssign (the point, or -1: none left, stop), r -> 0 kFinished
// (1: r's sweep succeeded, 0: it failed; r asks for nothing after it).
#pragma once

#include <deque>
#include <mutex>
#include <thread>
#include <vector>

namespace arches::mpi {

/// The free points (thread-safe). After fail() it hands out nothing more, so
/// the other ranks stop after their current point.
class PointPool {
public:
    explicit PointPool(const std::vector<size_t>& free_points) : free_(free_points.begin(), free_points.end()) {}
    bool take(size_t& point);
    void fail();
    bool failed();

private:
    std::mutex mutex_;
    std::deque<size_t> free_;
    bool failed_ = false;
};

/// Rank 0's dispatcher thread: serves the pool to ranks 1..ranks-1 until every
/// one of them has reported kFinished. A rank reporting failure fails the pool.
class Dispatcher {
public:
    Dispatcher(PointPool& pool, int ranks);
    ~Dispatcher();
    void join();

private:
    void serve();
    PointPool& pool_;
    int ranks_;
    std::thread thread_;
};

/// On ranks != 0: the next point from rank 0; false when none is left.
bool request_point(size_t& point);
/// On ranks != 0, once, after the rank's sweep ended (ok or not).
void report_finished(bool ok);

}  // namespace arches::mpi
