// The per-pixel standard error of the film's estimate (the path tracer's; any ray-traced render
// can ask for it with RenderOptions::pixelErrors, which gives the film its second moments,
// FilmOptions::moments). Each sample adds its colour x = the film's
// (1/N)·Σ_i L(λ_i)·cmf(λ_i)/pdf(λ_i) (CIE XYZ, Y = 1 for unit radiance) with its filter weight
// w to the pixel's sums Σw, Σw², Σw·x and Σw·x² — the film keeps them, so that they travel
// with its tiles and across processes (spectral/mpi) like every other sum. The pixel's value is m = Σw·x/Σw, the
// weighted variance of the samples s² = Σw·x²/Σw − m², and with the effective sample count
// n = (Σw)²/Σw² (spp for the box filter) the standard error of m is σ = √(s²/(n − 1)) per
// channel. The samples of a pixel are taken as independent: the renderer's stratification of
// pixel positions and wavelengths makes the true error smaller than this, never larger.
#pragma once
#include <Imath/ImathVec.h>

#include <vector>

#include "../io/film.h"
#include "../io/image_buffer.h"

namespace spectral {

class PixelErrorFilm {
 public:
  // The sums of a film with moments (FilmOptions::moments); throws std::invalid_argument for a
  // film without them.
  explicit PixelErrorFilm(const Film& film);

  int width() const { return width_; }
  int height() const { return height_; }

  // σ of X, Y, Z of the pixel; 0 where fewer than two samples (n ≤ 1) give no variance.
  Imath::V3d standardError(int x, int y) const;
  // The pixel's mean (the film's pixelXyz, from these sums).
  Imath::V3d mean(int x, int y) const;
  // σ_X, σ_Y, σ_Z of every pixel (3 channels).
  ImageBuffer image() const;
  // Σ σ_Y / Σ Y over the image: the mean relative standard error of the luminance (0 for a
  // black image).
  double meanRelativeError() const;
  // Whether every pixel had n > 1 (spp ≥ 2 with the box filter): otherwise σ is not known.
  bool complete() const;

 private:
  int width_, height_;
  std::vector<double> w1_, w2_;
  std::vector<Imath::V3d> s1_, s2_;
};

}  // namespace spectral
