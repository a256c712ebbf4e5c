// A JSON text parsed once, by nlohmann's SAX parser, into a value together with where every value
// and member key starts in the text. The same parse finds the first duplicate key, a number that
// does not fit a double (1e999), a NUL byte and nesting deeper than a limit. Nothing in it
// recurses: nesting costs no stack, only memory. Internal to the scene
// layer (brings in nlohmann/json.hpp through json_reader.h); JsonLocator is the view without it.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "json_locator.h"
#include "json_reader.h"

namespace spectral {

// What stopped a parse.
struct JsonProblem {
  enum class Kind {
    Syntax,    // nlohmann's parse error; `message` is its what()
    Overflow,  // a number literal beyond a double's range; `message` is the literal
    NulByte,   // a NUL byte: JSON text cannot hold one (nlohmann would take it for the end)
    TooDeep,   // arrays and objects nested deeper than the limit (see tooDeep())
  };
  Kind kind = Kind::Syntax;
  size_t offset = 0;    // byte of the text where it is
  std::string pointer;  // the value it concerns (Overflow, TooDeep)
  std::string message;
};

class JsonDocument {
 public:
  // Parses `text` (// and /* */ comments allowed), which must outlive the document. Never throws
  // for bad JSON: see problem(). maxDepth: 0 for no limit; otherwise an array or object nested
  // deeper is kept as null (its contents are still parsed, for syntax, but not kept), and
  // tooDeep() tells the first such place.
  static JsonDocument parse(std::string_view text, size_t maxDepth = 0);

  const Json& root() const { return root_; }
  // The problem that stopped the parse (Syntax, Overflow, NulByte: the first in text order); with
  // one, root() holds what was read before it.
  const std::optional<JsonProblem>& problem() const { return problem_; }
  // The first container nested deeper than maxDepth (kind TooDeep), cut off from root(). Nothing
  // deeper than maxDepth is reached by a reader that descends fewer levels, so a caller may let
  // such a reader's errors come first.
  const std::optional<JsonProblem>& tooDeep() const { return tooDeep_; }
  // The first key that occurs twice in one object, in text order.
  const std::optional<JsonLocator::Duplicate>& firstDuplicateKey() const { return duplicate_; }

  // Where the value at `pointer` (RFC 6901) starts, or its member key; see JsonLocator::locate.
  JsonLocator::Location locate(std::string_view pointer, JsonLocator::Part part) const;
  std::string_view text() const { return text_; }

  // One per value, in text order (a container before its elements).
  struct Node {
    uint32_t value;  // byte offset of the value
    uint32_t key;    // of its member key ("); for array elements and the root, = value
    uint32_t next;   // index of the node after this value's subtree
  };

 private:
  friend class JsonRecorder;
  std::string_view text_;
  Json root_;
  std::vector<Node> nodes_;
  std::optional<JsonProblem> problem_, tooDeep_;
  std::optional<JsonLocator::Duplicate> duplicate_;
};

}  // namespace spectral
