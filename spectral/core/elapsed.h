// Wall-clock seconds since a steady_clock time point: how every render, solve and run here is timed.
#pragma once
#include <chrono>

namespace spectral {

inline double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace spectral
