#include "exr_output.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticities.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <fmt/format.h>

#include <stdexcept>

#include "atomic_write.h"
#include "film.h"

namespace spectral {

namespace {
Imf::Chromaticities toImf(const Chromaticities& c) {
  auto v = [](Chromaticity p) { return Imath::V2f(static_cast<float>(p.x), static_cast<float>(p.y)); };
  return Imf::Chromaticities(v(c.red), v(c.green), v(c.blue), v(c.white));
}
}  // namespace

void writeRgbExr(const std::string& path, const ImageBuffer& rgb, const std::optional<Chromaticities>& chroma,
                 const std::vector<std::pair<std::string, std::string>>& stringAttributes, AtomicWriteSet* set) {
  if (rgb.channels != 3 || rgb.width <= 0 || rgb.height <= 0)
    throw std::invalid_argument(fmt::format("cannot write '{}': expected a non-empty 3-channel image, got {}x{}x{}",
                                            path, rgb.width, rgb.height, rgb.channels));
  writeAtomically(path, [&](const std::string& tmp) {
    Imf::Header header(rgb.width, rgb.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.zipCompressionLevel() = kExrZipLevel;
    if (chroma) Imf::addChromaticities(header, toImf(*chroma));
    for (const auto& [k, v] : stringAttributes) header.insert(k, Imf::StringAttribute(v));
    Imf::FrameBuffer fb;
    const char* names[3] = {"R", "G", "B"};
    const size_t xs = sizeof(float) * 3, ys = xs * rgb.width;
    for (int c = 0; c < 3; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, const_cast<char*>(reinterpret_cast<const char*>(&rgb.data[c])), xs, ys));
    }
    Imf::OutputFile out(tmp.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(rgb.height);
  }, set);
}

void writeLinearExr(const std::string& path, ImageBuffer xyz, const ColorPipeline& pipeline, AtomicWriteSet* set) {
  pipeline.toWorkingSpace(xyz);
  writeRgbExr(path, xyz, pipeline.workingSpaceChromaticities(), {{"colorSpace", pipeline.workingSpace()}}, set);
}

void writeLinearExr(const std::string& path, const Film& film, const ColorPipeline& pipeline) {
  writeLinearExr(path, film.xyzImage(), pipeline);
}

RgbExrImage readRgbExr(const std::string& path) {
  try {
    Imf::InputFile in(path.c_str());
    const Imath::Box2i dw = in.header().dataWindow();
    const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
    RgbExrImage r;
    r.rgb = ImageBuffer(w, h, 3);
    Imf::FrameBuffer fb;
    const char* names[3] = {"R", "G", "B"};
    const size_t xs = sizeof(float) * 3, ys = xs * w;
    for (int c = 0; c < 3; ++c) {
      if (!in.header().channels().findChannel(names[c]))
        throw std::runtime_error(fmt::format("no channel '{}'", names[c]));
      char* base = reinterpret_cast<char*>(r.rgb.data.data() + c) -
                   (static_cast<ptrdiff_t>(dw.min.x) * xs + static_cast<ptrdiff_t>(dw.min.y) * ys);
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, base, xs, ys));
    }
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
    if (Imf::hasChromaticities(in.header())) {
      const Imf::Chromaticities& c = Imf::chromaticities(in.header());
      auto p = [](const Imath::V2f& v) { return Chromaticity{v.x, v.y}; };
      r.chromaticities = Chromaticities{p(c.red), p(c.green), p(c.blue), p(c.white)};
    }
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("cannot read EXR '{}': {}", path, e.what()));
  }
}

}  // namespace spectral
