#include "block_mean.h"

#include <stdexcept>

namespace spectral::compare {

RgbImage blockMean(const RgbImage& in, int k) {
  if (k < 1) throw std::invalid_argument("blockMean: block size must be at least 1");
  if (k == 1) return in;
  RgbImage out((in.width + k - 1) / k, (in.height + k - 1) / k);
  out.source = in.source;
  out.encoding = in.encoding;
  out.metadata = in.metadata;
  for (int by = 0; by < out.height; ++by)
    for (int bx = 0; bx < out.width; ++bx) {
      double sum[3] = {0, 0, 0};
      int n = 0;
      for (int y = by * k; y < std::min(in.height, (by + 1) * k); ++y)
        for (int x = bx * k; x < std::min(in.width, (bx + 1) * k); ++x, ++n)
          for (int c = 0; c < 3; ++c) sum[c] += in.pixel(x, y)[c];
      for (int c = 0; c < 3; ++c) out.pixel(bx, by)[c] = static_cast<float>(sum[c] / n);
    }
  return out;
}

}  // namespace spectral::compare
