// Linear OpenEXR output: the film's XYZ converted to the working space (through OCIO), 32-bit
// float R, G, B, with the chromaticities attribute of the working space.
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "color_pipeline.h"
#include "image_buffer.h"

namespace spectral {

class Film;
class AtomicWriteSet;

// The deflate level of every EXR we write (ZIP compression, lossless). Level 1 instead of
// OpenEXR's default 4: on a 1280 × 720 float frame 4 % larger files for about a sixth of a second
// less CPU (issue 12's frame benchmark, bench/frame_720.sh).
inline constexpr int kExrZipLevel = 1;

// Low level: writes a 3-channel image as R, G, B (float), with chromaticities if given and
// extra string attributes. Atomic (see atomic_write.h); errors name the file. With a set, the file
// is only written into it (published by the set's commit).
void writeRgbExr(const std::string& path, const ImageBuffer& rgb, const std::optional<Chromaticities>& chroma,
                 const std::vector<std::pair<std::string, std::string>>& stringAttributes = {},
                 AtomicWriteSet* set = nullptr);

// XYZ (3 channels, e.g. Film::xyzImage()) → working space of the pipeline → EXR. Also records the
// OCIO colour space name in the string attribute "colorSpace". The image is converted in place:
// move it in when it is not needed afterwards (a frame's worth of memory less).
void writeLinearExr(const std::string& path, ImageBuffer xyz, const ColorPipeline& pipeline,
                    AtomicWriteSet* set = nullptr);
void writeLinearExr(const std::string& path, const Film& film, const ColorPipeline& pipeline);

// Reads R, G, B of an EXR written above (or any RGB EXR) as floats, and its chromaticities if
// present. Throws std::runtime_error naming the file.
struct RgbExrImage {
  ImageBuffer rgb;
  std::optional<Chromaticities> chromaticities;
};
RgbExrImage readRgbExr(const std::string& path);

}  // namespace spectral
