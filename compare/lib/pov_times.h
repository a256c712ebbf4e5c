// POV-Ray's own account of its run time: the "Parser Time" and "Render Time" blocks of its
// statistics output (printed unless -GS),
//   Parse Time:       0 hours  0 minutes  0 seconds (0.001 seconds)
//   Bounding Time:    …  (0.000 seconds)
//   Photon Time:      No photons | … (x seconds)
//   Radiosity Time:   No radiosity | … (x seconds)
//   Trace Time:       … (0.008 seconds)
// each followed by "using T thread(s) with C CPU-seconds total". The render alone is the sum of
// the five wall times; it leaves out the process's start-up, option parsing, the image write and
// shut-down, which is what the report compares with our in-process time (scene load, acceleration
// structure, solve and render; compare/lib/scene_compare.cpp).
#pragma once
#include <string>

namespace spectral::compare {

struct PovTimes {
  double parse = 0, bounding = 0, photon = 0, radiosity = 0, trace = 0;  // wall seconds
  double cpu = 0;     // the CPU-seconds of every phase, summed
  bool found = false;  // a Trace Time line was there
  double renderSeconds() const { return parse + bounding + photon + radiosity + trace; }
};

// Reads the times from POV-Ray's output; phases it does not print count 0.
PovTimes parsePovTimes(const std::string& output);

}  // namespace spectral::compare
