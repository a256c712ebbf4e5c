// IES files whose angle counts promise far more candela values than the file holds: the reader must
// report the missing values, not reserve room for the promised 10^10 of them (found by reading
// parseIes while writing its fuzz harness; a fuzz input cannot reach it, as the counts need as many
// angles written out, ~1 MB, above the harness's -max_len).
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "spectral/io/ies_file.h"

namespace spectral {
namespace {

TEST(IesCounts, HugeCountsWithoutValuesAreAnErrorNotAnAllocation) {
  constexpr int kAngles = 100000;  // the reader's limit per angle list
  std::string s = "IESNA:LM-63-2002\nTILT=NONE\n1 -1 1 100000 100000 1 2 0 0 0\n1 1 10\n";
  for (int list = 0; list < 2; ++list) {
    for (int i = 0; i < kAngles; ++i) s += std::to_string(i) + ' ';
    s += '\n';
  }
  s += "1 2 3\n";  // three of the 10^10 values
  try {
    (void)parseIes(s, "huge.ies");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("huge.ies:8:"), std::string::npos) << m;  // the end of the file: after its 7 lines
    EXPECT_NE(m.find("unexpected end of file"), std::string::npos) << m;
  }
  // bad_alloc (from reserving 80 GB) is not a runtime_error and fails the test above.
}

}  // namespace
}  // namespace spectral
