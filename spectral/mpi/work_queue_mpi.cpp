// The work queue over MPI point-to-point messages (work_queue.h). A request is one message of
// bytes: the 4-byte item the rank just finished (−1 for its first request) followed by that item's
// result; the answer is the next item, or −1 when none is left.
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

#include "work_queue.h"

namespace spectral {
namespace {

constexpr int kTagRequest = 71, kTagItem = 72;

std::vector<char> request(int finished, const std::string& result) {
  std::vector<char> m(sizeof(int) + result.size());
  std::memcpy(m.data(), &finished, sizeof(int));
  std::memcpy(m.data() + sizeof(int), result.data(), result.size());
  return m;
}

}  // namespace

void runWorkQueue(const ProcessGroup& group, int n, const std::function<std::string(int)>& work,
                  const std::function<void(int, int, const std::string&)>& done) {
  if (!group.distributed()) {
    for (int i = 0; i < n; ++i) done(i, 0, work(i));
    return;
  }
  if (group.rank != 0) {
    int finished = -1;
    std::string result;
    for (;;) {
      const std::vector<char> m = request(finished, result);
      MPI_Send(m.data(), static_cast<int>(m.size()), MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD);
      int item = -1;
      MPI_Recv(&item, 1, MPI_INT, 0, kTagItem, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (item < 0) return;
      result = work(item);
      finished = item;
    }
  }
  // Rank 0: the dealer thread serves the others; this thread works too. Only the dealer calls MPI
  // until it ends (MPI_THREAD_SERIALIZED, process_group_mpi.cpp).
  std::atomic<int> next{0};
  std::mutex doneMutex;
  std::thread dealer([&] {
    int stopped = 0;
    while (stopped < group.size - 1) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      int bytes = 0;
      MPI_Get_count(&st, MPI_CHAR, &bytes);
      std::vector<char> m(static_cast<size_t>(bytes));
      MPI_Recv(m.data(), bytes, MPI_CHAR, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      int finished = -1;
      std::memcpy(&finished, m.data(), sizeof(int));
      if (finished >= 0) {
        std::lock_guard<std::mutex> lock(doneMutex);
        done(finished, st.MPI_SOURCE, std::string(m.data() + sizeof(int), m.size() - sizeof(int)));
      }
      int item = next.fetch_add(1);
      if (item >= n) {
        item = -1;
        ++stopped;
      }
      MPI_Send(&item, 1, MPI_INT, st.MPI_SOURCE, kTagItem, MPI_COMM_WORLD);
    }
  });
  for (int item = next.fetch_add(1); item < n; item = next.fetch_add(1)) {
    const std::string r = work(item);
    std::lock_guard<std::mutex> lock(doneMutex);
    done(item, 0, r);
  }
  dealer.join();
}

}  // namespace spectral
