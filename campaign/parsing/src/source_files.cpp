#include "fdi/parsing/source_files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fdi/parsing/config_error.hpp"

namespace fdi {
namespace {

thread_local const SourceFiles* t_stored = nullptr;

}  // namespace

std::string read_source_file(const std::string& path) {
  if (t_stored) {
    const auto it = t_stored->find(path);
    if (it == t_stored->end()) throw ConfigError(path, 0, 0, "", "not among the files stored in the results database");
    return it->second;
  }
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw ConfigError(path, 0, 0, "", "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, 0, "", "cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool source_file_exists(const std::string& path) {
  if (t_stored) return t_stored->count(path) > 0;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

StoredFilesScope::StoredFilesScope(const SourceFiles& files) : previous_(t_stored) { t_stored = &files; }
StoredFilesScope::~StoredFilesScope() { t_stored = previous_; }

}  // namespace fdi
