// Items of work dealt out to the ranks one at a time, as each asks for its next (dynamic load
// balancing: a rank that drew a cheap item asks again sooner). Rank 0 both works and deals: a
// dealer thread answers the other ranks' requests, polling at 10 ms so that it takes no core, while
// rank 0's own thread works through the same queue. Every result (bytes) reaches rank 0 as its
// item finishes — carried by the rank's next request — so rank 0 can keep its output current, and
// what finished before a rank died is not lost. A plain run works through the items in order.
#pragma once
#include <functional>
#include <string>

#include "process_group.h"

namespace spectral {

// Items 0 … n−1 are handed out in that order (put the costly ones first). `work` runs on the rank
// that drew the item and returns its result; `done` runs on rank 0 for every item, from one thread
// at a time (serialised), with the rank that did it. Returns when every item is done.
void runWorkQueue(const ProcessGroup& group, int n, const std::function<std::string(int item)>& work,
                  const std::function<void(int item, int rank, const std::string& result)>& done);

}  // namespace spectral
