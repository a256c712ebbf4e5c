#include "json_locator.h"

#include "json_document.h"

namespace spectral {

TextPosition positionOfOffset(std::string_view text, size_t offset) {
  TextPosition p;
  const size_t end = offset < text.size() ? offset : text.size();
  for (size_t i = 0; i < end; ++i) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((b & 0xC0) != 0x80) {  // not a UTF-8 continuation byte
      ++p.column;
    }
  }
  return p;
}

std::string jsonPointerAppend(std::string_view pointer, std::string_view token) {
  std::string r(pointer);
  r += '/';
  for (char c : token) {
    if (c == '~')
      r += "~0";
    else if (c == '/')
      r += "~1";
    else
      r += c;
  }
  return r;
}

std::string jsonPointerAppend(std::string_view pointer, size_t index) {
  return std::string(pointer) + '/' + std::to_string(index);
}

JsonLocator::JsonLocator(std::string_view text)
    : doc_(std::make_shared<const JsonDocument>(JsonDocument::parse(text))) {}

JsonLocator::Location JsonLocator::locate(std::string_view pointer, Part part) const { return doc_->locate(pointer, part); }

std::optional<JsonLocator::Duplicate> JsonLocator::firstDuplicateKey() const { return doc_->firstDuplicateKey(); }

std::optional<JsonLocator::Number> JsonLocator::firstOverflowingNumber() const {
  const auto& p = doc_->problem();
  if (!p || p->kind != JsonProblem::Kind::Overflow) return std::nullopt;
  return Number{p->pointer, positionOfOffset(doc_->text(), p->offset), p->message};
}

}  // namespace spectral
