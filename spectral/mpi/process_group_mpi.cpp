// The process group over MPI (built when SPECTRAL_MPI finds an MPI implementation).
#include <mpi.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <numeric>

#include "process_group.h"

namespace spectral {
namespace {
ProcessGroup g_group;
bool g_initialised = false;
}  // namespace

bool builtWithMpi() { return true; }

void initProcessGroup(int& argc, char**& argv) {
  if (g_initialised || !launchedByMpi()) return;
  // SERIALIZED: the work queue's dealer thread makes rank 0's MPI calls while its main thread works.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  g_initialised = true;
  if (provided < MPI_THREAD_SERIALIZED) {
    std::fprintf(stderr, "spectral: this MPI library does not offer MPI_THREAD_SERIALIZED (the work queue needs it)\n");
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  // Errors in MPI calls end the job (the default handler); a rank that dies takes the job down
  // through the launcher, which names the rank.
  MPI_Comm_rank(MPI_COMM_WORLD, &g_group.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_group.size);
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  g_group.host = host;
}

const ProcessGroup& processGroup() { return g_group; }

void finalizeProcessGroup() {
  if (g_initialised) MPI_Finalize();
  g_initialised = false;
}

void abortProcessGroup(int code) {
  if (g_initialised) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

Gathered gatherToRoot(const std::vector<double>& mine) {
  Gathered g;
  if (!g_initialised || g_group.size == 1) {
    g.values = mine;
    g.counts = {static_cast<int>(mine.size())};
    return g;
  }
  const int n = static_cast<int>(mine.size());
  if (g_group.rank == 0) g.counts.resize(static_cast<size_t>(g_group.size));
  MPI_Gather(&n, 1, MPI_INT, g.counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets;
  if (g_group.rank == 0) {
    offsets.resize(g.counts.size());
    std::exclusive_scan(g.counts.begin(), g.counts.end(), offsets.begin(), 0);
    g.values.resize(static_cast<size_t>(offsets.back() + g.counts.back()));
  }
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, g.values.data(), g.counts.data(), offsets.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return g;
}

void broadcastFromRoot(std::vector<int>& values) {
  if (!g_initialised || g_group.size == 1) return;
  int n = static_cast<int>(values.size());
  MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
  values.resize(static_cast<size_t>(n));
  MPI_Bcast(values.data(), n, MPI_INT, 0, MPI_COMM_WORLD);
}

}  // namespace spectral
