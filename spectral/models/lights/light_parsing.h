// What a light type's scene-file parser receives (the definitions live in each type's .cpp, the
// loader that calls them in spectral/scene/light_loader.cpp). Forward declarations only, so that
// the light headers stay free of the JSON library.
#pragma once
#include <string>
#include <vector>

namespace spectral {

class ObjectReader;
struct PartContext;
class Spectrum;

}  // namespace spectral
