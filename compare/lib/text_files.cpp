#include "text_files.h"

#include <fstream>
#include <stdexcept>

#include "spectral/io/atomic_write.h"

namespace spectral::compare {
namespace {

void writeText(const std::string& path, std::string_view content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.close();
  if (!out) throw std::runtime_error("the write failed");
}

void writeFrom(const std::vector<std::pair<std::filesystem::path, std::string>>& files, size_t i) {
  if (i == files.size()) return;
  writeAtomically(files[i].first.string(), [&](const std::string& temp) {
    writeText(temp, files[i].second);
    writeFrom(files, i + 1);  // the later files are renamed before this one
  });
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  writeAtomically(path.string(), [&](const std::string& temp) { writeText(temp, content); });
}

void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  writeFrom(files, 0);
}

}  // namespace spectral::compare
