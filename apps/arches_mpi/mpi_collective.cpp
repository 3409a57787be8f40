// Polling waits and the exit-code agreement of arches_mpi.
#include "mpi_collective.h"

#include <chrono>
#include <cstdio>
#include <thread>

namespace arches::mpi {

void wait_politely(MPI_Request& request, MPI_Status* status) {
    for (int done = 0;;) {
        MPI_Test(&request, &done, status);
        if (done) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
}

int agree_on_exit_code(int code, const std::string& message, bool print) {
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    int first = code != 0 ? rank : size;
    MPI_Request req;
    MPI_Iallreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD, &req);
    wait_politely(req);
    if (first == size) return 0;
    if (rank == first && print) std::fprintf(stderr, "arches_mpi: error: %s\n", message.c_str());
    int agreed = code;
    MPI_Ibcast(&agreed, 1, MPI_INT, first, MPI_COMM_WORLD, &req);
    wait_politely(req);
    return agreed;
}

int count_failed_ranks(bool failed) {
    int n = failed ? 1 : 0;
    MPI_Request req;
    MPI_Iallreduce(MPI_IN_PLACE, &n, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD, &req);
    wait_politely(req);
    return n;
}

}  // namespace arches::mpi
