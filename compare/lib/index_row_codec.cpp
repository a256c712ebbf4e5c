#include "index_row_codec.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace spectral::compare {
namespace {

void putString(std::string& out, const std::string& s) {
  const auto n = static_cast<std::uint32_t>(s.size());
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out += s;
}

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

class Reader {
 public:
  explicit Reader(const std::string& b) : b_(b) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s = b_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool atEnd() const { return at_ == b_.size(); }

 private:
  void need(size_t n) const {
    if (b_.size() - at_ < n) throw std::runtime_error("index row: the bytes end early (not an encoded row)");
  }
  const std::string& b_;
  size_t at_ = 0;
};

}  // namespace

std::string encodeIndexRow(const IndexRow& r) {
  std::string out;
  putString(out, r.name);
  putString(out, r.href);
  put(out, static_cast<std::int32_t>(r.status));
  putString(out, r.message);
  putString(out, r.reference);
  for (double v : {r.meanDeltaE, r.p99DeltaE, r.maxDeltaE, r.fractionOver, r.threshold, r.psnr, r.ssim, r.relMse,
                   r.secondsTest, r.secondsReference})
    put(out, v);
  return out;
}

IndexRow decodeIndexRow(const std::string& bytes) {
  Reader in(bytes);
  IndexRow r;
  r.name = in.string();
  r.href = in.string();
  r.status = static_cast<RowStatus>(in.get<std::int32_t>());
  r.message = in.string();
  r.reference = in.string();
  for (double* v : {&r.meanDeltaE, &r.p99DeltaE, &r.maxDeltaE, &r.fractionOver, &r.threshold, &r.psnr, &r.ssim, &r.relMse,
                    &r.secondsTest, &r.secondsReference})
    *v = in.get<double>();
  if (!in.atEnd()) throw std::runtime_error("index row: bytes left over (not an encoded row)");
  return r;
}

std::string encodeIndexRows(const std::vector<IndexRow>& rows) {
  std::string out;
  put(out, static_cast<std::uint32_t>(rows.size()));
  for (const auto& r : rows) putString(out, encodeIndexRow(r));
  return out;
}

std::vector<IndexRow> decodeIndexRows(const std::string& bytes) {
  Reader in(bytes);
  const auto n = in.get<std::uint32_t>();
  std::vector<IndexRow> rows;
  for (std::uint32_t i = 0; i < n; ++i) rows.push_back(decodeIndexRow(in.string()));
  if (!in.atEnd()) throw std::runtime_error("index rows: bytes left over (not encoded rows)");
  return rows;
}

}  // namespace spectral::compare
