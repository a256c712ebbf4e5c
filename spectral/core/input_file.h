// Reading a file a user named (a scene, a CSV spectrum, an IES or OBJ file): only regular files,
// and only up to a size limit, so that /dev/zero, a FIFO or a runaway file is refused at once
// instead of being read for ever.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace spectral {

// The limit for a scene file and every text file it names (FORMAT.md, "General rules").
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{256} << 20;  // 256 MiB

// what() is the reason alone ("it is a directory", "No such file or directory", ...): callers
// put the file's name and kind in front.
class InputFileError : public std::runtime_error {
 public:
  enum class Kind {
    CannotOpen,  // missing, unreadable: the system's reason
    NotRegular,  // a directory, device, FIFO or socket
    TooLarge,    // more than the limit
    ReadError,
  };
  InputFileError(Kind kind, const std::string& reason) : std::runtime_error(reason), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// Throws InputFileError unless `path` is a regular file of at most `maxBytes` (it does not open it).
void checkInputFile(const std::string& path, std::uintmax_t maxBytes = kMaxInputFileBytes);

// The whole file, after checkInputFile; never reads more than `maxBytes` + 1 bytes.
std::string readInputFile(const std::string& path, std::uintmax_t maxBytes = kMaxInputFileBytes);

}  // namespace spectral
