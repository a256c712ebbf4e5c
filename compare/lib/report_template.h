// The report's HTML templates (reports/templates/): mustache (kainjow's header-only library, Debian
// libkainjow-mustache-dev), filled from a JSON view. Every {{value}} is HTML-escaped (escapeHtml);
// only {{{triple}}} slots insert text as it is (the CSS, the JS, data: URIs, the JSON data block).
#pragma once
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace spectral::compare {

// Renders templatesDir()/name with the view: objects are sections/contexts, arrays are lists,
// strings are text, booleans switch sections, null is false; numbers are written as JSON numbers.
// {{> NAME}} includes templatesDir()/NAME.partial.html. Throws std::runtime_error naming the
// template when a template cannot be read or does not parse.
std::string renderTemplate(const std::string& name, const nlohmann::json& view);

// A template file's text (the CSS and JS are inserted whole). Throws std::runtime_error naming it.
std::string readTemplate(const std::string& name);

// & < > " ' become entities; invalid UTF-8 becomes U+FFFD; other control characters except tab
// and newline are dropped.
std::string escapeHtml(std::string_view text);

// The folder the templates are read from.
std::filesystem::path templatesDir();

}  // namespace spectral::compare
