#include "render_frame.h"

#include <fmt/format.h>

#include <initializer_list>
#include <stdexcept>
#include <string_view>

namespace spectral {

RenderedFrame renderFrame(const Scene& scene, const RenderOptions& options) {
  if (scene.render.algorithm == GlobalAlgorithm::Radiosity)
    throw std::invalid_argument(fmt::format(
        "{}: render.algorithm \"radiosity\" is solved and drawn by spectral/radiosity/radiosity_frame.h (`spectral render` and "
        "`spectral radiosity` use it), not by this front",
        scene.path.empty() ? "scene" : scene.path));
  if (isRasterAlgorithm(scene.render.algorithm)) {
    RasterRenderer r(scene, options);
    return finishedFrame(r, r.render());
  }
  Renderer r(scene, options);
  return finishedFrame(r, r.render());
}

RenderedFrame finishedFrame(const Renderer& r, Film film) {
  FrameStats st;
  st.seconds = r.stats().seconds;
  st.threads = r.stats().threads;
  st.rays = r.stats().rays;
  std::shared_ptr<const PixelErrorFilm> errors;
  if (film.options().moments) errors = std::make_shared<PixelErrorFilm>(film);
  return {std::move(film), st, std::move(errors)};
}

RenderedFrame finishedFrame(const RasterRenderer& r, Film film) {
  FrameStats st;
  st.seconds = r.stats().seconds;
  st.threads = r.stats().threads;
  st.rays = r.stats().rays;
  st.raster = r.stats().raster;
  return {std::move(film), st, nullptr};
}

std::string renderPathName(const Scene& scene) {
  const GlobalAlgorithm a = scene.render.algorithm;
  if (a == GlobalAlgorithm::Radiosity)
    return scene.render.radiosity.display == RadiosityDisplay::Gather
               ? "radiosity (finite elements, drawn by the ray-traced final gather)"
               : "radiosity (finite elements, Gouraud display on the scan-line rasteriser)";
  if (!isRasterAlgorithm(a)) return fmt::format("ray tracer ({})", globalAlgorithmName(a));
  return fmt::format("scan-line rasteriser ({}, {} interpolation)", globalAlgorithmName(a),
                     scene.render.raster.interpolation == RasterInterpolation::Screen ? "screen-linear" : "perspective-correct");
}

std::vector<std::string> describeRasterPath(const Scene& scene) {
  std::vector<std::string> lines;
  if (!isRasterAlgorithm(scene.render.algorithm)) return lines;
  const TessellationOptions& t = scene.render.raster.tessellation;
  lines.push_back(fmt::format("raster path: {}", renderPathName(scene)));
  const RasterMesh mesh = tessellate(scene, t);
  std::vector<size_t> perShape(scene.shapes.size(), 0);
  for (int s : mesh.triangleShape) ++perShape[static_cast<size_t>(s)];
  static const char* const kWeights[] = {"angle", "area", "face"};
  lines.push_back(fmt::format("tessellation: {} triangles (sphere {} segments, plane {} cells, quad {} cells, normals {})",
                              mesh.triangles.size(), t.sphere, t.plane, t.quad, kWeights[static_cast<int>(t.normals)]));
  for (size_t i = 0; i < scene.shapes.size(); ++i)
    lines.push_back(fmt::format("  {}: {} triangles", scene.shapes[i].name, perShape[i]));
  lines.push_back("shadows: none (the raster path lights every point by every light; shadows only on the ray-traced path)");
  return lines;
}

void adaptAnalysisToRenderPath(const Scene& scene, SceneAnalysis& a) {
  if (scene.render.algorithm == GlobalAlgorithm::Radiosity) {  // FORMAT.md, "Physical units"
    std::erase_if(a.uses, [](const std::string& l) { return l.starts_with("algorithm:"); });
    std::erase_if(a.skips, [](const std::string& l) {
      return l.starts_with("shadow rays") || l.starts_with("secondary rays") || l.starts_with("wavelengths:");
    });
    a.uses.push_back("algorithm: radiosity (physical units: k_d is the diffuse reflectance ρ ≤ 1, emission is radiance, "
                     "an area light of exitance M emits M/π; Lambertian transport L = ρ·E/π)");
    a.uses.push_back("radiosity: 32 wavelength bins over 360–830 nm; point, spot, directional and goniometric lights give their "
                     "first bounce (direct irradiance with shadow rays)");
    a.skips.push_back("radiosity: only the diffuse part of each material (k_s, transmission and the local model ignored)");
    a.skips.push_back("radiosity: ambient lights ignored (not a physical source)");
    return;
  }
  if (!isRasterAlgorithm(scene.render.algorithm)) return;
  const auto drop = [](std::vector<std::string>& lines, std::initializer_list<std::string_view> prefixes) {
    std::erase_if(lines, [&](const std::string& l) {
      for (std::string_view p : prefixes)
        if (l.starts_with(p)) return true;
      return false;
    });
  };
  drop(a.uses, {"shadow rays", "algorithm:"});
  drop(a.skips, {"shadow rays", "secondary rays", "wavelengths:"});
  for (const std::string& l : describeRasterPath(scene)) a.uses.push_back(l);
  a.skips.push_back("shadow rays: all (the raster path has no shadows)");
  a.skips.push_back(fmt::format("wavelengths: none skipped (the raster path shades all {} of every pass)", scene.render.wavelengths));
}

}  // namespace spectral
