// IES LM-63 photometric files (LM-63-1986, -1991, -1995, -2002): the goniometric light data.
//
// Layout: an optional first line "IESNA:LM-63-1995" / "IESNA:LM-63-2002" / "IESNA91" (none in
// LM-63-1986), keyword lines "[KEY] value" (any text before TILT= is header), the line
// "TILT=NONE", then whitespace- or comma-separated numbers:
//   #lamps  lumens/lamp  candela-multiplier  #vertical  #horizontal  photometric-type  units
//   width  length  height
//   ballast-factor  ballast-lamp-factor (1995; "future use" = 1 in 2002)  input-watts
//   vertical angles, horizontal angles, then for each horizontal angle the candela values at
//   every vertical angle.
// Supported: photometric type C (1) with the ranges of makeTypeCTable (goniometric_table.h).
// Not supported, each a clear error with file and line: type A and B photometry, TILT=INCLUDE and
// TILT=<file> (the lamp's output depending on the luminaire's tilt).
// The candela values returned are as written; intensity() applies the multipliers.
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../core/goniometric_table.h"

namespace spectral {

struct IesFile {
  std::string path;
  std::string standard;  // "LM-63-1986", "LM-63-1991", "LM-63-1995", "LM-63-2002"
  std::vector<std::pair<std::string, std::string>> keywords;  // [TEST] ..., in file order
  int lamps = 1;
  double lumensPerLamp = 0.0;  // −1: absolute photometry
  double candelaMultiplier = 1.0;
  int photometricType = 1;  // 1 = C, 2 = B, 3 = A
  int unitsType = 1;        // 1 = feet, 2 = metres (luminous opening dimensions)
  double width = 0.0, length = 0.0, height = 0.0;
  double ballastFactor = 1.0;
  double ballastLampFactor = 1.0;  // "future use" in LM-63-2002 (1.0)
  double inputWatts = 0.0;
  std::vector<double> vertical, horizontal;  // degrees
  std::vector<double> candela;               // [h * vertical.size() + v], as written

  // The factor applied to every written value to give candela: candela multiplier × ballast
  // factor × ballast-lamp photometric factor (LM-63 describes each as a multiplier of the
  // luminaire's output; most files have 1 for the last two).
  double intensityScale() const { return candelaMultiplier * ballastFactor * ballastLampFactor; }
  // The unfolded type C table in candela (intensityScale() applied).
  GoniometricTable table() const;
};

// Parses the text of a file; `path` names it in messages ("PATH:LINE: message"). Throws
// std::runtime_error for anything malformed or unsupported.
IesFile parseIes(std::string_view text, const std::string& path);
// Reads and parses a file: a regular file of at most 256 MiB (core/input_file.h); std::runtime_error
// naming the file when it cannot be read.
IesFile loadIes(const std::string& path);

}  // namespace spectral
