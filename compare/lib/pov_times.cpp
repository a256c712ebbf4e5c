#include "pov_times.h"

#include <cstdlib>
#include <sstream>

namespace spectral::compare {
namespace {

// The number in "(x seconds)" on the line, or a negative value.
double parenthesisedSeconds(const std::string& line) {
  const auto open = line.rfind('(');
  if (open == std::string::npos || line.find("seconds)", open) == std::string::npos) return -1;
  char* end = nullptr;
  const double v = std::strtod(line.c_str() + open + 1, &end);
  return end != line.c_str() + open + 1 && v >= 0 ? v : -1;
}

// The number before "CPU-seconds total" on a "using … thread(s) with C CPU-seconds total" line.
double cpuSeconds(const std::string& line) {
  const auto with = line.find(" with ");
  if (line.find("CPU-seconds") == std::string::npos || with == std::string::npos) return -1;
  char* end = nullptr;
  const double v = std::strtod(line.c_str() + with + 6, &end);
  return end != line.c_str() + with + 6 && v >= 0 ? v : -1;
}

}  // namespace

PovTimes parsePovTimes(const std::string& output) {
  PovTimes t;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    const std::string s = line.substr(first);
    const struct {
      const char* prefix;
      double* slot;
    } phases[] = {{"Parse Time:", &t.parse},     {"Bounding Time:", &t.bounding}, {"Photon Time:", &t.photon},
                  {"Radiosity Time:", &t.radiosity}, {"Trace Time:", &t.trace}};
    bool phase = false;
    for (const auto& p : phases)
      if (s.rfind(p.prefix, 0) == 0) {
        const double v = parenthesisedSeconds(s);
        if (v >= 0) *p.slot += v;  // "No photons" / "No radiosity": nothing
        if (p.slot == &t.trace && v >= 0) t.found = true;
        phase = true;
      }
    if (!phase && s.rfind("using ", 0) == 0) {
      const double c = cpuSeconds(s);
      if (c >= 0) t.cpu += c;
    }
  }
  return t;
}

}  // namespace spectral::compare
