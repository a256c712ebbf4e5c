#include "pov_materials.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "pov_sdl.h"
#include "spectral/models/fresnel.h"
#include "spectrum_rgb.h"

namespace spectral::compare {

// Normal-incidence Fresnel reflectance of the material's interface from air, as a spectrum.
spectral::Spectrum normalFresnelSpectrum(const spectral::Material& m) {
  std::vector<float> l, v;
  for (float x = spectral::kLambdaMin; x <= spectral::kLambdaMax; x += 5.0f) {
    l.push_back(x);
    const double n = m.ior.n(x), k = m.ior.k(x);
    v.push_back(m.ior.isConductor() ? spectral::fresnelConductor(1.0f, 1.0f, static_cast<float>(n), static_cast<float>(k))
                                    : spectral::fresnelDielectric(1.0f, 1.0f, static_cast<float>(n)));
  }
  return spectral::Spectrum::table(l, v);
}

// The Phong-exponent equivalent of a microfacet distribution near its peak: cos^e(α) ≈
// exp(−e·α²/2) against Beckmann and Gaussian exp(−α²/m²) (e = 2/m²) and Trowbridge–Reitz
// (c²/(cos²α·(c² − 1) + 1))² ≈ 1 − 2α²(1 − c²)/c² (e = 4(1 − c²)/c²).
double microfacetExponent(const spectral::BlinnModel& m) {
  const double r = std::max(1e-3f, m.roughness);
  switch (m.distribution) {
    case spectral::MicrofacetDistribution::Gaussian:
    case spectral::MicrofacetDistribution::Beckmann: return 2.0 / (r * r);
    case spectral::MicrofacetDistribution::TrowbridgeReitz: return std::max(1.0, 4.0 * (1.0 - r * r) / (r * r));
  }
  return 1.0;
}


using spectral::GlobalAlgorithm;
using spectral::TransparencyMode;
using spectral::Vec3;
using sdl::rgb;

namespace {

double luminance(const Imath::V3d& c, const spectral::RgbColorSpace& cs) { return cs.toXyz(c).y; }

// F(0) as RGB under the working white (and its luminance: the amount of a POV-Ray highlight).
Imath::V3d normalFresnelRgb(const spectral::Material& m, const spectral::RgbColorSpace& cs) {
  return reflectanceRgb(normalFresnelSpectrum(m), cs);
}

// Per-channel a / b, 0 where b is 0; `lost` is set when a > 0 there.
Imath::V3d ratio(const Imath::V3d& a, const Imath::V3d& b, bool& lost) {
  Imath::V3d r(0.0);
  for (int i = 0; i < 3; ++i) {
    if (b[i] > 0) r[i] = a[i] / b[i];
    else if (a[i] > 0) lost = true;
  }
  return r;
}

bool allZero(const Imath::V3d& c) { return c.x <= 0 && c.y <= 0 && c.z <= 0; }

struct Common {
  double transmit = 0.0;      // POV-Ray's pigment transmit
  double attenuation = 1.0;   // POV-Ray's opacity 1 − transmit, which scales ambient and diffuse
  // Whether that scaling is wanted ((1 − k_t)·I_1 of interpolated transparency) or undone by
  // the pigment (k_d/opacity: everything else).
  bool keepOpacity = false;
  std::string highlight;      // phong / specular part of the finish
  std::string reflection;     // reflection part of the finish
  Imath::V3d ka, emission;    // RGB
};

// POV-Ray: pigment·(ambient·ambient_light + emission + diffuse·Σ…)·opacity. The finish for a
// diffuse reflectance kd, with ambient and emission as ratios to the colour the pigment carries
// (`base`: k_d, or k_a / the emission where k_d is zero).
struct Finish {
  std::string sdl;
  Imath::V3d base;
};
Finish finishFor(const Imath::V3d& kd, const Common& c, const std::string& name, FidelityTable& fid) {
  Finish f{"", kd};
  double diffuse = 1.0;
  if (allZero(kd)) {
    diffuse = 0.0;
    f.base = !allZero(c.ka) ? c.ka : !allZero(c.emission) ? c.emission : Imath::V3d(0.0);
  }
  bool lost = false;
  const Imath::V3d ambient = ratio(c.ka, f.base, lost), emission = ratio(c.emission, f.base, lost);
  if (lost) fid.add(name + " ambient/emission", Fidelity::Approximate, "k_a or emission > 0 in a channel where k_d = 0");
  f.sdl = fmt::format("ambient {} emission {} diffuse {:.7g} brilliance 1", rgb(ambient), rgb(emission), diffuse) +
          c.highlight + c.reflection;
  return f;
}

// texture { pigment { rgbt } finish { … } } for a diffuse reflectance kd (the rest in c): the
// pigment carries k_d/opacity so that the products are k_d·… (or k_d, keeping (1 − k_t)·… for
// interpolated transparency).
std::string textureBlock(const Imath::V3d& kd, const Common& c, const std::string& name, FidelityTable& fid) {
  const Finish f = finishFor(kd, c, name, fid);
  const Imath::V3d pigment = c.keepOpacity ? f.base : f.base / c.attenuation;
  return fmt::format("texture {{\n    pigment {{ color {} }}\n    finish {{ {} }}\n  }}", sdl::rgbt(pigment, c.transmit),
                     f.sdl);
}

// The highlight of each local model at the first hit (local algorithm): one overload per
// alternative of spectral::LocalModel (the visit in localHighlight fails to compile when a
// model has none). Each returns the finish's highlight keywords and adds its fidelity row.
struct PovHighlightMapper {
  const spectral::Material& m;
  double ks;
  const spectral::RgbColorSpace& cs;
  const std::string& name;
  const spectral::Scene& scene;
  FidelityTable& fid;

  std::string operator()(const spectral::LambertModel&) const {
    fid.add(name + " model", Fidelity::Exact, "Lambert: diffuse only");
    return "";
  }
  std::string operator()(const spectral::PhongModel&) const {
    fid.add(name + " model", Fidelity::Exact, "Phong (L·R)^m: phong k_s, phong_size m");
    return fmt::format(" phong {:.7g} phong_size {:.7g}", ks, m.m);
  }
  std::string operator()(const spectral::BlinnPhongModel&) const {
    fid.add(name + " model", Fidelity::Exact, "Blinn-Phong (N·H)^m: specular k_s, roughness 1/m");
    return fmt::format(" specular {:.7g} roughness {:.7g}", ks, 1.0 / m.m);
  }
  std::string operator()(const spectral::BlinnModel& blinn) const {
    const double f0 = m.hasIor ? luminance(normalFresnelRgb(m, cs), cs) : 0.0;
    const double e = microfacetExponent(blinn);
    fid.add(name + " model", Fidelity::Approximate,
            fmt::format("Torrance–Sparrow D·G·F/(N·A) has no POV-Ray form: specular k_s·F(0) = {:.4g}, (N·H)^{:.4g} "
                        "fitted to D at its peak; G, the 1/(N·A) growth towards grazing angles and F(θ) are lost{}",
                        ks * f0, e,
                        m.ior.isConductor() ? "; a conductor's coloured F(0) becomes its luminance (POV-Ray "
                                              "highlights have one amount)"
                                            : ""));
    return fmt::format(" specular {:.7g} roughness {:.7g}", ks * f0, 1.0 / e);
  }
  std::string operator()(const spectral::OpenGLModel&) const {
    bool plain = true;
    for (const auto& l : scene.lights) {
      if (l.is<spectral::AmbientLight>()) continue;
      if (!l.opengl.ambient.isZero() || l.opengl.diffuse || l.opengl.specular) plain = false;
    }
    fid.add(name + " model", plain ? Fidelity::Exact : Fidelity::Approximate,
            plain ? "OpenGL fixed function with C_Ldiff = C_Lspek = I, C_Lamb = 0: ambient, Lambert and specular k_s "
                    "(N·H)^m (roughness 1/m), the spot factor and f(r) of the lights"
                  : "OpenGL per-light colours: POV-Ray lights have one colour (I used), no per-light ambient");
    return fmt::format(" specular {:.7g} roughness {:.7g}", ks, 1.0 / m.m);
  }
};

std::string localHighlight(const spectral::Material& m, double ks, const spectral::RgbColorSpace& cs, const std::string& name,
                           const spectral::Scene& scene, FidelityTable& fid) {
  return std::visit(PovHighlightMapper{m, ks, cs, name, scene, fid}, m.model);
}

}  // namespace

std::string povShadowTwinModifiers() {
  return "texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 } }\n  no_image\n  no_reflection\n";
}

bool povRefracts(const spectral::Material& m, GlobalAlgorithm algo) {
  const spectral::MaterialOptics& o = m.optics;
  return o.transmits() && o.transparency == TransparencyMode::None && spectral::isGlobalAlgorithm(algo);
}

PovLook povLook(const spectral::Material& m, const spectral::Shape& shape, const spectral::Scene& scene,
                const spectral::RgbColorSpace& cs, FidelityTable& fid, std::vector<PovImage>& images,
                int dispersionSamples) {
  const std::string name = "material '" + m.name + "'";
  const spectral::MaterialOptics& o = m.optics;
  const GlobalAlgorithm algo = scene.render.algorithm;
  const bool global = spectral::isGlobalAlgorithm(algo);  // the raster algorithms are local
  const bool transmits = o.transmits();
  const bool mode = transmits && o.transparency != TransparencyMode::None;
  const bool refracts = povRefracts(m, algo);
  PovLook look;
  Common c;
  c.ka = reflectanceRgb(m.ka, cs);
  c.emission = emissionRgb(m.emission, cs);
  const Imath::V3d ksRgb = reflectanceRgb(m.ks, cs);
  const double ks = luminance(ksRgb, cs);

  const bool flat = isFlat(m.kd) && isFlat(m.ka) && isFlat(m.ks);
  fid.add(name + " reflectances", flat ? Fidelity::Exact : Fidelity::Approximate,
          flat ? "flat spectra" : "spectral reflectances reduced to RGB under the working white");
  if (!m.emission.isZero())
    fid.add(name + " emission", isFlat(m.emission) ? Fidelity::Exact : Fidelity::Approximate, "finish emission");

  // Transmission: pigment transmit T; POV-Ray scales ambient and diffuse by 1 − T.
  double highlightScale = 1.0;
  if (mode) {
    const bool mean = o.transparency != TransparencyMode::Filtered;
    c.transmit = mean ? o.ktMean : reflectanceRgb(o.kt, cs).y;
    if (mean) highlightScale = 1.0 - o.ktMean;
    c.keepOpacity = mean;
    const char* modeName = o.transparency == TransparencyMode::Interpolated ? "interpolated"
                           : o.transparency == TransparencyMode::ScreenDoor ? "screen door"
                                                                            : "filtered";
    if (o.transparency == TransparencyMode::ScreenDoor)
      fid.add(name + " transparency (screen door)", Fidelity::Approximate,
              "POV-Ray blends (1 − k_t)·I_1 + k_t·I_2 in every pixel; ours shows I_1 or I_2 by an 8×8 mask: equal on "
              "average over the mask, not per pixel");
    else
      fid.add(name + fmt::format(" transparency ({})", modeName), isFlat(o.kt) ? Fidelity::Exact : Fidelity::Approximate,
              mean ? "pigment transmit k_t (mean), highlights × (1 − k_t), interior ior 1: the ray goes straight on"
                   : "pigment transmit k_t, pigment k_d/(1 − k_t), interior ior 1: I_1 + k_t·I_2");
  } else if (refracts) {
    const bool hallKs = algo == GlobalAlgorithm::Hall && o.hallTransmission == spectral::HallTransmissionCoefficient::Ks;
    const spectral::Spectrum& t = hallKs ? m.ks : o.kt;
    c.transmit = reflectanceRgb(t, cs).y;
    fid.add(name + " transmission", isFlat(t) ? Fidelity::Exact : Fidelity::Approximate,
            fmt::format("pigment transmit {} (pigment k_d/(1 − T) so that diffuse stays k_d)", hallKs ? "k_s" : "k_t"));
  } else if (transmits) {
    fid.add(name + " transmission highlight", Fidelity::None,
            "the local algorithm's k_t·cos^p(φ) through the surface has no POV-Ray form; POV-Ray sees it opaque");
  }
  if (c.transmit >= 1.0) c.transmit = 1.0 - 1e-6;
  c.attenuation = 1.0 - c.transmit;
  look.transparent = c.transmit > 0.0;
  if (look.transparent)
    fid.add(name + " shadows", Fidelity::Exact,
            "our shadow rays stop at transparent surfaces: no_shadow and an opaque no_image twin that casts the shadow");

  // Highlights and reflection.
  if (!global) {
    c.highlight = localHighlight(m, ks * highlightScale, cs, name, scene, fid);
  } else if (!m.ks.isZero()) {
    if (algo == GlobalAlgorithm::Whitted) {
      c.highlight = fmt::format(" specular {:.7g} roughness {:.7g}", ks * highlightScale, 1.0 / m.m);
      c.reflection = fmt::format(" reflection {{ {} }}", rgb(ksRgb * highlightScale));
      fid.add(name + " Whitted", Fidelity::Exact, "highlight k_s·(H·N)^m: specular, roughness 1/m; k_s·L_reflekt: reflection k_s");
    } else {
      const Imath::V3d f0Rgb = normalFresnelRgb(m, cs);
      const double f0 = luminance(f0Rgb, cs);
      c.highlight = fmt::format(" specular {:.7g} roughness {:.7g}", ks * f0 * highlightScale, 1.0 / m.m);
      if (m.ior.isConductor()) {
        c.reflection = fmt::format(" reflection {{ {} }}", rgb(ksRgb * f0Rgb * highlightScale));
        fid.add(name + " Hall reflection", Fidelity::Approximate,
                "conductor: POV-Ray's fresnel is dielectric; reflection k_s·R_f(0) at every angle");
      } else {
        c.reflection = fmt::format(" reflection {{ 0, {:.7g} fresnel on }}{}", ks * highlightScale,
                                   refracts ? " conserve_energy" : "");
        const bool exact = !refracts || std::fabs(ks - 1.0) < 1e-6;
        fid.add(name + " Hall reflection", exact ? Fidelity::Exact : Fidelity::Approximate,
                exact ? "k_s·R_f(θ)·L_reflekt: reflection { 0, k_s fresnel on } with the interior's ior"
                      : "k_s·R_f·L_r with reflection { 0, k_s fresnel on }; conserve_energy leaves T·(1 − k_s·R_f)·L_t "
                        "where Hall has T·(1 − R_f)·L_t (equal for k_s = 1)");
      }
      fid.add(name + " Hall highlight", Fidelity::Approximate,
              fmt::format("k_s·(H·N)^m·R_f(θ): specular k_s·R_f(0) = {:.4g} (POV-Ray has no Fresnel on highlights)", ks * f0));
      if (transmits)
        fid.add(name + " Hall transmitted highlight", Fidelity::None, "k_s·(H'·N)^m·T_f has no POV-Ray form");
    }
  }

  // Interior: the index for refraction and Hall's Fresnel, dispersion, Beer absorption.
  const bool wantsIor = refracts || (algo == GlobalAlgorithm::Hall && !m.ks.isZero() && !m.ior.isConductor());
  if (mode) {
    look.interior = "interior { ior 1 }";
  } else if (wantsIor) {
    std::string in = "interior {";
    if (m.hasIor && !m.ior.isConductor()) {
      const double n555 = m.ior.n(555.0);
      in += fmt::format(" ior {:.7g}", n555);
      if (m.ior.isDispersive()) {
        const double d = m.ior.n(380.0) / m.ior.n(730.0);
        const int samples = dispersionSamples > 0 ? dispersionSamples : std::max(7, 2 * scene.render.wavelengths);
        in += fmt::format(" dispersion {:.7g} dispersion_samples {}", d, samples);
        const bool povLaw = m.ior.kind() == spectral::Ior::Kind::PovRay;
        fid.add(name + " dispersion", Fidelity::Approximate,
                fmt::format("{}: POV-Ray traces {} bands and colours each with its hue table, we sample true spectra "
                            "through the CIE observer",
                            povLaw ? "POV-Ray's own law ior·D^(−(λ−555)/350)"
                                   : fmt::format("n(λ) as POV-Ray's law through n(380)/n(730) = {:.6g}, n(555) = {:.6g}", d,
                                                 n555),
                            samples));
      } else {
        fid.add(name + " ior", Fidelity::Exact, fmt::format("constant n = {:.6g}", n555));
      }
      if (refracts && n555 > 1.0)
        fid.add(name + " total internal reflection", Fidelity::Approximate,
                "POV-Ray adds the totally reflected light unweighted; Whitted and Hall weight it by T");
    }
    // e^(−a·l)·F^l = e^(−(a − ln F)·l) along segments inside (Hall's F_r = F_t only).
    const bool haveMedium = refracts && (o.hasAbsorption() || (algo == GlobalAlgorithm::Hall && o.hasFilters()));
    if (haveMedium) {
      std::vector<float> l, v;
      for (float x = spectral::kLambdaMin; x <= spectral::kLambdaMax; x += 5.0f) {
        double a = o.absorption(x);
        if (algo == GlobalAlgorithm::Hall) a -= std::log(std::max(1e-9f, o.filterT(x)));
        l.push_back(x);
        v.push_back(static_cast<float>(std::exp(-a)));
      }
      const spectral::Spectrum unitT = spectral::Spectrum::table(l, v);
      const Imath::V3d tr = reflectanceRgb(unitT, cs);
      Imath::V3d a;
      for (int i = 0; i < 3; ++i) a[i] = -std::log(std::max(1e-12, tr[i]));
      const double amax = std::max(1e-12, sdl::maxComponent(a));
      in += fmt::format(" fade_power 1001 fade_distance {:.7g} fade_color {}", 1.0 / amax, rgb(Imath::V3d(1.0) - a / amax));
      const bool flatMedium = isFlat(o.absorption) && isFlat(o.filterT);
      const bool sameFilters = algo != GlobalAlgorithm::Hall || !o.hasFilters() || o.filterR(550.0f) == o.filterT(550.0f);
      fid.add(name + " absorption", flatMedium && sameFilters ? Fidelity::Exact : Fidelity::Approximate,
              flatMedium ? "Beer–Lambert: fade_power 1001, fade_color 1 − a/a_max, fade_distance 1/a_max"
                         : "Beer–Lambert per RGB channel from the RGB of e^(−a(λ)) over one unit; the true spectral product "
                           "differs with the path length");
      if (!sameFilters) fid.add(name + " Hall filters", Fidelity::Approximate, "F_r ≠ F_t: POV-Ray fades every inner ray by F_t");
    }
    in += " }";
    look.interior = in;
  }

  // The texture (a checker of two on planes and quads).
  const auto& tex = m.kdTexture;
  if (m.kaTexture) fid.add(name + " k_a texture", Fidelity::Approximate, "its mean spectrum");
  if (tex && tex->kind == spectral::SurfaceTexture::Kind::Checker &&
      (shape.type == spectral::ShapeType::Plane || shape.type == spectral::ShapeType::Quad)) {
    Vec3 n, tu, tv, origin;
    if (shape.type == spectral::ShapeType::Plane) {
      n = shape.normal.normalized();
      Vec3 axis(1, 0, 0);
      if (std::fabs(n.dot(axis)) > 0.999f) axis = Vec3(0, 0, 1);
      tu = (axis - n * axis.dot(n)).normalized();
      tv = tu.cross(n);
      origin = shape.point;
    } else {
      tu = shape.edge1;
      tv = shape.edge2;
      n = shape.edge1.cross(shape.edge2).normalized();
      origin = shape.corner;
      // For a quad (u, v) are fractions of the edges: the pattern's unit cell spans an edge.
    }
    const float su = tex->scaleU, sv = tex->scaleV;
    const Vec3 a = tu / su, b = tv / sv;
    // POV-Ray's checker: the first texture where ⌊x⌋ + ⌊y⌋ + ⌊z⌋ is even. The matrix maps the
    // pattern's (x, y, z) to origin + x·a + y·b + (z − ½)·n, so the surface lies at z = ½.
    const std::string m4 = sdl::matrix(a, b, n, origin - n * 0.5f);
    look.texture = fmt::format("texture {{\n  checker\n  {}\n  {}\n  {}\n  }}",
                               textureBlock(reflectanceRgb(tex->a, cs), c, name, fid),
                               textureBlock(reflectanceRgb(tex->b, cs), c, name, fid), m4);
    fid.add(name + " checker", isFlat(tex->a) && isFlat(tex->b) ? Fidelity::Exact : Fidelity::Approximate,
            "texture checker of two textures, its matrix mapping our (u, v)");
  } else if (tex && tex->kind == spectral::SurfaceTexture::Kind::Image && c.transmit == 0.0 &&
             (shape.type == spectral::ShapeType::Quad ||
              (shape.type == spectral::ShapeType::Mesh && shape.uvs.size() == shape.positions.size() && !shape.box))) {
    // The texels' lifted spectra as linear RGB under the working white, in an EXR that POV-Ray
    // maps through the shape's (u, v) (uv_mapping; image row 0 at the top, v up, as ours).
    // One file per material, shared by its shapes.
    auto it = std::find_if(images.begin(), images.end(), [&](const PovImage& i) { return i.material == m.name; });
    if (it == images.end()) {
      PovImage img{fmt::format("texture_{}.exr", images.size()), m.name, RgbImage(tex->width, tex->height)};
      for (int y = 0; y < tex->height; ++y)
        for (int x = 0; x < tex->width; ++x) {
          const Imath::V3d rgbTexel = reflectanceRgb(spectral::Spectrum::sigmoid(tex->texel(x, y)), cs);
          for (int k = 0; k < 3; ++k) img.image.pixel(x, y)[k] = static_cast<float>(rgbTexel[k]);
        }
      images.push_back(std::move(img));
      it = images.end() - 1;
    }
    const std::string& use = it->name;
    // Ambient and emission are ratios to k_d in POV-Ray; with a texture they hold for its mean.
    const Finish finish = finishFor(reflectanceRgb(m.kd, cs), c, name, fid);
    look.texture = fmt::format(
        "texture {{\n    uv_mapping\n    pigment {{ image_map {{ exr \"{}\"{} }} scale <{:.7g}, {:.7g}, 1> }}\n"
        "    finish {{ {} }}\n  }}",
        use, tex->filter == spectral::SurfaceTexture::Filter::Bilinear ? " interpolate 2" : "", 1.0 / tex->scaleU, 1.0 / tex->scaleV,
        finish.sdl);
    look.uvMapped = true;
    fid.add(name + " texel spectra", Fidelity::Approximate,
            "the lifted texels are smooth spectra: their products with a light other than the working white are not "
            "RGB products");
    const bool exactAmbient = m.ka.isZero() && m.emission.isZero();
    fid.add(name + " k_d image texture", exactAmbient ? Fidelity::Exact : Fidelity::Approximate,
            fmt::format("image_map of the texels' RGB ({}, uv_mapping, {}){}", use,
                        tex->filter == spectral::SurfaceTexture::Filter::Bilinear ? "bilinear" : "nearest",
                        exactAmbient ? "" : "; k_a and emission relative to the texture's mean k_d"));
  } else {
    if (tex) fid.add(name + " k_d texture", Fidelity::Approximate, "no POV-Ray counterpart written: its mean spectrum");
    look.texture = textureBlock(reflectanceRgb(m.kd, cs), c, name, fid);
  }
  return look;
}

}  // namespace spectral::compare
