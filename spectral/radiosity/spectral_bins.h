// The radiosity solver's wavelength bins: B, E and ρ are carried as one mean value per bin.
//   2 bins of 20 nm over 360–400 nm, 25 of 12 nm over 400–700 nm, 5 of 26 nm over 700–830 nm: 32.
// 12 nm is three steps of the measured Cornell box reflectances (400–700 nm every 4 nm,
// refscenes/data/cornell_box_reflectance.csv) and a tenth of the lamp's 100 nm knots, so their
// edges (the red paint's rise near 600 nm) keep their shape; outside 400–700 nm the eye's
// sensitivity is small and the bins are wider. A spectrum's bin value is its mean over the bin
// (the trapezoid rule on 1 nm steps). The film then reads a bin's value at every wavelength
// inside it (piecewise constant, so the bin means are what the film integrates), and goes through
// the CIE observer and OpenColorIO as every render does.
#pragma once
#include <array>

#include "spectral/core/spectrum.h"

namespace spectral::radiosity {

inline constexpr int kBins = 32;
using BinSpectrum = std::array<float, kBins>;

// Edge b (0 ≤ b ≤ kBins) in nm: edge 0 = 360, edge kBins = 830.
float binEdge(int b);
inline float binWidth(int b) { return binEdge(b + 1) - binEdge(b); }
// The bin holding λ (λ below 360 → 0, above 830 → kBins − 1).
int binOf(float lambda);
// The mean of s over each bin.
BinSpectrum binMeans(const Spectrum& s);
// Σ_b v_b·Δλ_b: the integral over 360–830 nm of the piecewise-constant spectrum.
double binIntegral(const BinSpectrum& v);

}  // namespace spectral::radiosity
