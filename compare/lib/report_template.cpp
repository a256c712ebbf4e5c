#include "report_template.h"

#include <fmt/format.h>

#include <fstream>
#include <kainjow/mustache.hpp>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace spectral::compare {
namespace {

namespace fs = std::filesystem;
namespace mu = kainjow::mustache;

mu::data toData(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      mu::data d{mu::data::type::object};
      for (const auto& [k, v] : j.items()) d.set(k, toData(v));
      return d;
    }
    case nlohmann::json::value_t::array: {
      mu::data d{mu::data::type::list};
      for (const auto& v : j) d.push_back(toData(v));
      return d;
    }
    case nlohmann::json::value_t::string: return mu::data{j.get<std::string>()};
    case nlohmann::json::value_t::boolean: return mu::data{j.get<bool>()};
    case nlohmann::json::value_t::null:
    case nlohmann::json::value_t::discarded: return mu::data{false};
    default: return mu::data{j.dump()};  // numbers
  }
}

// Adds every partial the text names ({{> NAME}}), and theirs, to the view as NAME.
void addPartials(const std::string& text, mu::data& view, std::set<std::string>& seen) {
  static const std::regex partial(R"(\{\{>\s*([A-Za-z0-9_-]+)\s*\}\})");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), partial); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    if (!seen.insert(name).second) continue;
    const std::string body = readTemplate(name + ".partial.html");
    view.set(name, mu::data{mu::partial{[body] { return body; }}});
    addPartials(body, view, seen);
  }
}

}  // namespace

fs::path templatesDir() { return fs::path(SPECTRAL_SOURCE_DIR) / "reports" / "templates"; }

std::string readTemplate(const std::string& name) {
  const fs::path p = templatesDir() / name;
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("cannot read report template '{}'", p.string()));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string renderTemplate(const std::string& name, const nlohmann::json& view) {
  if (!view.is_object()) throw std::invalid_argument("report template view must be a JSON object");
  const std::string text = readTemplate(name);
  mu::mustache tmpl{text};
  if (!tmpl.is_valid())
    throw std::runtime_error(fmt::format("report template '{}': {}", (templatesDir() / name).string(),
                                         tmpl.error_message()));
  tmpl.set_custom_escape([](const std::string& s) { return escapeHtml(s); });
  mu::data data = toData(view);
  std::set<std::string> seen;
  addPartials(text, data, seen);
  std::string out = tmpl.render(data);
  if (!tmpl.is_valid())
    throw std::runtime_error(fmt::format("report template '{}': {}", (templatesDir() / name).string(),
                                         tmpl.error_message()));
  return out;
}

std::string escapeHtml(std::string_view t) {
  std::string out;
  out.reserve(t.size() + t.size() / 8);
  const auto* s = reinterpret_cast<const unsigned char*>(t.data());
  const size_t n = t.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        case '\t':
        case '\n': out += static_cast<char>(c); break;
        default:
          if (c >= 0x20 && c != 0x7f) out += static_cast<char>(c);
      }
      ++i;
      continue;
    }
    // A well-formed UTF-8 sequence (no overlong forms, no surrogates, ≤ U+10FFFF) is copied.
    int len = 0;
    unsigned cp = 0;
    if (c >= 0xc2 && c <= 0xdf)
      len = 2, cp = c & 0x1f;
    else if (c >= 0xe0 && c <= 0xef)
      len = 3, cp = c & 0x0f;
    else if (c >= 0xf0 && c <= 0xf4)
      len = 4, cp = c & 0x07;
    bool ok = len > 0 && i + len <= n;
    for (int k = 1; ok && k < len; ++k) {
      ok = (s[i + k] & 0xc0) == 0x80;
      cp = (cp << 6) | (s[i + k] & 0x3f);
    }
    if (ok) ok = !(len == 3 && cp < 0x800) && !(len == 4 && (cp < 0x10000 || cp > 0x10ffff)) &&
                 !(cp >= 0xd800 && cp <= 0xdfff);
    if (ok) {
      out.append(t.data() + i, static_cast<size_t>(len));
      i += static_cast<size_t>(len);
    } else {
      out += "\xef\xbf\xbd";  // U+FFFD
      ++i;
    }
  }
  return out;
}

}  // namespace spectral::compare
