// An index row as bytes, for sending it from the rank that compared a scene to rank 0, which
// writes the suite's index (`mpirun -np K compare suite`, spectral/mpi/work_queue.h). Exact: the
// doubles travel as their bits, so the index is the one a single process writes.
#pragma once
#include <string>
#include <vector>

#include "html_report.h"

namespace spectral::compare {

std::string encodeIndexRow(const IndexRow& row);
// Throws std::runtime_error for bytes that encodeIndexRow did not make.
IndexRow decodeIndexRow(const std::string& bytes);

// Several rows (a scene with a second comparison has two), each as encodeIndexRow makes it.
std::string encodeIndexRows(const std::vector<IndexRow>& rows);
std::vector<IndexRow> decodeIndexRows(const std::string& bytes);

}  // namespace spectral::compare
