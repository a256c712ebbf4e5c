#include "spectrum_json.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <stdexcept>

#include "../color/colorimetry.h"
#include "../color/rgb_colorspace.h"
#include "../color/spectrum_csv.h"
#include "../core/input_file.h"
#include "json_locator.h"
#include "json_reader.h"
#include "suggest.h"

namespace spectral {

namespace {

// The keys that choose a spectrum form, in the order messages list them.
const std::vector<std::string> kFormKeys{"illuminant", "blackbody", "daylight", "rgb", "samples", "file", "spectrum"};

std::string expectedSpectrum() {
  return "expected a number or an object with one of: illuminant, blackbody, rgb, samples, file "
         "(or daylight, spectrum), or the name of an entry in \"spectra\"";
}

const char* liftName(RgbSpectrumKind k) {
  switch (k) {
    case RgbSpectrumKind::Reflectance: return "reflectance";
    case RgbSpectrumKind::Unbounded: return "unbounded";
    case RgbSpectrumKind::Illuminant: return "illuminant";
  }
  return "?";
}

// Rebuilds a table spectrum so that it is zero outside its wavelength range.
Spectrum zeroOutside(const Spectrum& s) {
  const SpectrumTable* t = s.tableData();
  if (!t) return s;
  return Spectrum::table(t->lambda, t->value, true).scaled(s.scale());
}

}  // namespace

SpectrumParser::SpectrumParser(std::string baseDir, const nlohmann::ordered_json* spectra, std::string spectraPointer)
    : baseDir_(std::move(baseDir)), spectra_(spectra), spectraPointer_(std::move(spectraPointer)) {
  if (spectra_ && !spectra_->is_object())
    failAt(spectraPointer_, fmt::format("expected an object of named spectra, found {}", describeJson(*spectra_)));
}

std::vector<std::string> SpectrumParser::names() const {
  std::vector<std::string> n;
  if (spectra_)
    for (const auto& [k, v] : spectra_->items()) n.push_back(k);
  return n;
}

Spectrum SpectrumParser::parse(const nlohmann::ordered_json& j, const std::string& pointer, RgbSpectrumKind kind) {
  if (j.is_number()) {
    const float v = readFloat(j, pointer);
    if (v < 0.0f) failAt(pointer, fmt::format("expected a non-negative spectrum value, found {}", j.dump()));
    return Spectrum::constant(v);
  }
  if (j.is_string()) return named(j.get<std::string>(), pointer, kind);
  if (j.is_object()) return parseObject(j, pointer, kind);
  failAt(pointer, fmt::format("{}; found {}", expectedSpectrum(), describeJson(j)));
}

Spectrum SpectrumParser::named(const std::string& name, const std::string& pointer, RgbSpectrumKind kind) {
  const auto key = std::make_pair(name, static_cast<int>(kind));
  if (const auto it = cache_.find(key); it != cache_.end()) return it->second;
  if (!spectra_ || !spectra_->contains(name)) {
    std::string msg = fmt::format("unknown spectrum '{}'", name);
    const std::string hint = didYouMean(name, names());
    if (!hint.empty()) {
      msg += hint;
    } else {
      // A bare illuminant name is a common slip: say how to write it.
      bool isIlluminant = false;
      try {
        (void)illuminant(name);
        isIlluminant = true;
      } catch (const std::exception&) {
      }
      msg += isIlluminant ? fmt::format("; for the CIE illuminant write {{\"illuminant\": \"{}\"}}", name)
                          : fmt::format("; a string names an entry in \"spectra\" ({})",
                                        names().empty() ? "there are none" : "defined: " + fmt::format("{}", fmt::join(names(), ", ")));
    }
    failAt(pointer, msg);
  }
  if (std::find(resolving_.begin(), resolving_.end(), name) != resolving_.end()) {
    std::string chain;
    for (const auto& n : resolving_) chain += n + " → ";
    failAt(pointer, fmt::format("spectrum '{}' refers to itself ({}{})", name, chain, name));
  }
  if (resolving_.size() >= kMaxSpectrumReferenceDepth)
    failAt(pointer, fmt::format("spectrum '{}' is reached through a chain of more than {} named spectra ({} → … → {}); "
                                "a chain of references may be at most {} long",
                                name, kMaxSpectrumReferenceDepth, resolving_.front(), name, kMaxSpectrumReferenceDepth));
  resolving_.push_back(name);
  Spectrum s;
  try {
    s = parse(spectra_->at(name), jsonPointerAppend(spectraPointer_, name), kind);
  } catch (const JsonPathError& e) {
    resolving_.pop_back();
    // The entry may be fine for another use (an rgb above 1 on a light): say which use failed.
    if (e.message().find("(as used at ") != std::string::npos) throw;
    throw JsonPathError(e.pointer(), fmt::format("{} (as used at {})", e.message(), pointer), e.atKey());
  } catch (...) {
    resolving_.pop_back();
    throw;
  }
  resolving_.pop_back();
  cache_[key] = s;
  firstUse_.emplace(name, s);
  return s;
}

std::map<std::string, Spectrum> SpectrumParser::allNamed() {
  for (const auto& n : names())
    if (!firstUse_.count(n)) (void)named(n, jsonPointerAppend(spectraPointer_, n), RgbSpectrumKind::Unbounded);
  return firstUse_;
}

Spectrum SpectrumParser::parseObject(const nlohmann::ordered_json& j, const std::string& pointer, RgbSpectrumKind kind) {
  // Which form is it?
  std::vector<std::string> present;
  for (const auto& k : kFormKeys)
    if (j.contains(k)) present.push_back(k);
  if (present.empty()) {
    // A misspelt form key gets its suggestion at the key itself.
    for (const auto& [k, v] : j.items()) {
      if (k == "scale") continue;
      const std::string hint = didYouMean(k, kFormKeys);
      if (!hint.empty()) failAt(jsonPointerAppend(pointer, k), fmt::format("unknown key '{}' in a spectrum{}", k, hint), true);
    }
    failAt(pointer, fmt::format("{}; found an object without any of these keys", expectedSpectrum()));
  }
  if (present.size() > 1)
    failAt(jsonPointerAppend(pointer, present[1]),
           fmt::format("a spectrum takes exactly one of: illuminant, blackbody, daylight, rgb, samples, file, spectrum; "
                       "this one has both '{}' and '{}'", present[0], present[1]),
           true);
  const std::string form = present[0];
  std::vector<std::string> allowed{form, "scale"};
  const bool absoluteForm = form == "illuminant" || form == "daylight" || form == "blackbody";
  if (absoluteForm) allowed.push_back("normalize");
  if (form == "rgb") allowed.insert(allowed.end(), {"space", "lift"});
  if (form == "file") allowed.insert(allowed.end(), {"column", "outside"});
  if (form == "samples") allowed.push_back("outside");
  const ObjectReader r(j, pointer, fmt::format("a {} spectrum", form), allowed);
  const std::string vp = r.path(form);
  const nlohmann::ordered_json& v = r.require(form);

  Spectrum s;
  try {
    if (form == "illuminant") {
      const std::string name = readString(v, vp);
      try {
        s = illuminant(name);
      } catch (const std::invalid_argument& e) {
        failAt(vp, fmt::format("unknown illuminant '{}'{}; known: {}, D<CCT> such as D6500, daylight:<CCT>", name,
                               didYouMean(name, illuminantNames()), fmt::join(illuminantNames(), ", ")));
      }
    } else if (form == "blackbody") {
      const float t = readPositive(v, vp);
      s = Spectrum::blackbody(t);
    } else if (form == "daylight") {
      const float t = readFloat(v, vp);
      // The CIE daylight locus (CIE 015:2018 §4.1.2) is defined from 4000 K to 25000 K.
      if (!(t >= 4000.0f && t <= 25000.0f))
        failAt(vp, fmt::format("expected a correlated colour temperature from 4000 to 25000 K, found {}", v.dump()));
      s = daylight(t);
    } else if (form == "rgb") {
      RgbSpectrumKind lift = kind;
      if (const auto* l = r.find("lift"))
        lift = static_cast<RgbSpectrumKind>(readChoice(*l, r.path("lift"), {"reflectance", "unbounded", "illuminant"}));
      std::string space = "lin_rec709";
      if (const auto* sp = r.find("space")) {
        space = readString(*sp, r.path("space"));
        if (!findColorSpace(space))
          failAt(r.path("space"), fmt::format("unknown colour space '{}'{}; known: {}", space,
                                              didYouMean(space, colorSpaceNames()), fmt::join(colorSpaceNames(), ", ")));
      }
      const RgbColorSpace& cs = colorSpace(space);
      if (!hasRgbToSpectrumTable(cs))
        failAt(r.path("space"), fmt::format("colour space '{}' has no RGB-to-spectrum table (use lin_rec709 or acescg)", space));
      readArray(v, vp, 3);
      Imath::V3d rgb;
      for (size_t i = 0; i < 3; ++i) {
        const std::string ip = jsonPointerAppend(vp, i);
        rgb[static_cast<int>(i)] = readFloat(v[i], ip);
        if (rgb[static_cast<int>(i)] < 0.0)
          failAt(ip, fmt::format("expected a non-negative colour component, found {}", v[i].dump()));
        if (lift == RgbSpectrumKind::Reflectance && rgb[static_cast<int>(i)] > 1.0)
          failAt(ip, fmt::format("a reflectance colour (the {} lift) needs components in [0, 1], found {}; "
                                 "add \"lift\": \"unbounded\" for a brighter colour",
                                 liftName(lift), v[i].dump()));
      }
      s = rgbToSpectrum(rgb, lift, cs);
    } else if (form == "samples") {
      if (!v.is_array() || v.empty())
        failAt(vp, fmt::format("expected an array of [wavelength_nm, value] pairs, found {}", describeJson(v)));
      std::vector<float> lambda, value;
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string ip = jsonPointerAppend(vp, i);
        if (!v[i].is_array() || v[i].size() != 2)
          failAt(ip, fmt::format("expected a pair [wavelength_nm, value], found {}", describeJson(v[i])));
        const float l = readPositive(v[i][0], jsonPointerAppend(ip, size_t{0}));
        const float x = readNonNegative(v[i][1], jsonPointerAppend(ip, size_t{1}));
        if (!lambda.empty() && !(l > lambda.back()))
          failAt(jsonPointerAppend(ip, size_t{0}),
                 fmt::format("wavelengths must increase strictly: {} nm follows {} nm", v[i][0].dump(), lambda.back()));
        lambda.push_back(l);
        value.push_back(x);
      }
      s = Spectrum::table(std::move(lambda), std::move(value));
    } else if (form == "file") {
      const std::string rel = readString(v, vp);
      const std::filesystem::path p = std::filesystem::path(baseDir_) / rel;
      try {
        checkInputFile(p.string());
      } catch (const InputFileError& e) {
        failAt(vp, fmt::format("cannot read spectrum file '{}' (resolved to '{}'): {}", rel, p.string(), e.what()));
      }
      if (const auto* c = r.find("column")) {
        if (c->is_string())
          s = readSpectrumCsvColumn(p.string(), c->get<std::string>());
        else
          s = readSpectrumCsv(p.string(), static_cast<int>(readInteger(*c, r.path("column"), 1, 1000000)));
      } else {
        s = readSpectrumCsv(p.string());
      }
    } else {  // "spectrum": a reference by name, so that it can take a scale
      s = named(readString(v, vp), vp, kind);
    }
  } catch (const JsonPathError&) {
    throw;
  } catch (const std::exception& e) {
    failAt(vp, e.what());
  }

  // Illuminant tables (100 at 560 nm) and Planck's radiance have scales of their own; in the
  // scene they are brought to luminance Y = 1 in the film's units (a constant 1 has Y = 1, and so
  // has {"rgb": [1, 1, 1]} on a light), so that "scale" alone says how bright a light is.
  if (absoluteForm) {
    bool normalize = true;
    if (const auto* n = r.find("normalize")) normalize = readBool(*n, r.path("normalize"));
    if (normalize) {
      const double y = emissionToXyz(s, Observer::CIE1931_2deg).y;
      if (!(y > 0.0) || !std::isfinite(y))
        failAt(vp, fmt::format("this {} spectrum has no luminance to normalise to 1 (Y = {}); add \"normalize\": false "
                               "to keep its own values",
                               form, y));
      s = s.scaled(static_cast<float>(1.0 / y));
    }
  }
  if (const auto* o = r.find("outside"))
    if (readChoice(*o, r.path("outside"), {"hold", "zero"}) == 1) s = zeroOutside(s);
  if (const auto* sc = r.find("scale")) s = s.scaled(readNonNegative(*sc, r.path("scale")));
  return s;
}

}  // namespace spectral
