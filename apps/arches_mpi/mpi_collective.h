// The few collective steps of arches_mpi, all non-blocking underneath: a rank
// that waits (for a point, for the others to finish, for the merge) polls every
// few milliseconds and sleeps in between instead of spinning a core, which
// Open MPI's blocking calls would do while the other ranks compute.
#pragma once

#include <mpi.h>

#include <string>

namespace arches::mpi {

/// MPI_Wait that sleeps between tests (~2 ms latency, no busy core).
void wait_politely(MPI_Request& request, MPI_Status* status = MPI_STATUS_IGNORE);

/// Every rank passes its exit code (0: fine) and error message. The lowest
/// failing rank prints its message (as "arches_mpi: error: MESSAGE", once for
/// an error every rank hit alike) unless `print` is false; every rank returns
/// that rank's code, or 0 if no rank failed.
int agree_on_exit_code(int code, const std::string& message, bool print = true);

/// The number of ranks that pass `failed` = true, on every rank.
int count_failed_ranks(bool failed);

}  // namespace arches::mpi
