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

// Low level: writes a 3-channel image as R, G, B (float), with chromaticities if given and
// extra string attributes. Atomic (see atomic_write.h); errors name the file. With a set, the file
// is only written into it (published by the set's commit).
void writeRgbExr(const std::string& path, const ImageBuffer& rgb, const std::optional<Chromaticities>& chroma,
                 const std::vector<std::pair<std::string, std::string>>& stringAttributes = {},
                 AtomicWriteSet* set = nullptr);

// XYZ (3 channels, e.g. Film::xyzImage()) → working space of the pipeline → EXR. Also records the
// OCIO colour space name in the string attribute "colorSpace".
void writeLinearExr(const std::string& path, const ImageBuffer& xyz, const ColorPipeline& pipeline,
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
