// Text files written whole or not at all, through spectral/io/atomic_write.h.
#pragma once
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace spectral::compare {

// Writes a file whole or not at all (writeAtomically: a temporary beside it, then a rename).
// Creates parent folders. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// The same for several files: each is written to its temporary, and the renames happen only once
// every temporary was written (the files nest in writeAtomically calls, the last renamed first),
// so a failure to write any of them leaves none. Only a failing rename itself, after the later
// files were renamed, could leave those in place.
void writeFilesAtomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace spectral::compare
