// Atomic output (a run never loses finished work): the content goes to a temporary file in
// the same folder, is written, fsync'ed and closed, then renamed over the target, and the
// folder is fsync'ed. A reader sees either the old file or the complete new one, never half
// of it. Every failing call (open, write, fsync, close, rename, the folder's fsync) is
// reported with the path and the OS error; the target is then left as it was and the
// temporary file is removed.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace claydem::engine {

// A file or folder of the run could not be written (full disk, no permission, file too
// large). `claydem run` exits with status 4 on it (docs/checkpoints.md).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws OutputError naming the path and the OS error.
void writeFileAtomically(const std::string& path, std::string_view content);

// The two halves of writeFileAtomically, for a caller that renames other files in between
// (the checkpoint rotation): writes `content` to a temporary file next to `path`, fsync'ed
// and closed, and returns its name; then renameDurably(temporary, path) puts it in place.
// On failure both throw OutputError and remove the temporary file.
std::string writeTemporaryFile(const std::string& path, std::string_view content);
void renameDurably(const std::string& from, const std::string& to);

// The name writeTemporaryFile uses for `path` ("<path>.tmp.<pid>"); true if `name` looks like
// one (a leftover of a killed run: "<anything>.tmp.<digits>").
std::string temporaryNameFor(const std::string& path);
bool isTemporaryName(std::string_view name);

// Creates the folder and its parents if needed; throws OutputError if that fails or the
// path exists and is not a folder.
void ensureDirectory(const std::string& path);

}  // namespace claydem::engine
