// Rank 0's pool and dispatcher thread, and the other ranks' side of it.
#include "point_dispatch.h"

#include <mpi.h>

#include "mpi_collective.h"

namespace arches::mpi {
namespace {

constexpr int kRequest = 101;
constexpr int kAssign = 102;
constexpr int kFinished = 103;

}  // namespace

bool PointPool::take(size_t& point) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (failed_ || free_.empty()) return false;
    point = free_.front();
    free_.pop_front();
    return true;
}

void PointPool::fail() {
    std::lock_guard<std::mutex> lock(mutex_);
    failed_ = true;
}

bool PointPool::failed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return failed_;
}

Dispatcher::Dispatcher(PointPool& pool, int ranks) : pool_(pool), ranks_(ranks), thread_([this] { serve(); }) {}

Dispatcher::~Dispatcher() { join(); }

void Dispatcher::join() {
    if (thread_.joinable()) thread_.join();
}

void Dispatcher::serve() {
    for (int finished = 0; finished < ranks_ - 1;) {
        long message = 0;
        MPI_Request req;
        MPI_Status status;
        MPI_Irecv(&message, 1, MPI_LONG, MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &req);
        wait_politely(req, &status);
        if (status.MPI_TAG == kRequest) {
            size_t point = 0;
            long reply = pool_.take(point) ? static_cast<long>(point) : -1;
            MPI_Send(&reply, 1, MPI_LONG, status.MPI_SOURCE, kAssign, MPI_COMM_WORLD);
        } else if (status.MPI_TAG == kFinished) {
            ++finished;
            if (message == 0) pool_.fail();
        }
    }
}

bool request_point(size_t& point) {
    long message = 0;
    MPI_Send(&message, 1, MPI_LONG, 0, kRequest, MPI_COMM_WORLD);
    MPI_Request req;
    MPI_Irecv(&message, 1, MPI_LONG, 0, kAssign, MPI_COMM_WORLD, &req);
    wait_politely(req);
    if (message < 0) return false;
    point = static_cast<size_t>(message);
    return true;
}

void report_finished(bool ok) {
    long message = ok ? 1 : 0;
    MPI_Send(&message, 1, MPI_LONG, 0, kFinished, MPI_COMM_WORLD);
}

}  // namespace arches::mpi
