// Geometry at the lecture's extremes, through every algorithm, model and light type: grazing
// light and view (N·L → 0), total internal reflection around the critical angle, lights on a
// surface (r → 0) and inside objects, scene scales from 1e-6 to 1e6, coincident and degenerate
// triangles, zero-length normals in an OBJ file. Every image must be finite and non-negative.
#include <fstream>

#include "stress_util.h"

namespace {

using namespace stress;

TEST(StressGeometry, GrazingLightAndView) {
  SceneParts p;
  // The directional light 1e-4 rad above the floor's plane, the camera 1e-3 above it.
  p.lights = "[{\"type\": \"directional\", \"direction\": [1, -1e-4, 0.3], \"I\": 1000},"
             " {\"type\": \"spot\", \"position\": [-3, 1e-5, 0], \"direction\": [1, 0, 0], \"I\": 10, \"angle\": 90},"
             " {\"type\": \"area\", \"corner\": [-3, 1e-4, -3], \"edge1\": [6, 0, 0], \"edge2\": [0, 1e-6, 6],"
             "  \"M\": 100, \"samples\": 4, \"two_sided\": true}]";
  p.camera = "{\"position\": [0, 1e-3, -4], \"look_at\": [0, 0.2, 0], \"fov\": 60, \"resolution\": [16, 12]}";
  sweep("grazing", everyModel(), p);
}

TEST(StressGeometry, TotalInternalReflectionAroundTheCriticalAngle) {
  // A glass box seen across its top and side faces: the refracted rays meet the inner faces over a
  // continuous range of angles that spans the critical angle (41.8° for n = 1.5, 4.8° for n = 12).
  for (const char* ior : {"1.5", "12"}) {
    SceneParts p;
    p.objects = "[{\"type\": \"box\", \"min\": [-0.6, 0, -0.6], \"max\": [0.6, 1, 0.6], \"material\": \"m\","
                " \"transform\": {\"rotate\": {\"axis\": [0, 1, 0], \"angle\": 37}}},"
                " {\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": {\"kd\": 0.5}}]";
    p.camera = "{\"position\": [0.3, 2.5, -2.5], \"look_at\": [0, 0.5, 0], \"fov\": 60, \"resolution\": [16, 12]}";
    p.render = "\"max_depth\": 12, \"threshold\": 0";
    sweep(std::string("TIR n = ") + ior, everyModel(std::string("\"ior\": ") + ior + ", \"kt\": 1"), p);
  }
}

TEST(StressGeometry, LightsOnTheSurfaceRGoesToZero) {
  // Point, spot and goniometric lights exactly on the floor and on the sphere, with the inverse
  // square law f(r) = 1/r² (c0 = 1), which is unbounded as r → 0.
  SceneParts p;
  p.lights = "[{\"type\": \"point\", \"position\": [0.3, 0, -0.2], \"I\": 1, \"attenuation\": [1, 0, 0]},"
             " {\"type\": \"point\", \"position\": [0, 1, 0], \"I\": 1, \"attenuation\": [1, 0, 0]},"
             " {\"type\": \"spot\", \"position\": [0, 0.5, -0.5], \"direction\": [0, 0, 1], \"I\": 1, \"angle\": 90,"
             "  \"attenuation\": [1, 0, 0]},"
             " {\"type\": \"goniometric\", \"position\": [-0.4, 0, -0.4], \"attenuation\": [1, 0, 0],"
             "  \"table\": {\"vertical\": [0, 90, 180], \"horizontal\": [0], \"values\": [[2, 1, 0]]}},"
             " {\"type\": \"area\", \"shape\": \"disc\", \"center\": [0.6, 0, 0.3], \"normal\": [0, 1, 0],"
             "  \"radius\": 0.2, \"M\": 1, \"samples\": 4}]";
  sweep("light on surface", everyModel("\"kt\": 0.5, \"ior\": 1.5"), p);
}

TEST(StressGeometry, CameraRayHitsTheLightPositionExactly) {
  // The centre pixel's centre ray (odd resolution, pixel centres) of a camera looking straight
  // down meets the floor exactly at the origin, where the point, spot and goniometric lights sit:
  // r = 0 there, so the light direction has zero length and f(r) = 1/r² is infinite.
  SceneParts p;
  p.camera = "{\"position\": [0, 1, 0], \"look_at\": [0, 0, 0], \"up\": [0, 0, 1], \"fov\": 40,"
             " \"resolution\": [15, 11]}";
  p.objects = "[{\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": \"m\"}]";
  for (const char* light :
       {"{\"type\": \"point\", \"position\": [0, 0, 0], \"I\": 1, \"attenuation\": [1, 0, 0]}",
        "{\"type\": \"point\", \"position\": [0, 0, 0], \"I\": 1}",
        "{\"type\": \"spot\", \"position\": [0, 0, 0], \"direction\": [0, -1, 0], \"I\": 1, \"angle\": 90,"
        " \"attenuation\": [1, 0, 0]}",
        "{\"type\": \"goniometric\", \"position\": [0, 0, 0], \"attenuation\": [1, 0, 0],"
        " \"table\": {\"vertical\": [0, 90, 180], \"horizontal\": [0], \"values\": [[2, 1, 0]]}}"}) {
    p.lights = std::string("[") + light + "]";
    sweep(std::string("light at the hit point ") + light, everyModel("\"kt\": 0.5, \"ior\": 1.5"), p,
          spectral::PixelSampling::Center);
  }
}

TEST(StressGeometry, LightExactlyInThePlaneNDotLZero) {
  // A directional light travelling exactly along the floor (N·L = 0 exactly) and a point light in
  // the floor's plane far off: the floor gets no direct light, the sphere a terminator.
  SceneParts p;
  p.lights = "[{\"type\": \"directional\", \"direction\": [1, 0, 0], \"I\": 1},"
             " {\"type\": \"point\", \"position\": [-50, 0, 0], \"I\": 2500},"
             " {\"type\": \"spot\", \"position\": [0, 0, -40], \"direction\": [0, 0, 1], \"I\": 1600, \"angle\": 30,"
             "  \"exponent\": 1e5}]";
  sweep("N·L = 0", everyModel("\"kt\": 0.5, \"ior\": 1.5"), p, spectral::PixelSampling::Center);
}

TEST(StressGeometry, LightsInsideObjects) {
  // Every light type inside a closed opaque sphere and inside a closed glass sphere.
  SceneParts p;
  p.lights = "[{\"type\": \"point\", \"position\": [0, 0.5, 0], \"I\": 5},"
             " {\"type\": \"spot\", \"position\": [0, 0.5, 0], \"direction\": [0, 0, -1], \"I\": 5, \"angle\": 60},"
             " {\"type\": \"goniometric\", \"position\": [0, 0.5, 0],"
             "  \"table\": {\"vertical\": [0, 90, 180], \"horizontal\": [0], \"values\": [[2, 1, 0]]}},"
             " {\"type\": \"area\", \"shape\": \"disc\", \"center\": [0, 0.5, 0], \"normal\": [0, 0, -1],"
             "  \"radius\": 0.1, \"M\": 5, \"samples\": 4, \"two_sided\": true},"
             " {\"type\": \"ambient\", \"Ea\": 0.05}]";
  sweep("lights inside opaque", everyModel(), p);
  sweep("lights inside glass", everyModel("\"ior\": 1.5, \"kt\": 0.9"), p);
}

TEST(StressGeometry, SceneScalesFrom1e6To1e6) {
  for (double s : {1e-6, 1e-3, 1e3, 1e6}) {
    auto v = [s](double x, double y, double z) { return vec(x * s, y * s, z * s); };
    SceneParts p;
    p.lights = everyLight(s);
    p.camera = "{\"position\": " + v(0, 1, -3) + ", \"look_at\": " + v(0, 0.4, 0) + ", \"fov\": 50, \"resolution\": [16, 12]}";
    p.objects = "[{\"type\": \"sphere\", \"center\": " + v(0, 0.5, 0) + ", \"radius\": " + fmt::format("{}", 0.5 * s) +
                ", \"material\": \"m\"},"
                " {\"type\": \"box\", \"min\": " + v(0.6, 0, -0.5) + ", \"max\": " + v(1.2, 0.6, 0.1) + ", \"material\": \"m\"},"
                " {\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": \"m\"}]";
    sweep(fmt::format("scale {}", s), everyModel("\"ior\": 1.5, \"kt\": 0.5"), p);
  }
}

TEST(StressGeometry, CoincidentAndDegenerateTriangles) {
  // Two coincident triangles (the same vertices, one of them wound the other way), a zero-area
  // triangle with a repeated position and one with three collinear vertices.
  SceneParts p;
  p.objects = "[{\"type\": \"mesh\", \"material\": \"m\","
              " \"positions\": [[-1, 0, 0], [1, 0, 0], [0, 1.2, 0], [1, 0, 0], [0, 0.5, -0.5], [0.5, 0.5, -0.5],"
              "  [1.0, 0.5, -0.5]],"
              " \"triangles\": [[0, 1, 2], [0, 1, 2], [2, 1, 0], [1, 3, 4], [4, 5, 6]]},"
              " {\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], \"material\": \"m\"}]";
  sweep("degenerate triangles", everyModel("\"ior\": 1.5, \"kt\": 0.5"), p);
}

TEST(StressGeometry, ZeroLengthNormalsInAnObjAreAnErrorNamingTheFile) {
  // A zero-length vertex normal cannot be normalised: the loader refuses the file with the OBJ's
  // name and the normal's number (OBJ numbering, from 1), at the scene's "file" key.
  const auto dir = std::filesystem::path(SPECTRAL_BINARY_DIR) / "test-stress";
  std::filesystem::create_directories(dir);
  const auto obj = dir / "zero_normals.obj";
  {
    std::ofstream out(obj);
    out << "v -1 0 0\nv 1 0 0\nv 0 1.2 0\nv 0 0 -1\n"
           "vn 0 0 -1\nvn 0 0 0\nvn 0 0 -1\n"
           "f 1//1 2//2 3//3\nf 1//3 4//3 2//3\n";
  }
  SceneParts p;
  p.material = everyModel()[0].json;
  p.objects = "[{\"type\": \"mesh\", \"file\": \"" + obj.string() + "\", \"material\": \"m\"}]";
  try {
    (void)spectral::parseScene(sceneJson(p), "zero_normals.json");
    ADD_FAILURE() << "a zero-length normal was accepted";
  } catch (const spectral::SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("zero_normals.json:1:"), std::string::npos) << what;
    EXPECT_NE(what.find("/objects/0/file"), std::string::npos) << what;
    EXPECT_NE(what.find(obj.string()), std::string::npos) << what;
    EXPECT_NE(what.find("normal 2 has zero length"), std::string::npos) << what;
  }
}

}  // namespace
