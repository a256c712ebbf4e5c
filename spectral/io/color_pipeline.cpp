#include "../core/text.h"
#include "color_pipeline.h"

#include <OpenColorIO/OpenColorIO.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace OCIO = OCIO_NAMESPACE;
namespace fs = std::filesystem;

namespace spectral {

namespace {

constexpr const char* kReferenceName = "CIE-XYZ-D65";
// The reference white: CIE D65 as x, y = 0.3127, 0.3290 (CIE 015:2018 Table 3, rounded as
// ITU-R BT.709 and the OCIO builtins use it).
constexpr Chromaticity kD65{0.3127, 0.3290};

std::string joinList(const std::vector<std::string>& v) {
  std::string r;
  for (const auto& s : v) r += (r.empty() ? "'" : ", '") + s + "'";
  return r;
}

std::string executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

}  // namespace

std::string shippedOcioConfigPath() {
  std::vector<fs::path> candidates;
  const std::string exeDir = executableDir();
  if (!exeDir.empty()) candidates.push_back(fs::path(exeDir) / ".." / "share" / "spectral" / "ocio" / "config.ocio");
#ifdef SPECTRAL_SOURCE_DIR
  candidates.push_back(fs::path(SPECTRAL_SOURCE_DIR) / "spectral" / "io" / "ocio" / "config.ocio");
#endif
  std::string tried;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return fs::weakly_canonical(c, ec).string();
    tried += (tried.empty() ? "" : ", ") + c.string();
  }
  throw std::runtime_error(fmt::format("cannot find the shipped OCIO config (looked for {}); pass --ocio or set $OCIO", tried));
}

std::string resolveOcioConfigPath(const std::string& explicitPath) {
  if (!explicitPath.empty()) return explicitPath;
  if (const char* env = std::getenv("OCIO"); env != nullptr && *env != '\0') return env;
  return shippedOcioConfigPath();
}

struct ColorPipeline::Impl {
  ColorOptions opt;
  std::string configPath, working, display, view, reference;
  OCIO::ConstConfigRcPtr config;
  bool viaAces = false;  // the reference is reached through aces_interchange
  Imath::M33d adapt;     // identity by default
  OCIO::ConstCPUProcessorRcPtr toWorking, toDisplay, referenceToWorking;

  // The transform taking XYZ D65 into the config's reference colour space `reference`.
  OCIO::GroupTransformRcPtr entry(bool withAdaptation) const {
    auto g = OCIO::GroupTransform::Create();
    if (withAdaptation) {
      auto m = OCIO::MatrixTransform::Create();
      double m44[16] = {0};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) m44[4 * r + c] = adapt[r][c];
      m44[15] = 1.0;
      m->setMatrix(m44);
      g->appendTransform(m);
    }
    if (viaAces) {
      auto b = OCIO::BuiltinTransform::Create();
      b->setStyle("UTILITY - ACES-AP0_to_CIE-XYZ-D65_BFD");
      b->setDirection(OCIO::TRANSFORM_DIR_INVERSE);
      g->appendTransform(b);
    }
    return g;
  }

  OCIO::ConstCPUProcessorRcPtr workingProcessor(bool withAdaptation) const {
    auto g = entry(withAdaptation);
    auto cst = OCIO::ColorSpaceTransform::Create();
    cst->setSrc(reference.c_str());
    cst->setDst(working.c_str());
    g->appendTransform(cst);
    return config->getProcessor(g)->getDefaultCPUProcessor();
  }

  OCIO::ConstCPUProcessorRcPtr displayProcessor() const {
    auto g = OCIO::GroupTransform::Create();
    if (opt.exposure != 0.0) {
      const double k = std::exp2(opt.exposure);
      const double m44[16] = {k, 0, 0, 0, 0, k, 0, 0, 0, 0, k, 0, 0, 0, 0, 1};
      auto m = OCIO::MatrixTransform::Create();
      m->setMatrix(m44);
      g->appendTransform(m);
    }
    g->appendTransform(entry(true));
    auto dvt = OCIO::DisplayViewTransform::Create();
    dvt->setSrc(reference.c_str());
    dvt->setDisplay(display.c_str());
    dvt->setView(view.c_str());
    g->appendTransform(dvt);
    return config->getProcessor(g)->getDefaultCPUProcessor();
  }

  void resolveNames() {
    const auto spaces = names(OCIO::SEARCH_REFERENCE_SPACE_ALL);
    // Working space: as given, or an id of rgb_colorspace.h mapped to its OCIO name.
    std::string ws = opt.workingSpace.empty() ? std::string("scene_linear") : opt.workingSpace;
    auto cs = config->getColorSpace(ws.c_str());
    if (!cs) {
      if (const RgbColorSpace* known = findColorSpaceOrAlias(ws)) cs = config->getColorSpace(known->ocioName.c_str());
    }
    if (!cs)
      throw std::invalid_argument(fmt::format("OCIO config '{}' has no colour space '{}' (known: {})", configPath, ws,
                                              joinList(names(OCIO::SEARCH_REFERENCE_SPACE_SCENE))));
    working = cs->getName();

    // Reference: where film XYZ D65 enters the config.
    if (!opt.referenceSpace.empty()) {
      auto r = config->getColorSpace(opt.referenceSpace.c_str());
      if (!r)
        throw std::invalid_argument(fmt::format("OCIO config '{}' has no colour space '{}' for the XYZ reference (known: {})",
                                                configPath, opt.referenceSpace, joinList(spaces)));
      reference = r->getName();
    } else if (auto r = config->getColorSpace(kReferenceName);
               r && r->getReferenceSpaceType() == OCIO::REFERENCE_SPACE_SCENE) {
      reference = r->getName();
    } else if (auto a = config->getColorSpace(OCIO::ROLE_INTERCHANGE_SCENE); a) {
      reference = a->getName();
      viaAces = true;
    } else {
      throw std::invalid_argument(fmt::format(
          "OCIO config '{}' has neither a scene-referred colour space '{}' nor the role '{}': name the colour space that "
          "holds CIE XYZ D65 (reference space option)",
          configPath, kReferenceName, OCIO::ROLE_INTERCHANGE_SCENE));
    }

    // Display and view.
    display = opt.display.empty() ? std::string(config->getDefaultDisplay()) : opt.display;
    bool found = false;
    for (const auto& d : displayList())
      if (d == display) found = true;
    if (!found)
      throw std::invalid_argument(
          fmt::format("OCIO config '{}' has no display '{}' (known: {})", configPath, display, joinList(displayList())));
    view = opt.view.empty() ? std::string(config->getDefaultView(display.c_str())) : opt.view;
    const auto views = viewList(display);
    if (std::find(views.begin(), views.end(), view) == views.end())
      throw std::invalid_argument(fmt::format("OCIO config '{}': display '{}' has no view '{}' (known: {})", configPath,
                                              display, view, joinList(views)));
  }

  void resolveAdaptation() {
    adapt.makeIdentity();
    const std::string w = lower(opt.sceneWhite);
    if (w.empty() || w == "none" || opt.adaptation == AdaptationMethod::None) return;
    if (w == "d65" && opt.observer == Observer::CIE1931_2deg) return;  // the reference white itself
    Spectrum s;
    try {
      s = illuminant(opt.sceneWhite);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("scene white: {}", e.what()));
    }
    adapt = adaptationMatrix(whiteXyz(s, opt.observer), xyYToXyz(kD65, 1.0), opt.adaptation);
  }

  std::vector<std::string> names(OCIO::SearchReferenceSpaceType t) const {
    std::vector<std::string> v;
    const int n = config->getNumColorSpaces(t, OCIO::COLORSPACE_ALL);
    for (int i = 0; i < n; ++i) v.emplace_back(config->getColorSpaceNameByIndex(t, OCIO::COLORSPACE_ALL, i));
    return v;
  }
  std::vector<std::string> displayList() const {
    std::vector<std::string> v;
    for (int i = 0; i < config->getNumDisplays(); ++i) v.emplace_back(config->getDisplay(i));
    return v;
  }
  std::vector<std::string> viewList(const std::string& d) const {
    std::vector<std::string> v;
    for (int i = 0; i < config->getNumViews(d.c_str()); ++i) v.emplace_back(config->getView(d.c_str(), i));
    return v;
  }
};

ColorPipeline::ColorPipeline(const ColorOptions& o) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.opt = o;
  m.configPath = resolveOcioConfigPath(o.ocioConfigPath);
  {
    std::error_code ec;
    if (!fs::is_regular_file(m.configPath, ec))
      throw std::runtime_error(fmt::format("cannot load OCIO config '{}': no such file", m.configPath));
  }
  try {
    m.config = OCIO::Config::CreateFromFile(m.configPath.c_str());
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error(fmt::format("cannot load OCIO config '{}': {}", m.configPath, e.what()));
  }
  if (!std::isfinite(o.exposure) || std::abs(o.exposure) > 64)
    throw std::invalid_argument(fmt::format("exposure must be a finite number of stops in [-64, 64], got {}", o.exposure));
  if (o.jpegQuality < 1 || o.jpegQuality > 100)
    throw std::invalid_argument(fmt::format("JPEG quality must be in 1..100, got {}", o.jpegQuality));
  m.resolveNames();
  m.resolveAdaptation();
  try {
    m.toWorking = m.workingProcessor(true);
    m.referenceToWorking = m.workingProcessor(false);
    m.toDisplay = m.displayProcessor();
  } catch (const OCIO::Exception& e) {
    throw std::runtime_error(fmt::format("OCIO config '{}': cannot build the processors to '{}' and '{}'/'{}': {}",
                                         m.configPath, m.working, m.display, m.view, e.what()));
  }
}

ColorPipeline::~ColorPipeline() = default;
ColorPipeline::ColorPipeline(ColorPipeline&&) noexcept = default;
ColorPipeline& ColorPipeline::operator=(ColorPipeline&&) noexcept = default;

const ColorOptions& ColorPipeline::options() const { return impl_->opt; }
const std::string& ColorPipeline::configPath() const { return impl_->configPath; }
const std::string& ColorPipeline::workingSpace() const { return impl_->working; }
const std::string& ColorPipeline::display() const { return impl_->display; }
const std::string& ColorPipeline::view() const { return impl_->view; }
const std::string& ColorPipeline::referenceSpace() const { return impl_->reference; }
const Imath::M33d& ColorPipeline::adaptation() const { return impl_->adapt; }

namespace {
void applyPacked(const OCIO::ConstCPUProcessorRcPtr& p, ImageBuffer& img, const char* what) {
  if (img.channels != 3)
    throw std::invalid_argument(fmt::format("{}: expected a 3-channel XYZ image, got {} channels", what, img.channels));
  if (img.pixelCount() == 0) return;
  OCIO::PackedImageDesc desc(img.data.data(), img.width, img.height, 3);
  p->apply(desc);
}
Imath::V3d applyOne(const OCIO::ConstCPUProcessorRcPtr& p, const Imath::V3d& v) {
  float px[3] = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
  p->applyRGB(px);
  return {px[0], px[1], px[2]};
}
}  // namespace

void ColorPipeline::toWorkingSpace(ImageBuffer& xyz) const { applyPacked(impl_->toWorking, xyz, "toWorkingSpace"); }
void ColorPipeline::toDisplay(ImageBuffer& xyz) const { applyPacked(impl_->toDisplay, xyz, "toDisplay"); }
Imath::V3d ColorPipeline::toWorkingSpace(const Imath::V3d& xyz) const { return applyOne(impl_->toWorking, xyz); }
Imath::V3d ColorPipeline::toDisplay(const Imath::V3d& xyz) const { return applyOne(impl_->toDisplay, xyz); }

namespace {
// Probes a processor as a 3×3 matrix; `linear` tells whether it also maps a test vector (with
// negative and > 1 components) and zero as that matrix does.
Imath::M33d probeMatrix(const OCIO::ConstCPUProcessorRcPtr& p, bool& linear) {
  Imath::M33d m;
  for (int c = 0; c < 3; ++c) {
    Imath::V3d e(0.0);
    e[c] = 1.0;
    const Imath::V3d col = applyOne(p, e);
    for (int r = 0; r < 3; ++r) m[r][c] = col[r];
  }
  const Imath::V3d t(0.31, -0.42, 2.7);
  const Imath::V3d got = applyOne(p, t), want = mul(m, t), zero = applyOne(p, Imath::V3d(0.0));
  // float32 processing: relative agreement to 1e-5 of the vector's size is linear.
  const double tol = 1e-5 * std::max(1.0, want.length());
  linear = (got - want).length() <= tol && zero.length() <= 1e-6;
  return m;
}
}  // namespace

bool ColorPipeline::workingSpaceIsLinear() const {
  bool linear = false;
  probeMatrix(impl_->referenceToWorking, linear);
  return linear;
}

Imath::M33d ColorPipeline::workingSpaceMatrix() const {
  bool linear = false;
  const Imath::M33d m = probeMatrix(impl_->referenceToWorking, linear);
  if (!linear)
    throw std::runtime_error(fmt::format("OCIO config '{}': colour space '{}' is not linear in XYZ", impl_->configPath,
                                         impl_->working));
  return m;
}

std::optional<Chromaticities> ColorPipeline::workingSpaceChromaticities() const {
  bool linear = false;
  const Imath::M33d m = probeMatrix(impl_->referenceToWorking, linear);
  if (!linear) return std::nullopt;  // an encoded space: the attribute would mislead
  if (const RgbColorSpace* cs = findColorSpaceOrAlias(impl_->working)) return Chromaticities{cs->r, cs->g, cs->b, cs->white};
  // Aliases of the config may carry one of our ids (the shipped config does).
  if (auto c = impl_->config->getColorSpace(impl_->working.c_str())) {
    for (size_t i = 0; i < c->getNumAliases(); ++i)
      if (const RgbColorSpace* cs = findColorSpaceOrAlias(c->getAlias(i))) return Chromaticities{cs->r, cs->g, cs->b, cs->white};
  }
  const Imath::M33d inv = m.inverse();
  auto xy = [&](const Imath::V3d& rgb) { return xyOf(mul(inv, rgb)); };
  return Chromaticities{xy({1, 0, 0}), xy({0, 1, 0}), xy({0, 0, 1}), xy({1, 1, 1})};
}

std::vector<std::string> ColorPipeline::colorSpaceNames() const { return impl_->names(OCIO::SEARCH_REFERENCE_SPACE_ALL); }
std::vector<std::string> ColorPipeline::displayNames() const { return impl_->displayList(); }
std::vector<std::string> ColorPipeline::viewNames(const std::string& display) const { return impl_->viewList(display); }

}  // namespace spectral
