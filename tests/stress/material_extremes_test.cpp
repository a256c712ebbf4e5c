// Material parameters at the lecture's extremes, through every algorithm (local, Whitted, Hall),
// every local model and every light type: indices of refraction from 1.0001 to 12 and metals,
// exponents up to m = 1e5, facet roughness from 1e-5 to 1, absorption up to 1e30 per unit,
// emission 1e30. Every image must be finite and non-negative (stress_util.h, expectClean).
#include "stress_util.h"

namespace {

using namespace stress;

TEST(StressMaterials, DielectricIorFromBarelyAboveOneToTwelve) {
  for (const char* ior : {"1.0001", "1.5", "2.42", "12"})
    sweep(std::string("ior ") + ior, everyModel(std::string("\"ior\": ") + ior + ", \"kt\": 0.6"));
}

TEST(StressMaterials, DispersiveGlassSplitAndHero) {
  for (const char* mode : {"split", "hero"}) {
    SceneParts p;
    p.render = std::string("\"dispersion\": \"") + mode + "\"";
    sweep(std::string("N-BK7 ") + mode, everyModel("\"ior\": \"N-BK7\", \"kt\": 0.9"), p);
  }
}

TEST(StressMaterials, MetalsAsComplexIndex) {
  for (const char* ior : {"\"gold\"", "\"silver\"", "\"aluminium\"", "\"conductor:0.05,12\"", "\"conductor:12,0.001\""})
    sweep(std::string("metal ") + ior, everyModel(std::string("\"ior\": ") + ior));
}

TEST(StressMaterials, SpecularExponentUpTo1e5AndRoughnessExtremes) {
  for (const char* m : {"1e-3", "1", "1e5"})
    for (const char* r : {"1e-5", "1"}) sweep(std::string("m ") + m + " roughness " + r, everyModel("", m, r));
}

TEST(StressMaterials, HugeAbsorption) {
  for (const char* a : {"1e6", "1e30"})
    sweep(std::string("absorption ") + a, everyModel(std::string("\"ior\": 1.5, \"kt\": 1, \"absorption\": ") + a));
}

TEST(StressMaterials, HugeEmission) {
  // Constant and Planck spectra (the lifted-RGB overflow at 1e38 is a separate defect).
  for (const char* e : {"1e30", "{\"blackbody\": 3000, \"scale\": 1e30}"})
    sweep(std::string("emission ") + e, everyModel(std::string("\"emission\": ") + e));
}

TEST(StressMaterials, TransparencyModesAtFullTransmission) {
  for (const char* t : {"interpolated", "screen_door", "filtered"})
    sweep(std::string("transparency ") + t, everyModel(std::string("\"kt\": 1, \"transparency\": \"") + t + "\""));
}

}  // namespace
