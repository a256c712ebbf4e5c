// Box reduction of an image to the means of k × k pixel blocks: the scale at which a dithered
// method (screen-door transparency's ordered mask) is meant to be seen, and compared.
#pragma once
#include "image_metrics.h"

namespace spectral::compare {

// Blocks at the right and bottom edges that are cut short average what they hold. k ≥ 1;
// k = 1 returns the image unchanged.
RgbImage blockMean(const RgbImage& image, int k);

}  // namespace spectral::compare
