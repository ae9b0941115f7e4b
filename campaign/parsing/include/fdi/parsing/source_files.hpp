#pragma once
// Where the loaders read the files of a campaign: from the disk, or, inside a StoredFilesScope,
// from the texts a results database stored with its runs (fdibench replay, from any directory and
// after a file changed on disk). Every loader reads through read_source_file, so none of them
// needs to know which.
#include <map>
#include <string>

namespace fdi {

// A file's path as the loaders name it (the campaign's path joined with the relative names its
// files give) -> its text.
using SourceFiles = std::map<std::string, std::string>;

// The text of `path`: from the StoredFilesScope active on this thread, else from the disk.
// Throws ConfigError(path, ...): "cannot open the file", "not a regular file", or "not among the
// files stored in the results database".
std::string read_source_file(const std::string& path);
// Whether read_source_file(path) finds a file: stored, or a regular file on disk.
bool source_file_exists(const std::string& path);

// While it lives, read_source_file on this thread reads `files` only, never the disk (a scope on
// the stack of the one call that loads a stored campaign: nothing global outlives it).
class StoredFilesScope {
 public:
  explicit StoredFilesScope(const SourceFiles& files);
  ~StoredFilesScope();
  StoredFilesScope(const StoredFilesScope&) = delete;
  StoredFilesScope& operator=(const StoredFilesScope&) = delete;

 private:
  const SourceFiles* previous_;
};

}  // namespace fdi
