// Positions in JSON text: nlohmann::json keeps none, so the one parse of the text (JsonDocument,
// json_document.h: nlohmann's SAX parser, // and /* */ comments allowed) records where each value
// starts; the locator answers where the value at a JSON pointer (RFC 6901) is, and tells the
// duplicate keys and overflowing numbers that parse found. This header keeps nlohmann out.
#pragma once
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace spectral {

// 1-based line and column; the column counts Unicode code points (UTF-8), a tab counts as one.
struct TextPosition {
  int line = 1;
  int column = 1;
};

// The position of byte `offset` of `text` (an offset past the end gives the end position).
TextPosition positionOfOffset(std::string_view text, size_t offset);

class JsonDocument;

class JsonLocator {
 public:
  // Parses `text` (without a depth limit) and keeps a view: `text` must outlive the locator.
  explicit JsonLocator(std::string_view text);

  enum class Part { Value, Key };
  struct Location {
    TextPosition position;
    size_t offset = 0;
    bool exact = false;             // false: the pointer does not exist; this is its deepest existing ancestor
    std::string foundPointer;       // the pointer actually located (the pointer itself when exact)
  };
  // Where the value at `pointer` starts (Part::Value), or, for an object member, where its key
  // starts (Part::Key; for an array element or the root both are the same). "" is the root.
  Location locate(std::string_view pointer, Part part = Part::Value) const;

  struct Duplicate {
    std::string pointer;  // of the second occurrence
    TextPosition position;  // of its key
  };
  // The first key that occurs twice in one object, in text order.
  std::optional<Duplicate> firstDuplicateKey() const;

  struct Number {
    std::string pointer;
    TextPosition position;
    std::string literal;
  };
  // The first number literal that does not fit a double (e.g. 1e999), where it stopped the parse.
  std::optional<Number> firstOverflowingNumber() const;

 private:
  std::shared_ptr<const JsonDocument> doc_;
};

// RFC 6901 helpers: "/a~1b" ↔ tokens, and appending one token to a pointer.
std::string jsonPointerAppend(std::string_view pointer, std::string_view token);
std::string jsonPointerAppend(std::string_view pointer, size_t index);

}  // namespace spectral
