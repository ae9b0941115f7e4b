#include "repository_files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace fdi::fuzz {
namespace {

namespace fs = std::filesystem;

std::string read_whole(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("fuzz: cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void add_tree(SourceFiles& files, const fs::path& root, const std::string& folder) {
  for (const auto& e : fs::recursive_directory_iterator(root / folder)) {
    if (!e.is_regular_file()) continue;
    const std::string key = fs::relative(e.path(), root).generic_string();
    files[key] = read_whole(e.path());
  }
}

SourceFiles load() {
  const fs::path root(FDI_SOURCE_DIR);
  SourceFiles files;
  add_tree(files, root, "scenarios");
  add_tree(files, root, "tests/data");
  SourceFiles aliases;
  for (const auto& [key, text] : files)
    if (key.rfind("scenarios/", 0) == 0) aliases.emplace("tests/data/" + key.substr(10), text);
  files.insert(aliases.begin(), aliases.end());  // a real tests/data file keeps its own key
  return files;
}

}  // namespace

SourceFiles& repository_files() {
  static SourceFiles files = load();
  return files;
}

std::string fuzzed_path(const std::string& name) { return "tests/data/fuzz/" + name; }

}  // namespace fdi::fuzz
