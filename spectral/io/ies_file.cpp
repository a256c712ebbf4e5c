#include "ies_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "../core/input_file.h"
#include "../core/text.h"

namespace spectral {

namespace {

// A typo in a count must not allocate the machine away; real files have a few hundred angles.
constexpr long long kMaxAngles = 100000;

struct Token {
  std::string_view text;
  int line;
};

// A line's blanks (lines are split at '\n').
std::string_view trimLine(std::string_view s) { return trim(s, " \t\r"); }

class Reader {
 public:
  Reader(std::string_view text, std::string path) : text_(text), path_(std::move(path)) {}

  [[noreturn]] void fail(int line, const std::string& msg) const {
    throw std::runtime_error(line > 0 ? fmt::format("{}:{}: {}", path_, line, msg) : fmt::format("{}: {}", path_, msg));
  }

  // Next line (without its end), false at the end of the text.
  bool nextLine(std::string_view& out) {
    if (pos_ >= text_.size()) return false;
    const size_t end = text_.find('\n', pos_);
    out = text_.substr(pos_, end == std::string_view::npos ? std::string_view::npos : end - pos_);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++line_;
    return true;
  }
  int line() const { return line_; }

  // Splits the rest of the text into tokens (whitespace and commas separate them).
  void tokenizeRest() {
    int line = line_ + 1;
    size_t i = pos_;
    while (i < text_.size()) {
      const char c = text_[i];
      if (c == '\n') {
        ++line;
        ++i;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r' || c == ',' || c == '\x1a') {  // \x1a: DOS end-of-file mark
        ++i;
        continue;
      }
      size_t j = i;
      while (j < text_.size() && text_[j] != ' ' && text_[j] != '\t' && text_[j] != '\r' && text_[j] != '\n' &&
             text_[j] != ',')
        ++j;
      tokens_.push_back({text_.substr(i, j - i), line});
      i = j;
    }
    lastLine_ = line;
  }

  double number(const std::string& what) {
    if (next_ >= tokens_.size())
      fail(lastLine_, fmt::format("unexpected end of file: expected {}", what));
    const Token& t = tokens_[next_++];
    double v = 0.0;
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    if (*b == '+') ++b;  // from_chars takes no leading '+'
    const auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
      fail(t.line, fmt::format("expected {} (a number), found '{}'", what, std::string(t.text)));
    lastTokenLine_ = t.line;
    return v;
  }
  long long integer(const std::string& what, long long lo, long long hi) {
    const double v = number(what);
    if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
      fail(lastTokenLine_, fmt::format("expected {} (an integer {} … {}), found {}", what, lo, hi, v));
    return static_cast<long long>(v);
  }
  int lastTokenLine() const { return lastTokenLine_; }
  bool atEnd() const { return next_ >= tokens_.size(); }
  size_t remaining() const { return tokens_.size() - next_; }
  const Token& peek() const { return tokens_[next_]; }

 private:
  std::string_view text_;
  std::string path_;
  size_t pos_ = 0;
  int line_ = 0, lastLine_ = 0, lastTokenLine_ = 0;
  std::vector<Token> tokens_;
  size_t next_ = 0;
};

}  // namespace

GoniometricTable IesFile::table() const {
  return makeTypeCTable(vertical, horizontal, candela, intensityScale(), path);
}

IesFile parseIes(std::string_view text, const std::string& path) {
  IesFile f;
  f.path = path;
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    text.remove_prefix(3);  // a UTF-8 byte order mark
  Reader rd(text, path);

  // Header: up to the TILT= line.
  std::string_view line;
  bool first = true, tilt = false;
  int tiltLine = 0;
  std::string tiltValue;
  while (rd.nextLine(line)) {
    const std::string_view t = trimLine(line);
    if (first) {
      first = false;
      if (t == "IESNA:LM-63-1995") { f.standard = "LM-63-1995"; continue; }
      if (t == "IESNA:LM-63-2002") { f.standard = "LM-63-2002"; continue; }
      if (t == "IESNA91" || t == "IESNA:LM-63-1991") { f.standard = "LM-63-1991"; continue; }
      if (t.substr(0, 6) == "IESNA:")
        rd.fail(rd.line(), fmt::format("unknown format line '{}'; expected IESNA:LM-63-1995, IESNA:LM-63-2002 or "
                                       "IESNA91 (or none, LM-63-1986)",
                                       std::string(t)));
      f.standard = "LM-63-1986";
    }
    if (t.substr(0, 5) == "TILT=" || t.substr(0, 5) == "TILT ") {
      std::string_view v = trimLine(t.substr(5));
      if (!v.empty() && v.front() == '=') v = trimLine(v.substr(1));
      tiltValue = std::string(v);
      tiltLine = rd.line();
      tilt = true;
      break;
    }
    if (!t.empty() && t.front() == '[') {
      const size_t close = t.find(']');
      if (close == std::string_view::npos)
        rd.fail(rd.line(), fmt::format("keyword line '{}' has no closing ']'", std::string(t)));
      f.keywords.emplace_back(std::string(t.substr(1, close - 1)), std::string(trimLine(t.substr(close + 1))));
    } else if (!t.empty()) {
      f.keywords.emplace_back("", std::string(t));  // a label line (LM-63-1986 style)
    }
  }
  if (!tilt) rd.fail(0, "no TILT= line: expected TILT=NONE before the photometric data (is this an IES LM-63 file?)");
  if (tiltValue == "INCLUDE")
    rd.fail(tiltLine, "TILT=INCLUDE (lamp output depending on the luminaire's tilt) is not supported; expected TILT=NONE");
  if (tiltValue != "NONE")
    rd.fail(tiltLine, fmt::format("TILT={} (a tilt file) is not supported; expected TILT=NONE", tiltValue));

  rd.tokenizeRest();
  f.lamps = static_cast<int>(rd.integer("the number of lamps", 1, 1000000));
  f.lumensPerLamp = rd.number("the lumens per lamp");
  f.candelaMultiplier = rd.number("the candela multiplier");
  if (f.candelaMultiplier < 0.0)
    rd.fail(rd.lastTokenLine(), fmt::format("the candela multiplier must be ≥ 0, found {}", f.candelaMultiplier));
  const auto nv = rd.integer("the number of vertical angles", 1, kMaxAngles);
  const auto nh = rd.integer("the number of horizontal angles", 1, kMaxAngles);
  f.photometricType = static_cast<int>(rd.integer("the photometric type (1 = C, 2 = B, 3 = A)", 1, 3));
  if (f.photometricType != 1)
    rd.fail(rd.lastTokenLine(), fmt::format("photometric type {} ({}) is not supported; only type C (1) is",
                                            f.photometricType, f.photometricType == 2 ? "type B" : "type A"));
  f.unitsType = static_cast<int>(rd.integer("the units type (1 = feet, 2 = metres)", 1, 2));
  f.width = rd.number("the luminous opening's width");
  f.length = rd.number("the luminous opening's length");
  f.height = rd.number("the luminous opening's height");
  f.ballastFactor = rd.number("the ballast factor");
  f.ballastLampFactor = rd.number(f.standard == "LM-63-2002" ? "the future-use field (1)" : "the ballast-lamp photometric factor");
  f.inputWatts = rd.number("the input watts");
  if (!(f.ballastFactor >= 0.0) || !(f.ballastLampFactor >= 0.0))
    rd.fail(rd.lastTokenLine(), "the ballast factors must be ≥ 0");

  std::vector<int> vLines, hLines, cLines;
  for (long long i = 0; i < nv; ++i) {
    f.vertical.push_back(rd.number(fmt::format("vertical angle {} of {}", i + 1, nv)));
    vLines.push_back(rd.lastTokenLine());
  }
  for (long long i = 0; i < nh; ++i) {
    f.horizontal.push_back(rd.number(fmt::format("horizontal angle {} of {}", i + 1, nh)));
    hLines.push_back(rd.lastTokenLine());
  }
  // Never more than the file holds: the counts alone (up to 10^10 values) must not allocate.
  f.candela.reserve(std::min(static_cast<size_t>(nv * nh), rd.remaining()));
  for (long long h = 0; h < nh; ++h)
    for (long long v = 0; v < nv; ++v) {
      f.candela.push_back(rd.number(fmt::format("the candela value for horizontal angle {} and vertical angle {} "
                                                "({} × {} values)",
                                                h + 1, v + 1, nh, nv)));
      cLines.push_back(rd.lastTokenLine());
    }
  if (!rd.atEnd())
    rd.fail(rd.peek().line, fmt::format("unexpected '{}' after the last of the {} × {} candela values",
                                        std::string(rd.peek().text), nh, nv));
  // Validate the angles and values now, so that errors point at the line.
  try {
    (void)f.table();
  } catch (const GoniometricTableError& e) {
    const auto& lines = e.part() == GoniometricTableError::Part::Vertical     ? vLines
                        : e.part() == GoniometricTableError::Part::Horizontal ? hLines
                                                                              : cLines;
    rd.fail(e.index() < lines.size() ? lines[e.index()] : 0, e.what());
  }
  return f;
}

IesFile loadIes(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path);
  } catch (const InputFileError& e) {
    throw std::runtime_error(fmt::format("{}: cannot read the IES file: {}", path, e.what()));
  }
  return parseIes(text, path);
}

}  // namespace spectral
