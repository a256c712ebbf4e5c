// A material's local illumination model (spectral/models/README.md, "Local models"): one of the
// types below, each in its own header of this folder with its parameters, its light term
// {L_diffus + L_rspek} for one light, its scene-file keys and its `spectral info` text. Every
// place that must handle every model visits `LocalModel` (the dispatch of the terms is
// spectral/models/local_model.h), so a model added to the variant makes the compiler name each
// place that does not handle it yet (README.md there, "How to add a local model").
#pragma once
#include <variant>

#include "blinn_model.h"
#include "blinn_phong_model.h"
#include "lambert_model.h"
#include "opengl_model.h"
#include "phong_model.h"

namespace spectral {

using LocalModel = std::variant<LambertModel, PhongModel, BlinnPhongModel, BlinnModel, OpenGLModel>;

// The scene-file name of the model ("phong", "blinn", ...).
inline const char* localModelName(const LocalModel& m) {
  return std::visit([](const auto& t) { return std::decay_t<decltype(t)>::kName; }, m);
}

// Whether the model uses the lights' OpenGL colours.
inline bool usesOpenGLColors(const LocalModel& m) {
  return std::visit([](const auto& t) { return std::decay_t<decltype(t)>::kUsesOpenGLColors; }, m);
}

}  // namespace spectral
