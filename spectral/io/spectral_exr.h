// Spectral OpenEXR in the layout of A. Fichet, R. Pacanowski, A. Wilkie, "An OpenEXR Layout for
// Spectral Images", JCGT 10(3), 2021: emissive, unpolarised (Stokes S0 only).
//   - one FLOAT channel per wavelength, named "S0.<λ>nm" with the wavelength written with six
//     decimals and a comma as decimal separator, e.g. "S0.550,000000nm";
//   - R, G, B preview channels (here the pipeline's working space, with its chromaticities);
//   - string attributes spectralLayoutVersion = "1.0" and emissiveUnits = "W.m^-2.sr^-1".
// The values are spectral radiance (per nm, the mean over each film bin) in scene units.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "color_pipeline.h"
#include "image_buffer.h"

namespace spectral {

class Film;
class AtomicWriteSet;

inline constexpr const char* kSpectralLayoutVersion = "1.0";
inline constexpr const char* kEmissiveUnits = "W.m^-2.sr^-1";

// "S0.550,000000nm" for 550 nm (Stokes component 0..3).
std::string spectralChannelName(double lambdaNm, int stokes = 0);
// Parses an emissive channel name "S<k>.<value><prefix><m|Hz>" of the layout (value with a comma
// or point, optional exponent; SI prefix; metres or hertz), giving the wavelength in nm.
// Returns false for any other channel name.
bool parseSpectralChannelName(std::string_view name, int& stokes, double& lambdaNm);

struct SpectralExrImage {
  std::vector<double> wavelengthsNm;      // ascending
  std::vector<std::string> channelNames;  // the S0 channel of each wavelength
  ImageBuffer spectral;                   // channels = wavelengthsNm.size()
  ImageBuffer rgb;                        // the preview (empty if the file has no R, G, B)
  std::optional<Chromaticities> chromaticities;
  std::map<std::string, std::string> stringAttributes;  // every string attribute of the header
};

// Low level: spectral has one channel per wavelength (strictly increasing, > 0); rgbPreview is
// empty or 3 channels of the same size. Atomic; errors name the file. With a set, only written into it.
void writeSpectralExr(const std::string& path, const ImageBuffer& spectral, const std::vector<double>& wavelengthsNm,
                      const ImageBuffer& rgbPreview, const std::optional<Chromaticities>& previewChromaticities,
                      AtomicWriteSet* set = nullptr);
// The film's spectral bins (at the bin centres) and its XYZ in the pipeline's working space as
// preview. Throws std::invalid_argument if the film has no spectral bins.
void writeSpectralExr(const std::string& path, const Film& film, const ColorPipeline& pipeline);

// Reads the S0 channels (sorted by wavelength), the preview and the attributes. Throws
// std::runtime_error naming the file if it cannot be read or has no S0 channel.
SpectralExrImage readSpectralExr(const std::string& path);

}  // namespace spectral
