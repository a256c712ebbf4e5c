// The work queue of a build without MPI: one process works through the items in order.
#include "work_queue.h"

namespace spectral {

void runWorkQueue(const ProcessGroup&, int n, const std::function<std::string(int)>& work,
                  const std::function<void(int, int, const std::string&)>& done) {
  for (int i = 0; i < n; ++i) done(i, 0, work(i));
}

}  // namespace spectral
