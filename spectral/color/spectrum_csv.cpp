// Reading `wavelength_nm,value` CSV files into piecewise-linear spectra.
#include "spectrum_csv.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "../core/input_file.h"
#include "../core/text.h"
#include "../core/wavelengths.h"

namespace spectral {

namespace {

std::string_view unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && ((s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\'')))
    s = trim(s.substr(1, s.size() - 2));
  return s;
}

// Splits on the first delimiter kind the line uses: comma, else semicolon, else tab, else runs of
// spaces.
std::vector<std::string_view> splitCells(std::string_view line) {
  char delim = 0;
  for (char c : {',', ';', '\t'})
    if (line.find(c) != std::string_view::npos) {
      delim = c;
      break;
    }
  std::vector<std::string_view> cells;
  if (delim) {
    size_t start = 0;
    while (true) {
      const size_t p = line.find(delim, start);
      cells.push_back(unquote(line.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start)));
      if (p == std::string_view::npos) break;
      start = p + 1;
    }
  } else {
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      if (i >= line.size()) break;
      size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      cells.push_back(unquote(line.substr(i, j - i)));
      i = j;
    }
  }
  return cells;
}

// A number in the whole cell, or nullopt. NaN and infinities parse (and are reported as such).
std::optional<double> number(std::string_view s) {
  if (s.empty()) return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ptr != end) return std::nullopt;
  if (r.ec == std::errc::result_out_of_range) return std::nullopt;
  if (r.ec != std::errc()) return std::nullopt;
  return v;
}

struct Header {
  bool present = false;
  std::vector<std::string> names;
};

// Reads the whole file: either a value column by index (1-based after the wavelength) or by name.
Spectrum read(const std::string& path, int column, const std::string* columnName, bool zeroOutside) {
  std::string text;
  try {
    text = readInputFile(path);
  } catch (const InputFileError& e) {
    throw std::invalid_argument(fmt::format("cannot {} spectrum file '{}': {}",
                                            e.kind() == InputFileError::Kind::CannotOpen ? "open" : "read", path, e.what()));
  }

  std::vector<float> lambda, value;
  std::vector<int> lineOf;
  Header header;
  bool first = true;
  int lineNo = 0;
  for (std::string_view line : lines(text)) {
    ++lineNo;
    if (lineNo == 1 && line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // BOM
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> cells = splitCells(line);
    const bool isFirst = first;
    first = false;
    if (isFirst && !number(cells[0])) {
      header.present = true;
      for (const auto& c : cells) header.names.emplace_back(c);
      if (columnName) {
        column = -1;
        for (size_t i = 1; i < header.names.size(); ++i)
          if (header.names[i] == *columnName) column = static_cast<int>(i);
        if (column < 0) {
          std::string list;
          for (size_t i = 1; i < header.names.size(); ++i) list += (list.empty() ? "'" : ", '") + header.names[i] + "'";
          throw std::invalid_argument(fmt::format("{}:{}: no column named '{}' in the header (value columns: {})",
                                                  path, lineNo, *columnName, list.empty() ? "none" : list));
        }
      }
      continue;
    }
    if (isFirst && columnName)
      throw std::invalid_argument(fmt::format(
          "{}:{}: a column named '{}' was asked for, but the file has no header line (its first row is data)", path,
          lineNo, *columnName));
    if (static_cast<int>(cells.size()) < column + 1)
      throw std::invalid_argument(fmt::format(
          "{}:{}: expected at least {} cells (wavelength_nm{}), found {} in '{}'", path, lineNo, column + 1,
          column == 1 ? ",value" : fmt::format(" and value column {}", column), cells.size(), line));
    const auto l = number(cells[0]);
    if (!l)
      throw std::invalid_argument(fmt::format("{}:{}: expected a wavelength in nm in the first cell, found '{}'", path,
                                              lineNo, cells[0]));
    const auto v = number(cells[static_cast<size_t>(column)]);
    if (!v)
      throw std::invalid_argument(fmt::format("{}:{}: expected a number in cell {}, found '{}'", path, lineNo,
                                              column + 1, cells[static_cast<size_t>(column)]));
    if (!std::isfinite(*l) || !(*l > 0.0))
      throw std::invalid_argument(
          fmt::format("{}:{}: the wavelength must be a positive finite number of nm, found '{}'", path, lineNo, cells[0]));
    if (!std::isfinite(*v))
      throw std::invalid_argument(fmt::format("{}:{}: the value must be a finite number, found '{}'", path, lineNo,
                                              cells[static_cast<size_t>(column)]));
    if (*v < 0.0)
      throw std::invalid_argument(fmt::format("{}:{}: expected a non-negative value (a reflectance, transmittance or "
                                              "emission spectrum), found '{}'",
                                              path, lineNo, cells[static_cast<size_t>(column)]));
    if (!lambda.empty() && !(static_cast<float>(*l) > lambda.back()))
      throw std::invalid_argument(fmt::format(
          "{}:{}: wavelengths must increase strictly: {} nm follows {} nm (line {})", path, lineNo, *l, lambda.back(),
          lineOf.back()));
    lambda.push_back(static_cast<float>(*l));
    value.push_back(static_cast<float>(*v));
    lineOf.push_back(lineNo);
  }
  if (lambda.empty())
    throw std::invalid_argument(fmt::format("{}: no data rows (expected lines of wavelength_nm,value)", path));
  if (lambda.back() < kLambdaMin || lambda.front() > kLambdaMax)
    throw std::invalid_argument(fmt::format(
        "{}: the wavelengths {}–{} nm do not reach the visible range {}–{} nm (the first column is in nm)", path,
        lambda.front(), lambda.back(), kLambdaMin, kLambdaMax));
  return Spectrum::table(std::move(lambda), std::move(value), zeroOutside);
}

}  // namespace

Spectrum readSpectrumCsv(const std::string& path, int column, bool zeroOutside) {
  if (column < 1)
    throw std::invalid_argument(fmt::format("spectrum file '{}': the value column must be 1 or more, not {}", path, column));
  return read(path, column, nullptr, zeroOutside);
}

Spectrum readSpectrumCsvColumn(const std::string& path, const std::string& columnName, bool zeroOutside) {
  return read(path, 1, &columnName, zeroOutside);
}

}  // namespace spectral
