#include "spectral/core/text.h"
#include "image_metrics.h"

#include <fmt/format.h>

#include <OpenImageIO/imageio.h>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "spectral/color/rgb_colorspace.h"

namespace spectral::compare {
namespace {

// sRGB transfer function, encoded → linear (IEC 61966-2-1:1999, §5.2).
float srgbDecode(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// Index of the channel called `name` or "<layer>.name"; -1 if none.
int findChannel(const OIIO::ImageSpec& spec, const std::string& name) {
  for (int c = 0; c < spec.nchannels; ++c)
    if (spec.channelnames[c] == name) return c;
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string& n = spec.channelnames[c];
    if (n.size() > name.size() + 1 && n.compare(n.size() - name.size() - 1, std::string::npos, "." + name) == 0)
      return c;
  }
  return -1;
}

// CIE 1976 L*a*b* (CIE 015:2018 §8.2.1), relative to `white`.
double labF(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

Lab xyzToLabRelative(const Imath::V3d& xyz, const Imath::V3d& white) {
  const double fx = labF(xyz.x / white.x), fy = labF(xyz.y / white.y), fz = labF(xyz.z / white.z);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

// Smallest of 1, 2, 2.5, 5 × 10^k that is ≥ x (x > 0).
double niceCeil(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p >= x * (1.0 - 1e-12)) return m * p;
  return 10.0 * p;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json statsJson(const ErrorStats& s) {
  return {{"mean", number(s.mean)},
          {"p50", number(s.p50)},
          {"p95", number(s.p95)},
          {"p99", number(s.p99)},
          {"max", number(s.max)},
          {"threshold", number(s.threshold)},
          {"fraction_over", number(s.fractionOver)},
          {"histogram",
           {{"lo", s.histogram.lo}, {"hi", s.histogram.hi}, {"counts", s.histogram.counts},
            {"overflow", s.histogram.overflow}}}};
}

}  // namespace

RgbImage readRgbImage(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(fmt::format("cannot read image '{}': {}", path, OIIO::geterror()));
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
    throw std::runtime_error(fmt::format("image '{}' is empty ({}×{}, {} channels)", path, spec.width,
                                         spec.height, spec.nchannels));
  if (spec.depth > 1) throw std::runtime_error(fmt::format("image '{}' is a volume; expected a 2D image", path));
  std::vector<float> all(spec.image_pixels() * static_cast<size_t>(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data()))
    throw std::runtime_error(fmt::format("cannot read the pixels of '{}': {}", path, in->geterror()));
  int ch[3] = {findChannel(spec, "R"), findChannel(spec, "G"), findChannel(spec, "B")};
  if (ch[0] < 0 || ch[1] < 0 || ch[2] < 0) {
    if (spec.nchannels >= 3)
      ch[0] = 0, ch[1] = 1, ch[2] = 2;
    else
      ch[0] = ch[1] = ch[2] = 0;  // grey (Y or YA)
  }

  const bool floatData = spec.format.basetype == OIIO::TypeDesc::FLOAT ||
                         spec.format.basetype == OIIO::TypeDesc::HALF ||
                         spec.format.basetype == OIIO::TypeDesc::DOUBLE;
  const std::string cs = lower(spec.get_string_attribute("oiio:ColorSpace"));
  const float gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
  enum class Decode { Linear, Srgb, Gamma } decode = Decode::Linear;
  RgbImage img(spec.width, spec.height);
  img.source = path;
  if (floatData || cs.find("linear") != std::string::npos) {
    img.encoding = floatData ? "linear (floating-point data)" : "linear (as the file states)";
  } else if (gamma > 0.0f && cs.find("srgb") == std::string::npos) {
    decode = Decode::Gamma;
    img.encoding = fmt::format("decoded with gamma {:g}", gamma);
  } else {
    decode = Decode::Srgb;
    img.encoding = "decoded with the sRGB transfer function";
  }
  img.metadata.emplace_back("file format", in->format_name());
  img.metadata.emplace_back("channels", fmt::format("{} of {} ({}, {}, {}), {}", ch[0] == ch[1] ? 1 : 3,
                                                    spec.nchannels, spec.channelnames[ch[0]],
                                                    spec.channelnames[ch[1]], spec.channelnames[ch[2]],
                                                    spec.format.c_str()));
  for (const char* key : {"Software", "DateTime", "compression", "oiio:ColorSpace"}) {
    const std::string v = spec.get_string_attribute(key);
    if (!v.empty()) img.metadata.emplace_back(key, v);
  }
  in->close();
  const size_t n = img.pixelCount();
  for (size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c) {
      float v = all[p * spec.nchannels + ch[c]];
      if (decode == Decode::Srgb)
        v = srgbDecode(v);
      else if (decode == Decode::Gamma)
        v = std::pow(std::max(v, 0.0f), gamma);
      img.rgb[p * 3 + c] = v;
    }
  return img;
}

void writeRgbImage(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != image.pixelCount() * 3)
    throw std::invalid_argument(fmt::format("cannot write '{}': the image is empty or inconsistent", path));
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}': {}", path, OIIO::geterror()));
  const std::string f = lower(out->format_name());
  const bool floats = f == "openexr" || f == "hdr" || f == "tiff";
  OIIO::ImageSpec spec(image.width, image.height, 3, floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  spec.channelnames = {"R", "G", "B"};
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, image.rgb.data()) || !out->close())
    throw std::runtime_error(fmt::format("cannot write '{}': {}", path, out->geterror()));
}

Lab linearRgbToLab(const float rgb[3], const std::string& colorSpace, double exposure) {
  const auto& cs = spectral::colorSpace(colorSpace);
  const double s = std::exp2(exposure);
  const Imath::V3d white = cs.toXyz({1.0, 1.0, 1.0});
  return xyzToLabRelative(cs.toXyz(Imath::V3d(rgb[0], rgb[1], rgb[2]) * s), white);
}

double percentileOfSorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("percentile of an empty set");
  if (!(p >= 0.0 && p <= 100.0)) throw std::invalid_argument(fmt::format("percentile {} outside [0, 100]", p));
  const double pos = (static_cast<double>(sorted.size()) - 1.0) * p / 100.0;
  const size_t i = static_cast<size_t>(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  const double f = pos - static_cast<double>(i);
  return sorted[i] + f * (sorted[i + 1] - sorted[i]);
}

ErrorStats errorStats(const std::vector<float>& values, double threshold, int bins) {
  ErrorStats s;
  s.threshold = threshold;
  std::vector<double> v;
  v.reserve(values.size());
  for (float x : values)
    if (std::isfinite(x)) v.push_back(x);
  const int nb = std::max(bins, 1);
  s.histogram.counts.assign(static_cast<size_t>(nb), 0);
  if (v.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean = s.p50 = s.p95 = s.p99 = s.max = s.fractionOver = nan;
    return s;
  }
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  size_t over = 0;
  for (double x : v) {
    sum += x;
    over += x > threshold ? 1 : 0;
  }
  s.mean = sum / static_cast<double>(v.size());
  s.p50 = percentileOfSorted(v, 50);
  s.p95 = percentileOfSorted(v, 95);
  s.p99 = percentileOfSorted(v, 99);
  s.max = v.back();
  s.fractionOver = static_cast<double>(over) / static_cast<double>(v.size());

  const double top = std::max(s.p99, threshold > 0.0 ? threshold : 0.0) * 1.1;
  s.histogram.lo = std::min(0.0, v.front());
  s.histogram.hi = top > 0.0 ? niceCeil(top) : 1.0;
  const double w = (s.histogram.hi - s.histogram.lo) / nb;
  for (double x : v) {
    if (x >= s.histogram.hi) {
      ++s.histogram.overflow;
      continue;
    }
    const int b = std::clamp(static_cast<int>((x - s.histogram.lo) / w), 0, nb - 1);
    ++s.histogram.counts[static_cast<size_t>(b)];
  }
  return s;
}

double meanSsim(const std::vector<float>& x, const std::vector<float>& y, int width, int height,
                double dynamicRange) {
  const size_t n = static_cast<size_t>(width) * height;
  if (width <= 0 || height <= 0 || x.size() != n || y.size() != n)
    throw std::invalid_argument(fmt::format("SSIM needs two {}×{} images (got {} and {} values)", width, height,
                                            x.size(), y.size()));
  int ws = std::min({11, width, height});
  if (ws % 2 == 0) --ws;
  const int r = ws / 2;
  constexpr double sigma = 1.5;
  std::vector<double> g(static_cast<size_t>(ws));
  double gs = 0.0;
  for (int i = 0; i < ws; ++i) gs += g[i] = std::exp(-double((i - r) * (i - r)) / (2.0 * sigma * sigma));
  for (double& v : g) v /= gs;  // the 2D window is the outer product, so it also sums to 1

  // Weighted local moments over the valid window positions: first a horizontal pass, then vertical.
  const int ow = width - ws + 1, oh = height - ws + 1;
  auto filter = [&](auto&& value) {
    std::vector<double> h(static_cast<size_t>(ow) * height);
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < ow; ++i) {
        double acc = 0.0;
        for (int k = 0; k < ws; ++k) acc += g[k] * value(static_cast<size_t>(j) * width + i + k);
        h[static_cast<size_t>(j) * ow + i] = acc;
      }
    std::vector<double> out(static_cast<size_t>(ow) * oh);
    for (int j = 0; j < oh; ++j)
      for (int i = 0; i < ow; ++i) {
        double acc = 0.0;
        for (int k = 0; k < ws; ++k) acc += g[k] * h[static_cast<size_t>(j + k) * ow + i];
        out[static_cast<size_t>(j) * ow + i] = acc;
      }
    return out;
  };
  const auto mx = filter([&](size_t p) { return double(x[p]); });
  const auto my = filter([&](size_t p) { return double(y[p]); });
  const auto mxx = filter([&](size_t p) { return double(x[p]) * x[p]; });
  const auto myy = filter([&](size_t p) { return double(y[p]) * y[p]; });
  const auto mxy = filter([&](size_t p) { return double(x[p]) * y[p]; });

  const double c1 = (0.01 * dynamicRange) * (0.01 * dynamicRange);
  const double c2 = (0.03 * dynamicRange) * (0.03 * dynamicRange);
  double sum = 0.0;
  for (size_t p = 0; p < mx.size(); ++p) {
    const double ux = mx[p], uy = my[p];
    const double vx = mxx[p] - ux * ux, vy = myy[p] - uy * uy, cxy = mxy[p] - ux * uy;
    sum += ((2.0 * ux * uy + c1) * (2.0 * cxy + c2)) / ((ux * ux + uy * uy + c1) * (vx + vy + c2));
  }
  return sum / static_cast<double>(mx.size());
}

ImageComparison compareImages(const RgbImage& test, const RgbImage& ref, const CompareOptions& o) {
  if (test.width <= 0 || test.height <= 0 || ref.width <= 0 || ref.height <= 0)
    throw std::invalid_argument("cannot compare an empty image");
  if (test.width != ref.width || test.height != ref.height)
    throw std::invalid_argument(fmt::format("images differ in size: '{}' is {}×{}, '{}' is {}×{}",
                                            test.source.empty() ? "first" : test.source, test.width, test.height,
                                            ref.source.empty() ? "second" : ref.source, ref.width, ref.height));
  const auto& cs = spectral::colorSpace(o.colorSpace);
  const Imath::V3d white = cs.toXyz({1.0, 1.0, 1.0});
  const double s = std::exp2(o.exposure);

  ImageComparison c;
  c.width = test.width;
  c.height = test.height;
  c.colorSpace = cs.name;
  c.exposure = o.exposure;
  c.whiteName = cs.whiteName;
  const size_t n = test.pixelCount();
  c.pixels = n;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.deltaEMap.assign(n, nan);
  c.absoluteMap.assign(n, nan);
  c.relativeMap.assign(n, nan);
  std::vector<float> ya(n, 0.0f), yb(n, 0.0f);

  double se = 0.0, rse = 0.0;
  for (size_t p = 0; p < n; ++p) {
    double a[3], b[3];
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      a[k] = test.rgb[p * 3 + k] * s;
      b[k] = ref.rgb[p * 3 + k] * s;
      finite = finite && std::isfinite(a[k]) && std::isfinite(b[k]);
    }
    if (!finite) {
      ++c.nonFinitePixels;
      continue;
    }
    double sumAbs = 0.0, sumMag = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double d = a[k] - b[k];
      se += d * d;
      rse += d * d / (b[k] * b[k] + o.relMseEpsilon);
      sumAbs += std::abs(d);
      sumMag += 0.5 * (std::abs(a[k]) + std::abs(b[k]));
    }
    c.absoluteMap[p] = static_cast<float>(sumAbs / 3.0);
    c.relativeMap[p] = static_cast<float>(sumAbs / std::max(o.relativeEpsilon, sumMag));
    const Imath::V3d xa = cs.toXyz({a[0], a[1], a[2]}), xb = cs.toXyz({b[0], b[1], b[2]});
    c.deltaEMap[p] = static_cast<float>(deltaE2000(xyzToLabRelative(xb, white), xyzToLabRelative(xa, white)));
    ya[p] = static_cast<float>(xa.y);
    yb[p] = static_cast<float>(xb.y);
  }
  const double finiteValues = 3.0 * static_cast<double>(n - c.nonFinitePixels);
  if (finiteValues > 0) {
    c.mse = se / finiteValues;
    c.relMse = rse / finiteValues;
    c.psnr = c.mse == 0.0 ? std::numeric_limits<double>::infinity()
                          : 10.0 * std::log10(o.psnrPeak * o.psnrPeak / c.mse);
  } else {
    c.mse = c.relMse = c.psnr = std::numeric_limits<double>::quiet_NaN();
  }
  c.ssim = meanSsim(ya, yb, c.width, c.height, 1.0);
  c.deltaE = errorStats(c.deltaEMap, o.thresholdDeltaE, o.histogramBins);
  c.absolute = errorStats(c.absoluteMap, o.thresholdAbsolute, o.histogramBins);
  c.relative = errorStats(c.relativeMap, o.thresholdRelative, o.histogramBins);
  return c;
}

Verdict judge(const ImageComparison& c, const Agreement& a) {
  Verdict v;
  auto check = [&](const char* what, double value, const std::optional<double>& limit, bool atMost,
                   const char* unit = "") {
    if (!limit) return;
    const bool ok = std::isfinite(value) ? (atMost ? value <= *limit : value >= *limit)
                                         : (!atMost && value > 0);  // +∞ PSNR meets any minimum
    const std::string text =
        fmt::format("{} = {:.4g}{} (needs {} {:g}{})", what, value, unit, atMost ? "≤" : "≥", *limit, unit);
    v.checks.push_back(text + (ok ? " ✓" : " ✗"));
    if (!ok) {
      v.pass = false;
      v.failures.push_back(text);
    }
  };
  check("mean ΔE00", c.deltaE.mean, a.maxMeanDeltaE, true);
  check("p99 ΔE00", c.deltaE.p99, a.maxP99DeltaE, true);
  check("max ΔE00", c.deltaE.max, a.maxMaxDeltaE, true);
  check(fmt::format("fraction of pixels with ΔE00 > {:g}", c.deltaE.threshold).c_str(), c.deltaE.fractionOver,
        a.maxFractionOver, true);
  check("SSIM", c.ssim, a.minSsim, false);
  check("PSNR", c.psnr, a.minPsnr, false, " dB");
  if (a.any() && c.nonFinitePixels > 0) {
    v.pass = false;
    const std::string text = fmt::format("{} pixel(s) are NaN or infinite", c.nonFinitePixels);
    v.checks.push_back(text + " ✗");
    v.failures.push_back(text);
  }
  return v;
}

std::string comparisonJson(const ImageComparison& c, const Agreement& a, const Verdict& v) {
  nlohmann::json j;
  j["width"] = c.width;
  j["height"] = c.height;
  j["color_space"] = c.colorSpace;
  j["white"] = c.whiteName;
  j["exposure"] = c.exposure;
  j["pixels"] = c.pixels;
  j["non_finite_pixels"] = c.nonFinitePixels;
  j["mse"] = number(c.mse);
  j["rel_mse"] = number(c.relMse);
  j["psnr_db"] = number(c.psnr);
  j["psnr_infinite"] = std::isinf(c.psnr);
  j["ssim"] = number(c.ssim);
  j["delta_e2000"] = statsJson(c.deltaE);
  j["absolute"] = statsJson(c.absolute);
  j["relative"] = statsJson(c.relative);
  nlohmann::json ag = nlohmann::json::object();
  auto put = [&](const char* k, const std::optional<double>& x) {
    if (x) ag[k] = *x;
  };
  put("max_mean_delta_e", a.maxMeanDeltaE);
  put("max_p99_delta_e", a.maxP99DeltaE);
  put("max_max_delta_e", a.maxMaxDeltaE);
  put("max_fraction_over", a.maxFractionOver);
  put("min_ssim", a.minSsim);
  put("min_psnr_db", a.minPsnr);
  if (!a.reason.empty()) ag["reason"] = a.reason;
  j["agreement"] = ag;
  j["verdict"] = {{"pass", v.pass}, {"checks", v.checks}, {"failures", v.failures}};
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace spectral::compare
