#include "json_document.h"

#include <cstdlib>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <unordered_set>

namespace spectral {

namespace {

// A char iterator over the text that tells how far nlohmann's lexer has read: the lexer takes one
// byte per step and never backs up in its input (its one-byte look-ahead after a number is kept
// inside the lexer), so `*readTo` is the end of the last token read, plus that look-ahead byte.
class CountingIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, const char** readTo) : p_(p), readTo_(readTo) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    *readTo_ = ++p_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char** readTo_;
};

bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

// The SAX handler: builds the value as nlohmann's own DOM parser would, and records a Node per
// value. An event comes right after the lexer has read the value's token, so where the token
// starts follows from how far the lexer has read and what the token is.
class JsonRecorder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  JsonRecorder(JsonDocument& doc, const char* const& readTo, size_t maxDepth)
      : doc_(doc), text_(doc.text_), readTo_(readTo), maxDepth_(maxDepth) {}

  bool null() { return value(Json(nullptr), read() - 4); }
  // Each value below is kept only outside a cut-off part (skipped_ > 0: inside one).
  bool boolean(bool b) { return value(Json(b), read() - (b ? 4 : 5)); }
  bool number_integer(number_integer_t v) { return value(Json(v), integerStart()); }
  bool number_unsigned(number_unsigned_t v) { return value(Json(v), integerStart()); }
  bool number_float(number_float_t v, const string_t& literal) { return value(Json(v), numberEnd() - literal.size()); }
  bool string(string_t& s) { return value(Json(std::move(s)), stringStart()); }
  bool binary(binary_t& b) { return value(Json(Json::binary(std::move(b))), read()); }  // not in JSON text

  bool start_object(size_t) { return open(Json::object()); }
  bool start_array(size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& k) {
    if (skipped_ > 0) return true;
    Frame& f = frames_.back();
    keyOffset_ = stringStart();
    const bool duplicate = !f.keys.insert(k).second;
    auto& members = f.json->get_ref<Json::object_t&>();
    members.emplace_back(std::move(k), Json());  // keys are checked for duplicates just above
    if (duplicate && !doc_.duplicate_)
      doc_.duplicate_ = JsonLocator::Duplicate{pointer(false), positionOfOffset(text_, keyOffset_)};
    return true;
  }

  bool parse_error(size_t position, const std::string& lastToken, const Json::exception& e) {
    JsonProblem p;
    if (e.id == 406) {  // out_of_range: a number overflow; lastToken is the literal
      p.kind = JsonProblem::Kind::Overflow;
      p.offset = numberEnd() - lastToken.size();
      p.pointer = skipped_ > 0 ? doc_.tooDeep_->pointer : pointer(true);  // the nearest kept value
      p.message = lastToken;
    } else {
      p.kind = JsonProblem::Kind::Syntax;
      p.offset = position > 0 ? position - 1 : 0;  // `position` counts the bytes read
      p.message = e.what();
    }
    doc_.problem_ = std::move(p);
    return false;
  }

  // After a parse that stopped early: containers still open end with the last node.
  void closeAll() {
    for (const Frame& f : frames_) doc_.nodes_[f.node].next = static_cast<uint32_t>(doc_.nodes_.size());
    frames_.clear();
  }

 private:
  struct Frame {
    Json* json;
    size_t node;
    std::unordered_set<std::string> keys;  // of an object, to find duplicates
  };

  size_t read() const { return static_cast<size_t>(readTo_ - text_.data()); }

  // A number token is followed by the byte the lexer looked at to see it end, unless the text
  // ends with the number.
  size_t numberEnd() const {
    const size_t r = read();
    return r == text_.size() && r > 0 && isDigit(text_[r - 1]) ? r : r - 1;
  }
  size_t integerStart() const {
    size_t s = numberEnd();
    while (s > 0 && isDigit(text_[s - 1])) --s;
    if (s > 0 && text_[s - 1] == '-') --s;
    return s;
  }
  // The opening quote of the string token that ends at the last byte read: the nearest quote
  // before it that is not escaped (preceded by an even number of backslashes).
  size_t stringStart() const {
    size_t i = read() - 1;
    while (i > 0) {
      --i;
      if (text_[i] != '"') continue;
      size_t backslashes = 0;
      while (backslashes < i && text_[i - 1 - backslashes] == '\\') ++backslashes;
      if (backslashes % 2 == 0) return i;
    }
    return 0;
  }

  // The pointer of the innermost value: the last member or element of each open container, or,
  // with `pending`, the array element about to be added.
  std::string pointer(bool pending) const {
    std::string p;
    for (size_t i = 0; i < frames_.size(); ++i) {
      const Json& c = *frames_[i].json;
      if (c.is_object()) {
        p = jsonPointerAppend(p, c.get_ref<const Json::object_t&>().back().first);
      } else {
        const bool last = i + 1 == frames_.size();
        p = jsonPointerAppend(p, c.size() - (pending && last ? 0 : 1));
      }
    }
    return p;
  }

  // Places a new value (its token starting at `start`) and records its node.
  Json* place(Json&& v, size_t start) {
    size_t key = start;
    Json* slot = nullptr;
    if (frames_.empty()) {
      slot = &doc_.root_;
    } else if (frames_.back().json->is_object()) {
      slot = &frames_.back().json->get_ref<Json::object_t&>().back().second;
      key = keyOffset_;
    } else {
      auto& elements = frames_.back().json->get_ref<Json::array_t&>();
      elements.emplace_back();
      slot = &elements.back();
    }
    *slot = std::move(v);
    doc_.nodes_.push_back({static_cast<uint32_t>(start), static_cast<uint32_t>(key), 0});
    return slot;
  }

  bool value(Json&& v, size_t start) {
    if (skipped_ > 0) return true;
    place(std::move(v), start);
    doc_.nodes_.back().next = static_cast<uint32_t>(doc_.nodes_.size());
    return true;
  }

  bool open(Json&& container) {
    if (skipped_ > 0) {
      ++skipped_;
      return true;
    }
    const size_t start = read() - 1;  // the '{' or '[' just read
    if (maxDepth_ > 0 && frames_.size() >= maxDepth_) {
      if (!doc_.tooDeep_) doc_.tooDeep_ = JsonProblem{JsonProblem::Kind::TooDeep, start, pointer(true), ""};
      value(Json(nullptr), start);  // stands for the cut-off container
      skipped_ = 1;
      return true;
    }
    Json* slot = place(std::move(container), start);
    frames_.push_back({slot, doc_.nodes_.size() - 1, {}});
    return true;
  }

  bool close() {
    if (skipped_ > 0) {
      --skipped_;
      return true;
    }
    doc_.nodes_[frames_.back().node].next = static_cast<uint32_t>(doc_.nodes_.size());
    frames_.pop_back();
    return true;
  }

  JsonDocument& doc_;
  std::string_view text_;
  const char* const& readTo_;
  size_t maxDepth_;
  std::vector<Frame> frames_;
  size_t keyOffset_ = 0;  // of the member whose value comes next
  size_t skipped_ = 0;    // depth inside a cut-off container
};

JsonDocument JsonDocument::parse(std::string_view text, size_t maxDepth) {
  if (text.size() >= std::numeric_limits<uint32_t>::max())
    throw std::length_error("JSON text of 4 GiB or more: offsets would not fit");
  JsonDocument doc;
  doc.text_ = text;
  const char* readTo = text.data();
  JsonRecorder recorder(doc, readTo, maxDepth);
  const bool ok = Json::sax_parse(CountingIterator(text.data(), &readTo), CountingIterator(text.data() + text.size(), &readTo),
                                  &recorder, Json::input_format_t::json, /*strict=*/true, /*ignore_comments=*/true);
  if (!ok) recorder.closeAll();
  if (!ok && !doc.problem_) doc.problem_ = JsonProblem{JsonProblem::Kind::Syntax, 0, "", "the parser stopped"};
  // nlohmann takes a NUL byte for the end of the text: after a complete value, what follows it
  // would be ignored; inside one, it is reported as an unexpected end. Either way it is the NUL.
  const size_t nul = text.find('\0');
  if (nul != std::string_view::npos && (!doc.problem_ || doc.problem_->offset >= nul))
    doc.problem_ = JsonProblem{JsonProblem::Kind::NulByte, nul, "", ""};
  return doc;
}

namespace {

// Splits an RFC 6901 pointer into unescaped tokens.
std::vector<std::string> pointerTokens(std::string_view p) {
  std::vector<std::string> out;
  if (p.empty()) return out;
  size_t i = p[0] == '/' ? 1 : 0;
  std::string cur;
  for (; i <= p.size(); ++i) {
    if (i == p.size() || p[i] == '/') {
      out.push_back(cur);
      cur.clear();
    } else if (p[i] == '~' && i + 1 < p.size() && (p[i + 1] == '0' || p[i + 1] == '1')) {
      cur += p[i + 1] == '0' ? '~' : '/';
      ++i;
    } else {
      cur += p[i];
    }
  }
  return out;
}

// The position of member `token` in an object, or of element `token` in an array.
std::optional<size_t> childIndex(const Json& j, const std::string& token) {
  if (j.is_object()) {
    size_t k = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++k)
      if (it.key() == token) return k;
  } else if (j.is_array() && !token.empty() && token[0] != '-') {
    char* end = nullptr;
    const unsigned long long i = std::strtoull(token.c_str(), &end, 10);
    if (*end == '\0' && i < j.size()) return static_cast<size_t>(i);
  }
  return std::nullopt;
}

}  // namespace

JsonLocator::Location JsonDocument::locate(std::string_view pointer, JsonLocator::Part part) const {
  JsonLocator::Location loc;
  if (nodes_.empty()) {
    loc.exact = pointer.empty();
    loc.position = positionOfOffset(text_, 0);
    return loc;
  }
  size_t node = 0;
  const Json* j = &root_;
  size_t matched = 0;
  const auto tokens = pointerTokens(pointer);
  for (; matched < tokens.size(); ++matched) {
    const auto k = childIndex(*j, tokens[matched]);
    if (!k) break;
    size_t child = node + 1;
    for (size_t i = 0; i < *k; ++i) child = nodes_[child].next;
    node = child;
    j = &(j->is_object() ? *std::next(j->begin(), static_cast<std::ptrdiff_t>(*k)) : (*j)[*k]);
    loc.foundPointer = jsonPointerAppend(loc.foundPointer, tokens[matched]);
  }
  loc.exact = matched == tokens.size();
  loc.offset = loc.exact && part == JsonLocator::Part::Key ? nodes_[node].key : nodes_[node].value;
  loc.position = positionOfOffset(text_, loc.offset);
  return loc;
}

}  // namespace spectral
