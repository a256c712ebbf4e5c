// k_a / k_d values that vary over a surface (FORMAT.md, "Textures"):
//   {"texture": "wood.png", "scale": 2 | [su, sv], "filter": "bilinear" | "nearest",
//    "color_space": "lin_rec709"}
//   {"checker": [A, B], "scale": 8 | [su, sv]}      (A, B: spectra)
// Image texels are lifted to reflectance spectra once, here (texels with the same RGB share one
// lift); values above 1 are clamped to 1 (a reflectance), decoded sRGB files are made linear first.
#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <unordered_map>

#include "../color/rgb_colorspace.h"
#include "../color/rgb_to_spectrum.h"
#include "../io/texture_image.h"
#include "json_locator.h"
#include "part_parsers.h"
#include "suggest.h"

namespace spectral {

namespace {

void readScale(const ObjectReader& r, SurfaceTexture& t) {
  const Json* v = r.find("scale");
  if (!v) return;
  const std::string p = r.path("scale");
  if (v->is_array()) {
    readArray(*v, p, 2);
    t.scaleU = readPositive((*v)[0], jsonPointerAppend(p, size_t{0}));
    t.scaleV = readPositive((*v)[1], jsonPointerAppend(p, size_t{1}));
  } else {
    t.scaleU = t.scaleV = readPositive(*v, p);
  }
}

// The mean of two spectra, tabulated at every nanometre (or a constant).
Spectrum meanOf(const Spectrum& a, const Spectrum& b) {
  if (a.isConstant() && b.isConstant()) return Spectrum::constant(0.5f * (a.constantValue() + b.constantValue()));
  std::vector<float> l, v;
  for (float x = kLambdaMin; x <= kLambdaMax + 0.5f; x += 1.0f) {
    l.push_back(x);
    v.push_back(0.5f * (a(x) + b(x)));
  }
  return Spectrum::table(l, v);
}

struct RgbKey {
  float r, g, b;
  bool operator==(const RgbKey& o) const { return r == o.r && g == o.g && b == o.b; }
};
struct RgbKeyHash {
  size_t operator()(const RgbKey& k) const {
    std::uint32_t u[3];
    std::memcpy(u, &k, sizeof u);
    return (static_cast<size_t>(u[0]) * 73856093u) ^ (static_cast<size_t>(u[1]) * 19349663u) ^
           (static_cast<size_t>(u[2]) * 83492791u);
  }
};

}  // namespace

void parseTexturedCoefficient(const Json& j, const std::string& pointer, PartContext& ctx, Spectrum& value,
                              std::shared_ptr<const SurfaceTexture>& texture) {
  texture.reset();
  if (j.is_object() && j.contains("texture")) {
    const ObjectReader r(j, pointer, "an image texture", {"texture", "scale", "filter", "color_space"});
    auto t = std::make_shared<SurfaceTexture>();
    t->kind = SurfaceTexture::Kind::Image;
    readScale(r, *t);
    if (const auto* f = r.find("filter"))
      t->filter = readChoice(*f, r.path("filter"), {"bilinear", "nearest"}) == 0 ? SurfaceTexture::Filter::Bilinear
                                                                                : SurfaceTexture::Filter::Nearest;
    t->colorSpace = "lin_rec709";
    if (const auto* c = r.find("color_space")) {
      t->colorSpace = readString(*c, r.path("color_space"));
      if (!findColorSpace(t->colorSpace))
        failAt(r.path("color_space"), fmt::format("unknown colour space '{}'{}; known: {}", t->colorSpace,
                                                  didYouMean(t->colorSpace, colorSpaceNames()), fmt::join(colorSpaceNames(), ", ")));
    }
    const RgbColorSpace& cs = colorSpace(t->colorSpace);
    if (!hasRgbToSpectrumTable(cs))
      failAt(r.has("color_space") ? r.path("color_space") : pointer,
             fmt::format("colour space '{}' has no RGB-to-spectrum table", t->colorSpace));
    const std::string rel = readString(r.require("texture"), r.path("texture"));
    const std::filesystem::path fp = std::filesystem::path(ctx.baseDir) / rel;
    t->path = fp.string();
    RgbImage img;
    try {
      img = readRgbImage(t->path);
    } catch (const std::exception& e) {
      failAt(r.path("texture"), e.what());
    }
    t->width = img.width;
    t->height = img.height;
    t->texels.resize(static_cast<size_t>(img.width) * img.height);
    std::unordered_map<RgbKey, SigmoidPolynomial, RgbKeyHash> cache;
    Imath::V3d sum(0.0);
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const float* p = img.pixel(x, y);
        RgbKey k{p[0], p[1], p[2]};
        for (float* c : {&k.r, &k.g, &k.b}) *c = std::isfinite(*c) ? std::fmin(std::fmax(*c, 0.0f), 1.0f) : 0.0f;
        auto it = cache.find(k);
        if (it == cache.end()) it = cache.emplace(k, rgbToPolynomial(Imath::V3d(k.r, k.g, k.b), cs)).first;
        t->texels[static_cast<size_t>(y) * img.width + x] = it->second;
        sum += Imath::V3d(k.r, k.g, k.b);
      }
    const Imath::V3d mean = sum / static_cast<double>(std::max<size_t>(t->texels.size(), 1));
    value = rgbToSpectrum(mean, RgbSpectrumKind::Reflectance, cs);
    texture = std::move(t);
    return;
  }
  if (j.is_object() && j.contains("checker")) {
    const ObjectReader r(j, pointer, "a checker", {"checker", "scale"});
    auto t = std::make_shared<SurfaceTexture>();
    t->kind = SurfaceTexture::Kind::Checker;
    readScale(r, *t);
    const std::string cp = r.path("checker");
    const Json& c = r.require("checker");
    if (!c.is_array() || c.size() != 2)
      failAt(cp, fmt::format("expected the checker's two spectra [A, B], found {}", describeJson(c)));
    t->a = ctx.spectra.parse(c[0], jsonPointerAppend(cp, size_t{0}), RgbSpectrumKind::Reflectance);
    t->b = ctx.spectra.parse(c[1], jsonPointerAppend(cp, size_t{1}), RgbSpectrumKind::Reflectance);
    value = meanOf(t->a, t->b);
    texture = std::move(t);
    return;
  }
  value = ctx.spectra.parse(j, pointer, RgbSpectrumKind::Reflectance);
}

}  // namespace spectral
