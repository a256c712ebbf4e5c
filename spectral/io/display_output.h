// Display images (PNG, JPEG, or any 8-bit format OpenImageIO writes): the film's XYZ through
// the OCIO display and view of the pipeline, quantised to 8 bits.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "color_pipeline.h"
#include "image_buffer.h"

namespace spectral {

class Film;
class AtomicWriteSet;

// Display-encoded floats (3 channels) → 8-bit code values: round(clamp(v, 0, 1)·255), NaN → 0.
// With dither, triangular noise on (−1, +1) code value (the sum of two uniform draws) is added before
// rounding, from a hash of (x, y, channel) so the result is reproducible.
std::vector<std::uint8_t> quantize8(const ImageBuffer& display, bool dither);

// Writes 8-bit RGB through OpenImageIO (the image module, image_plugin.h); the format comes from the extension (.png, .jpg, ...).
// Atomic (see atomic_write.h); errors name the file. With a set, only written into it.
void writeImage8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb8,
                 int jpegQuality = 95, AtomicWriteSet* set = nullptr);

// XYZ (3 channels) → display/view of the pipeline → 8-bit file, with the pipeline's dither and
// JPEG quality options.
void writeDisplayImage(const std::string& path, const ImageBuffer& xyz, const ColorPipeline& pipeline,
                       AtomicWriteSet* set = nullptr);
void writeDisplayImage(const std::string& path, const Film& film, const ColorPipeline& pipeline);

}  // namespace spectral
