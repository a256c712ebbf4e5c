// Small text helpers shared by the parsers of spectrum specs, CSV, IES and IOR strings.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace spectral {

// The characters std::isspace accepts in the C locale.
inline constexpr std::string_view kWhitespace = " \t\n\v\f\r";

// `s` without leading and trailing characters from `chars`.
std::string_view trim(std::string_view s, std::string_view chars = kWhitespace);

// `s` cut at every `sep`: "a,,b" → {"a", "", "b"}; "" → {""}.
std::vector<std::string_view> split(std::string_view s, char sep);

// The lines of `text`, cut at '\n' (the '\n' not included; a trailing '\n' gives no empty last
// line; "" has none): lines(text)[i] is line i + 1 of the file.
std::vector<std::string_view> lines(std::string_view text);

// The whole of `s` as a finite number (std::from_chars, general format: no spaces; a leading '+'
// only when `allowPlus`). False, with `out` unspecified, for anything else.
bool parseNumber(std::string_view s, double& out, bool allowPlus = true);

// ASCII case conversion.
std::string lower(std::string_view s);
std::string upper(std::string_view s);

}  // namespace spectral
