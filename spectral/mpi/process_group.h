// The processes a run is shared among (README.md, "Scaling out"): one process, or the ranks that
// `mpirun -np K` (or a scheduler such as Slurm's `srun --mpi=pmix`) started. MPI is an optional
// build component (SPECTRAL_MPI); without it, or without mpirun, there is one process of rank 0
// and the program behaves exactly as a plain run. No MPI header is seen outside this folder.
#pragma once
#include <string>
#include <vector>

namespace spectral {

struct ProcessGroup {
  int rank = 0, size = 1;
  std::string host;  // this process's host name, for messages
  bool distributed() const { return size > 1; }
  // "rank 1 of 4 on node7" (empty for a plain run), for messages.
  std::string label() const;
};

// Whether this process was started by an MPI launcher (its environment: OMPI_COMM_WORLD_SIZE,
// PMI_SIZE or PMIX_RANK), and whether this build can take part (SPECTRAL_MPI).
bool launchedByMpi();
bool builtWithMpi();

// Initialises MPI when launched by an MPI launcher and built with it (else nothing); safe to call
// once. processGroup() is then this process's place in the group.
void initProcessGroup(int& argc, char**& argv);
const ProcessGroup& processGroup();
// MPI_Finalize (a plain run: nothing).
void finalizeProcessGroup();
// Ends every process of the group with `code` (MPI_Abort), so that no rank waits for a dead one.
[[noreturn]] void abortProcessGroup(int code);

// Rank 0 receives every rank's doubles, in rank order, with each rank's count; other ranks get
// nothing back. A plain run returns its own.
struct Gathered {
  std::vector<double> values;
  std::vector<int> counts;  // per rank
};
Gathered gatherToRoot(const std::vector<double>& mine);
// Every rank receives rank 0's integers (for verdicts and work lists).
void broadcastFromRoot(std::vector<int>& values);

}  // namespace spectral
