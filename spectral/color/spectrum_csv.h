// Spectra from CSV files of `wavelength_nm,value` rows, with an optional header line.
#pragma once
#include <string>

#include "../core/spectrum.h"

namespace spectral {

// Reads a piecewise-linear spectrum. `column` picks the value column (1 = the first after the
// wavelength; a header name may be given instead through readSpectrumCsvColumn).
// Format: one row per wavelength (nm, strictly increasing), cells separated by commas (or
// semicolons, tabs or spaces); blank lines and lines starting with '#' are skipped; the first
// remaining line is a header if its first cell is not a number. Quoted cells are unquoted.
// Outside the file's range the spectrum holds its end values (measured reflectances), or is zero
// with zeroOutside (emission spectra).
// Values must be ≥ 0: every spectrum read here is a reflectance, transmittance or emission, as in
// the scene file. The file must be a regular file of at most 256 MiB (core/input_file.h).
// Errors (missing file, a non-numeric cell, NaN, a negative value, wavelengths not increasing, no
// wavelength inside 360–830 nm) throw std::invalid_argument naming the file, the line and what was
// expected.
Spectrum readSpectrumCsv(const std::string& path, int column = 1, bool zeroOutside = false);
Spectrum readSpectrumCsvColumn(const std::string& path, const std::string& columnName, bool zeroOutside = false);

}  // namespace spectral
