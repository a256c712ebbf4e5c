// The process group of a build without MPI: always one process.
#include <cstdlib>

#include "process_group.h"

namespace spectral {
namespace {
const ProcessGroup g_group;
}

bool builtWithMpi() { return false; }
void initProcessGroup(int&, char**&) {}
const ProcessGroup& processGroup() { return g_group; }
void finalizeProcessGroup() {}
void abortProcessGroup(int code) { std::exit(code); }
Gathered gatherToRoot(const std::vector<double>& mine) { return {mine, {static_cast<int>(mine.size())}}; }
void broadcastFromRoot(std::vector<int>&) {}

}  // namespace spectral
