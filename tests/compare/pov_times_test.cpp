#include "compare/lib/pov_times.h"

#include <gtest/gtest.h>

using spectral::compare::parsePovTimes;

// The blocks as POV-Ray 3.7.0.10 prints them (a radiosity run: every phase present).
TEST(PovTimes, SumsEveryPhase) {
  const std::string out =
      "Parser Time\n"
      "  Parse Time:       0 hours  0 minutes  0 seconds (0.012 seconds)\n"
      "              using 1 thread(s) with 0.011 CPU-seconds total\n"
      "  Bounding Time:    0 hours  0 minutes  0 seconds (0.003 seconds)\n"
      "              using 1 thread(s) with 0.002 CPU-seconds total\n"
      "Render Time:\n"
      "  Photon Time:      No photons\n"
      "  Radiosity Time:   0 hours  0 minutes  5 seconds (5.250 seconds)\n"
      "              using 2 thread(s) with 10.100 CPU-seconds total\n"
      "  Trace Time:       0 hours  1 minutes  2 seconds (62.500 seconds)\n"
      "              using 2 thread(s) with 124.000 CPU-seconds total\n"
      "POV-Ray finished\n";
  const auto t = parsePovTimes(out);
  EXPECT_TRUE(t.found);
  EXPECT_DOUBLE_EQ(t.parse, 0.012);
  EXPECT_DOUBLE_EQ(t.bounding, 0.003);
  EXPECT_DOUBLE_EQ(t.photon, 0.0);
  EXPECT_DOUBLE_EQ(t.radiosity, 5.25);
  EXPECT_DOUBLE_EQ(t.trace, 62.5);
  EXPECT_NEAR(t.renderSeconds(), 67.765, 1e-12);
  EXPECT_NEAR(t.cpu, 0.011 + 0.002 + 10.1 + 124.0, 1e-9);
}

TEST(PovTimes, OutputWithoutStatisticsIsNotFound) {
  const auto t = parsePovTimes("Parse Error: No objects in scene\n");
  EXPECT_FALSE(t.found);
  EXPECT_EQ(t.renderSeconds(), 0.0);
  EXPECT_FALSE(parsePovTimes("  Trace Time:  garbage (x seconds)\n").found);
}
