// The numbers N of wavelengths a ray carries that the renderer is compiled for, listed once, in
// SPECTRAL_FOR_COUNTS: it expands X(a, n) for each n. The shading code is compiled for N = 1 as
// well (a spectrally separable scene is shaded at one wavelength, reduced_integrator.h):
// SPECTRAL_FOR_SHADING_COUNTS. Everything else (the list of supported counts, the run-time
// choice, the explicit instantiations) is derived from these two lines.
#pragma once
#include <algorithm>
#include <array>
#include <string>
#include <type_traits>

#define SPECTRAL_FOR_COUNTS(X, a) X(a, 4) X(a, 8) X(a, 16)
#define SPECTRAL_FOR_SHADING_COUNTS(X, a) X(a, 1) SPECTRAL_FOR_COUNTS(X, a)

// `SPECTRAL_INSTANTIATE_SHADING(T)` in the .cpp that defines the members of a class template
// T<int N>, `SPECTRAL_DECLARE_SHADING(T)` in its header.
#define SPECTRAL_DETAIL_INSTANTIATE(T, n) template class T<n>;
#define SPECTRAL_DETAIL_DECLARE(T, n) extern template class T<n>;
#define SPECTRAL_INSTANTIATE_SHADING(T) SPECTRAL_FOR_SHADING_COUNTS(SPECTRAL_DETAIL_INSTANTIATE, T)
#define SPECTRAL_DECLARE_SHADING(T) SPECTRAL_FOR_SHADING_COUNTS(SPECTRAL_DETAIL_DECLARE, T)

namespace spectral {

#define SPECTRAL_DETAIL_COUNT_ITEM(a, n) n,
inline constexpr std::array kSupportedWavelengthCounts{SPECTRAL_FOR_COUNTS(SPECTRAL_DETAIL_COUNT_ITEM, _)};
#undef SPECTRAL_DETAIL_COUNT_ITEM

inline bool isSupportedWavelengthCount(int n) {
  return std::find(kSupportedWavelengthCounts.begin(), kSupportedWavelengthCounts.end(), n) != kSupportedWavelengthCounts.end();
}

// "4, 8 or 16", for messages.
inline std::string supportedWavelengthCountsText() {
  std::string s;
  for (size_t i = 0; i < kSupportedWavelengthCounts.size(); ++i) {
    if (i > 0) s += i + 1 == kSupportedWavelengthCounts.size() ? " or " : ", ";
    s += std::to_string(kSupportedWavelengthCounts[i]);
  }
  return s;
}

// Calls f(std::integral_constant<int, N>{}) for the supported N equal to n; false when there is none.
template <class F>
bool withWavelengthCount(int n, F&& f) {
#define SPECTRAL_DETAIL_DISPATCH(a, k)   \
  if (n == k) {                          \
    f(std::integral_constant<int, k>{}); \
    return true;                         \
  }
  SPECTRAL_FOR_COUNTS(SPECTRAL_DETAIL_DISPATCH, _)
#undef SPECTRAL_DETAIL_DISPATCH
  return false;
}

}  // namespace spectral
