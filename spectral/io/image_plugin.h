// Where the renderer reaches OpenImageIO: through libspectral_oiio.so (oiio/oiio_module.h), loaded
// on first use from the program's own folder (then from the library path). Throws
// std::runtime_error, with dlopen's reason, when the module cannot be loaded.
#pragma once
#include "oiio/oiio_module.h"

namespace spectral {

struct ImagePlugin {
  SpectralOiioWrite8 write8 = nullptr;
  SpectralOiioRead read = nullptr;
};

const ImagePlugin& imagePlugin();

// Wall seconds the first imagePlugin() spent loading the module (dynamic linking of OpenImageIO
// and its libraries, about 0.35 s here: start-up, not rendering); 0 before it is loaded.
double imagePluginLoadSeconds();

}  // namespace spectral
