#include "input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>

namespace spectral {

namespace {

std::string sizeText(std::uintmax_t bytes) {
  if (bytes % (std::uintmax_t{1} << 20) == 0) return fmt::format("{} MiB", bytes >> 20);
  return fmt::format("{} bytes", bytes);
}

[[noreturn]] void tooLarge(std::uintmax_t maxBytes) {
  throw InputFileError(InputFileError::Kind::TooLarge,
                       fmt::format("it is larger than {}, the limit for an input file", sizeText(maxBytes)));
}

}  // namespace

void checkInputFile(const std::string& path, std::uintmax_t maxBytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    const int err = ec ? ec.value() : ENOENT;
    throw InputFileError(InputFileError::Kind::CannotOpen, std::strerror(err));
  }
  if (fs::is_directory(st)) throw InputFileError(InputFileError::Kind::NotRegular, "it is a directory");
  if (!fs::is_regular_file(st))
    throw InputFileError(InputFileError::Kind::NotRegular, "it is not a regular file (a device, a pipe or a socket)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > maxBytes) tooLarge(maxBytes);
}

std::string readInputFile(const std::string& path, std::uintmax_t maxBytes) {
  checkInputFile(path, maxBytes);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputFileError(InputFileError::Kind::CannotOpen, errno ? std::strerror(errno) : "cannot open it");
  std::string text;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > maxBytes) tooLarge(maxBytes);  // it grew since checkInputFile
  }
  if (in.bad()) throw InputFileError(InputFileError::Kind::ReadError, "read error");
  return text;
}

}  // namespace spectral
