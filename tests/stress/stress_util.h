// The stress suite's scene builder and checks. Scenes are written as JSON text and loaded with the
// scene loader (spectral/scene/scene_loader.h), so the tests see the renderer exactly as a scene
// file does, whatever the in-memory structs look like. Every render is small (16 × 12 pixels, a
// few samples) so that the whole suite runs in seconds.
#pragma once
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "spectral/io/color_pipeline.h"
#include "spectral/io/exr_output.h"
#include "spectral/io/film.h"
#include "spectral/io/spectral_exr.h"
#include "spectral/render/renderer.h"
#include "spectral/scene/scene_loader.h"

namespace stress {

inline const std::vector<std::string> kAlgorithms = {"local", "whitted", "hall"};

// Every local model, `blinn` once per facet distribution. `extra` is spliced into each material
// (e.g. "\"ior\": 12, \"kt\": 0.5"); blinn needs an ior, so it gets "ior": 1.5 unless extra has one.
struct ModelCase {
  std::string name;
  std::string json;  // a material object
};
inline std::vector<ModelCase> everyModel(const std::string& extra = "", const std::string& m = "40",
                                         const std::string& roughness = "0.3") {
  const std::string tail = extra.empty() ? "" : ", " + extra;
  const std::string blinnIor = extra.find("\"ior\"") == std::string::npos && extra.find("\"n\"") == std::string::npos
                                   ? ", \"ior\": 1.5"
                                   : "";
  auto blinn = [&](const std::string& d) {
    return ModelCase{"blinn-" + d, "{\"model\": \"blinn\", \"ka\": 0.2, \"kd\": 0.5, \"ks\": 0.5, \"distribution\": \"" +
                                       d + "\", \"roughness\": " + roughness + blinnIor + tail + "}"};
  };
  return {
      {"lambert", "{\"model\": \"lambert\", \"ka\": 0.2, \"kd\": 0.8" + tail + "}"},
      {"phong", "{\"model\": \"phong\", \"ka\": 0.2, \"kd\": 0.5, \"ks\": 0.5, \"m\": " + m + tail + "}"},
      {"blinn-phong", "{\"model\": \"blinn-phong\", \"ka\": 0.2, \"kd\": 0.5, \"ks\": 0.5, \"m\": " + m + tail + "}"},
      blinn("gaussian"),
      blinn("beckmann"),
      blinn("trowbridge-reitz"),
      {"opengl", "{\"model\": \"opengl\", \"ka\": 0.2, \"kd\": 0.5, \"ks\": 0.5, \"m\": " + m + tail + "}"},
  };
}

// "[x, y, z]" with every digit a double needs (1e-6 stays 1e-06, not 0.000000).
inline std::string vec(double x, double y, double z) { return fmt::format("[{}, {}, {}]", x, y, z); }

// One light of every type, around a unit-sized set (a sphere of radius 0.5 on the floor y = 0).
inline std::string everyLight(double s = 1.0) {
  auto v = [s](double x, double y, double z) { return vec(x * s, y * s, z * s); };
  return "[{\"type\": \"ambient\", \"Ea\": 0.1},"
         " {\"type\": \"point\", \"position\": " + v(0.8, 1.5, -1) + ", \"I\": 2},"
         " {\"type\": \"directional\", \"direction\": [0.3, -1, 0.2], \"I\": 1},"
         " {\"type\": \"spot\", \"position\": " + v(-0.8, 1.5, -1) + ", \"direction\": [0.3, -1, 0.4], \"I\": 3,"
         "  \"exponent\": 4, \"angle\": 40},"
         " {\"type\": \"goniometric\", \"position\": " + v(0, 2, -0.5) + ","
         "  \"table\": {\"vertical\": [0, 90, 180], \"horizontal\": [0], \"values\": [[2, 1, 0]]}},"
         " {\"type\": \"area\", \"corner\": " + v(-1, 2, -1) + ", \"edge1\": " + v(2, 0, 0) + ", \"edge2\": " +
         v(0, 0, 2) + ", \"M\": 2, \"samples\": 4}]";
}

// The default set: the material under test on a sphere and on the floor, seen from above-front.
struct SceneParts {
  std::string material;                  // the material object under test
  std::string lights = everyLight();     // a JSON array
  std::string objects;                   // a JSON array; empty: sphere + floor of `material`
  std::string camera = "{\"position\": [0, 1, -3], \"look_at\": [0, 0.4, 0], \"fov\": 50, \"resolution\": [16, 12]}";
  std::string algorithm = "local";
  std::string render;                    // extra keys of "render"
};
inline std::string sceneJson(const SceneParts& p) {
  const std::string objects =
      p.objects.empty() ? "[{\"type\": \"sphere\", \"center\": [0, 0.5, 0], \"radius\": 0.5, \"material\": \"m\"},"
                          " {\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": \"m\"}]"
                        : p.objects;
  return "{\"camera\": " + p.camera + ", \"materials\": {\"m\": " + p.material + "}, \"lights\": " + p.lights +
         ", \"objects\": " + objects + ", \"render\": {\"algorithm\": \"" + p.algorithm +
         "\", \"spp\": 2, \"wavelengths\": 8" + (p.render.empty() ? "" : ", " + p.render) + "}}";
}

inline constexpr int kBins = 8;

// reduce = false turns off the wavelength skip of spectrally separable scenes (skip_options.h), so
// that every scene gets the N-wavelength estimate with the same wavelengths per pixel and sample.
inline spectral::Film render(const spectral::Scene& scene, int spp = 2, bool reduce = true,
                             spectral::PixelSampling pixels = spectral::PixelSampling::Jitter) {
  spectral::RenderOptions o = spectral::RenderOptions::fromScene(scene.render);
  o.spp = spp;
  o.pixelSampling = pixels;
  o.skip.reduceWavelengths = reduce;
  o.threads = 2;
  o.progress = false;
  o.spectralBins = kBins;
  spectral::Renderer r(scene, o);
  return r.render();
}

// No NaN or ∞ and no negative value anywhere: the film's XYZ (a sum of radiance × the colour
// matching functions, which are ≥ 0, so negative only where some radiance was), its radiance bins,
// and the linear and spectral EXRs written from it and read back. (The linear EXR's RGB may be
// negative for colours outside the working gamut, so only its finiteness is asserted.)
inline void expectClean(const spectral::Film& film, const std::string& what) {
  int bad = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) {
      const Imath::V3d p = film.pixelXyz(x, y);
      for (double c : {p.x, p.y, p.z})
        if (!std::isfinite(c) || c < 0.0) {
          if (bad++ < 3) ADD_FAILURE() << what << ": pixel " << x << "," << y << " XYZ " << p.x << " " << p.y << " " << p.z;
        }
      for (int b = 0; b < film.options().spectralBins; ++b) {
        const double v = film.pixelBin(x, y, b);
        if (!std::isfinite(v) || v < 0.0) {
          if (bad++ < 3) ADD_FAILURE() << what << ": pixel " << x << "," << y << " bin " << b << " radiance " << v;
        }
      }
    }
  EXPECT_EQ(bad, 0) << what;
  static const spectral::ColorPipeline pipeline{spectral::ColorOptions{}};
  const auto dir = std::filesystem::path(SPECTRAL_BINARY_DIR) / "test-stress";
  std::filesystem::create_directories(dir);
  const std::string linear = (dir / "linear.exr").string(), spectralPath = (dir / "spectral.exr").string();
  spectral::writeLinearExr(linear, film, pipeline);
  const spectral::RgbExrImage rgb = spectral::readRgbExr(linear);
  int badExr = 0;
  for (float v : rgb.rgb.data) badExr += !std::isfinite(v);
  EXPECT_EQ(badExr, 0) << what << ": non-finite values in the linear EXR";
  spectral::writeSpectralExr(spectralPath, film, pipeline);
  const spectral::SpectralExrImage sp = spectral::readSpectralExr(spectralPath);
  int badSpectral = 0;
  for (float v : sp.spectral.data) badSpectral += !(std::isfinite(v) && v >= 0.0f);
  EXPECT_EQ(badSpectral, 0) << what << ": non-finite or negative radiance in the spectral EXR";
}

// Parses, renders and checks one scene.
inline spectral::Film renderClean(const std::string& json, const std::string& what, int spp = 2, bool reduce = true,
                                  spectral::PixelSampling pixels = spectral::PixelSampling::Jitter) {
  spectral::Film film{spectral::FilmOptions{1, 1}};
  try {
    const spectral::Scene scene = spectral::parseScene(json, what + ".json");
    film = render(scene, spp, reduce, pixels);
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << e.what();
    return film;
  }
  expectClean(film, what);
  return film;
}

// Hall's model needs an index of refraction (its Fresnel terms) wherever k_s or k_t is set; a
// material without one gets n = 1.5 for Hall.
inline std::string forAlgorithm(const std::string& material, const std::string& algorithm) {
  if (algorithm != "hall" || material.find("\"ior\"") != std::string::npos || material.find("\"n\"") != std::string::npos)
    return material;
  return material.substr(0, material.rfind('}')) + ", \"ior\": 1.5}";
}

// Every algorithm × every model of `models`, with the given lights and objects.
inline void sweep(const std::string& label, const std::vector<ModelCase>& models, SceneParts parts = {},
                  spectral::PixelSampling pixels = spectral::PixelSampling::Jitter) {
  for (const auto& alg : kAlgorithms)
    for (const auto& m : models) {
      parts.algorithm = alg;
      parts.material = forAlgorithm(m.json, alg);
      renderClean(sceneJson(parts), label + " / " + alg + " / " + m.name, 2, true, pixels);
    }
}

}  // namespace stress
