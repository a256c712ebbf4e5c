#include <fmt/format.h>

#include <cstdlib>

#include "process_group.h"

namespace spectral {

std::string ProcessGroup::label() const {
  return distributed() ? fmt::format("rank {} of {} on {}", rank, size, host) : std::string();
}

bool launchedByMpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

}  // namespace spectral
