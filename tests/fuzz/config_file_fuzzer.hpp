#pragma once
// One fuzz target per file type: the fuzzer's bytes become the text of tests/data/fuzz/NAME
// among the repository's files (repository_files.hpp), and the file type's loader reads it.
// A ConfigError is the expected end of a bad input (a located message); anything else escapes
// and is a finding: another exception ends in std::terminate, which libFuzzer reports as a crash,
// as it does a sanitizer report; a loader that runs too long is a hang (run.sh's -timeout).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fdi/parsing/config_error.hpp"
#include "repository_files.hpp"

namespace fdi::fuzz {

template <class Loader>
int fuzz_config_file(const std::uint8_t* data, std::size_t size, const std::string& name, Loader load) {
  SourceFiles& files = repository_files();
  const std::string path = fuzzed_path(name);
  files[path].assign(reinterpret_cast<const char*>(data), size);
  const StoredFilesScope scope(files);
  try {
    load(path);
  } catch (const ConfigError& e) {
    // A located message: file, line, what was expected. The loader must say where.
    if (e.file().empty() || e.message().empty()) __builtin_trap();
  }
  return 0;
}

}  // namespace fdi::fuzz
