#include "spectral_exr.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticities.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "atomic_write.h"
#include "exr_output.h"
#include "film.h"

namespace spectral {

std::string spectralChannelName(double lambdaNm, int stokes) {
  if (stokes < 0 || stokes > 3) throw std::invalid_argument(fmt::format("Stokes component must be 0..3, got {}", stokes));
  // Six decimals, as the layout's reference implementation prints them, with a comma.
  std::string v = fmt::format("{:.6f}", lambdaNm);
  std::replace(v.begin(), v.end(), '.', ',');
  return fmt::format("S{}.{}nm", stokes, v);
}

bool parseSpectralChannelName(std::string_view name, int& stokes, double& lambdaNm) {
  if (name.size() < 5 || name[0] != 'S' || name[1] < '0' || name[1] > '3' || name[2] != '.') return false;
  std::string_view rest = name.substr(3);
  // Mantissa: digits, an optional ',' or '.', digits; then an optional exponent.
  size_t i = 0;
  std::string number;
  bool digits = false, sep = false;
  for (; i < rest.size(); ++i) {
    const char c = rest[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      number += c;
      digits = true;
    } else if ((c == ',' || c == '.') && !sep) {
      number += '.';
      sep = true;
    } else {
      break;
    }
  }
  if (!digits) return false;
  if (i < rest.size() && (rest[i] == 'e' || rest[i] == 'E')) {
    size_t j = i + 1;
    std::string exp = "e";
    if (j < rest.size() && (rest[j] == '+' || rest[j] == '-')) exp += rest[j++];
    size_t k = j;
    while (k < rest.size() && std::isdigit(static_cast<unsigned char>(rest[k]))) exp += rest[k++];
    if (k > j) {  // an exponent; otherwise 'E' is the exa prefix
      number += exp;
      i = k;
    }
  }
  std::string_view suffix = rest.substr(i);
  bool hertz = false;
  if (suffix.size() >= 2 && suffix.substr(suffix.size() - 2) == "Hz") {
    hertz = true;
    suffix.remove_suffix(2);
  } else if (!suffix.empty() && suffix.back() == 'm') {
    suffix.remove_suffix(1);
  } else {
    return false;
  }
  struct Prefix {
    std::string_view p;
    int e;
  };
  static constexpr Prefix prefixes[] = {{"", 0},   {"Y", 24}, {"Z", 21}, {"E", 18}, {"P", 15}, {"T", 12},
                                        {"G", 9},  {"M", 6},  {"k", 3},  {"h", 2},  {"da", 1}, {"d", -1},
                                        {"c", -2}, {"m", -3}, {"u", -6}, {"n", -9}, {"p", -12}};
  int e = 0;
  bool known = false;
  for (const auto& p : prefixes)
    if (suffix == p.p) {
      e = p.e;
      known = true;
    }
  if (!known) return false;
  double value = 0.0;
  const auto res = std::from_chars(number.data(), number.data() + number.size(), value);
  if (res.ec != std::errc() || res.ptr != number.data() + number.size()) return false;
  const double si = value * std::pow(10.0, e);
  double nm = 0.0;
  if (hertz) {
    if (si <= 0.0) return false;
    nm = 299792458.0 / si * 1e9;  // speed of light in vacuum (exact, SI 2019)
  } else {
    nm = si * 1e9;
  }
  if (!(nm > 0.0) || !std::isfinite(nm)) return false;
  stokes = name[1] - '0';
  lambdaNm = nm;
  return true;
}

namespace {
Imf::Chromaticities toImf(const Chromaticities& c) {
  auto v = [](Chromaticity p) { return Imath::V2f(static_cast<float>(p.x), static_cast<float>(p.y)); };
  return Imf::Chromaticities(v(c.red), v(c.green), v(c.blue), v(c.white));
}
char* sliceBase(ImageBuffer& img, int channel, const Imath::Box2i& dw) {
  const ptrdiff_t xs = static_cast<ptrdiff_t>(sizeof(float)) * img.channels, ys = xs * img.width;
  return reinterpret_cast<char*>(img.data.data() + channel) - (dw.min.x * xs + dw.min.y * ys);
}
}  // namespace

void writeSpectralExr(const std::string& path, const ImageBuffer& spectral, const std::vector<double>& wavelengthsNm,
                      const ImageBuffer& rgbPreview, const std::optional<Chromaticities>& previewChromaticities,
                      AtomicWriteSet* set) {
  const int nb = static_cast<int>(wavelengthsNm.size());
  if (nb == 0 || spectral.channels != nb || spectral.width <= 0 || spectral.height <= 0)
    throw std::invalid_argument(fmt::format(
        "cannot write '{}': expected a non-empty image with one channel per wavelength ({} wavelengths, {} channels)",
        path, nb, spectral.channels));
  for (int i = 0; i < nb; ++i)
    if (!(wavelengthsNm[i] > 0.0) || (i > 0 && !(wavelengthsNm[i] > wavelengthsNm[i - 1])))
      throw std::invalid_argument(
          fmt::format("cannot write '{}': wavelengths must be positive and strictly increasing (at index {})", path, i));
  const bool preview = rgbPreview.channels != 0;
  if (preview && (rgbPreview.channels != 3 || rgbPreview.width != spectral.width || rgbPreview.height != spectral.height))
    throw std::invalid_argument(fmt::format("cannot write '{}': the RGB preview must be 3 channels of {}x{}", path,
                                            spectral.width, spectral.height));
  std::vector<std::string> names(nb);
  for (int i = 0; i < nb; ++i) {
    names[i] = spectralChannelName(wavelengthsNm[i]);
    if (i > 0 && names[i] == names[i - 1])
      throw std::invalid_argument(fmt::format("cannot write '{}': wavelengths {} and {} nm give the same channel name '{}'",
                                              path, wavelengthsNm[i - 1], wavelengthsNm[i], names[i]));
  }
  writeAtomically(path, [&](const std::string& tmp) {
    Imf::Header header(spectral.width, spectral.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.zipCompressionLevel() = kExrZipLevel;
    header.insert("spectralLayoutVersion", Imf::StringAttribute(kSpectralLayoutVersion));
    header.insert("emissiveUnits", Imf::StringAttribute(kEmissiveUnits));
    if (preview && previewChromaticities) Imf::addChromaticities(header, toImf(*previewChromaticities));
    const Imath::Box2i dw = header.dataWindow();
    Imf::FrameBuffer fb;
    ImageBuffer& s = const_cast<ImageBuffer&>(spectral);  // OpenEXR slices take char*; only read
    const size_t xs = sizeof(float) * nb, ys = xs * spectral.width;
    for (int i = 0; i < nb; ++i) {
      header.channels().insert(names[i], Imf::Channel(Imf::FLOAT));
      fb.insert(names[i], Imf::Slice(Imf::FLOAT, sliceBase(s, i, dw), xs, ys));
    }
    if (preview) {
      ImageBuffer& p = const_cast<ImageBuffer&>(rgbPreview);
      const char* rgb[3] = {"R", "G", "B"};
      for (int c = 0; c < 3; ++c) {
        header.channels().insert(rgb[c], Imf::Channel(Imf::FLOAT));
        fb.insert(rgb[c], Imf::Slice(Imf::FLOAT, sliceBase(p, c, dw), sizeof(float) * 3, sizeof(float) * 3 * p.width));
      }
    }
    Imf::OutputFile out(tmp.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(spectral.height);
  }, set);
}

void writeSpectralExr(const std::string& path, const Film& film, const ColorPipeline& pipeline) {
  const int nb = film.options().spectralBins;
  if (nb <= 0)
    throw std::invalid_argument(
        fmt::format("cannot write spectral EXR '{}': the film has no spectral bins (set FilmOptions::spectralBins)", path));
  std::vector<double> lambda(nb);
  for (int b = 0; b < nb; ++b) lambda[b] = film.binCenter(b);
  ImageBuffer rgb = film.xyzImage();
  pipeline.toWorkingSpace(rgb);
  writeSpectralExr(path, film.binImage(), lambda, rgb, pipeline.workingSpaceChromaticities());
}

SpectralExrImage readSpectralExr(const std::string& path) {
  try {
    Imf::InputFile in(path.c_str());
    const Imf::Header& h = in.header();
    const Imath::Box2i dw = h.dataWindow();
    const int w = dw.max.x - dw.min.x + 1, ht = dw.max.y - dw.min.y + 1;
    SpectralExrImage r;
    std::vector<std::pair<double, std::string>> found;
    bool hasR = false, hasG = false, hasB = false;
    for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
      const std::string n = it.name();
      int stokes = 0;
      double nm = 0.0;
      if (parseSpectralChannelName(n, stokes, nm) && stokes == 0) found.emplace_back(nm, n);
      hasR |= n == "R";
      hasG |= n == "G";
      hasB |= n == "B";
    }
    if (found.empty()) throw std::runtime_error("no emissive spectral channel (S0.<wavelength>nm)");
    std::sort(found.begin(), found.end());
    for (size_t i = 1; i < found.size(); ++i)
      if (found[i].first == found[i - 1].first)
        throw std::runtime_error(fmt::format("channels '{}' and '{}' have the same wavelength", found[i - 1].second,
                                             found[i].second));
    const int nb = static_cast<int>(found.size());
    r.spectral = ImageBuffer(w, ht, nb);
    Imf::FrameBuffer fb;
    for (int i = 0; i < nb; ++i) {
      r.wavelengthsNm.push_back(found[i].first);
      r.channelNames.push_back(found[i].second);
      fb.insert(found[i].second, Imf::Slice(Imf::FLOAT, sliceBase(r.spectral, i, dw), sizeof(float) * nb,
                                            sizeof(float) * nb * static_cast<size_t>(w)));
    }
    if (hasR && hasG && hasB) {
      r.rgb = ImageBuffer(w, ht, 3);
      const char* rgb[3] = {"R", "G", "B"};
      for (int c = 0; c < 3; ++c)
        fb.insert(rgb[c], Imf::Slice(Imf::FLOAT, sliceBase(r.rgb, c, dw), sizeof(float) * 3,
                                     sizeof(float) * 3 * static_cast<size_t>(w)));
    }
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);
    for (auto it = h.begin(); it != h.end(); ++it)
      if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute())) r.stringAttributes[it.name()] = s->value();
    if (Imf::hasChromaticities(h)) {
      const Imf::Chromaticities& c = Imf::chromaticities(h);
      auto p = [](const Imath::V2f& v) { return Chromaticity{v.x, v.y}; };
      r.chromaticities = Chromaticities{p(c.red), p(c.green), p(c.blue), p(c.white)};
    }
    return r;
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("cannot read spectral EXR '{}': {}", path, e.what()));
  }
}

}  // namespace spectral
