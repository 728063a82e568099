// Atomic output (a run never loses finished work): the content goes to a temporary file in
// the same folder, is flushed and fsync'ed, then renamed over the target. A reader sees
// either the old file or the complete new one, never half of it.
#pragma once

#include <string>
#include <string_view>

namespace claydem::engine {

// Throws std::runtime_error naming the path and the OS error (full disk, no permission);
// the target is then left as it was and the temporary file is removed.
void writeFileAtomically(const std::string& path, std::string_view content);

// Creates the folder and its parents if needed; throws std::runtime_error if that fails or
// the path exists and is not a folder.
void ensureDirectory(const std::string& path);

}  // namespace claydem::engine
