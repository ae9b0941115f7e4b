#pragma once
// The repository's scenario and test-data files as the loaders see them inside a StoredFilesScope,
// so that a fuzzed file's references (an aircraft, a fault file, a CSV) resolve to real files and
// the loader goes past them into the checks, while nothing is ever read from the disk after start.
#include <string>

#include "fdi/parsing/source_files.hpp"

namespace fdi::fuzz {

// Every file under scenarios/ and tests/data/, keyed by its path from the repository's root
// ("scenarios/aircraft/b747.yaml"). Each scenario file is also keyed as if it lay under tests/data/
// ("tests/data/aircraft/b747.yaml"): a fuzzed file is named tests/data/fuzz/NAME.yaml, where both
// the bad-file corpora's references (../../../scenarios/...) and the scenario files' own
// (../aircraft/...) resolve. Read once, on first use; a target sets its fuzzed file's text in it
// before each input (one map, not a copy of 2 MB per input).
SourceFiles& repository_files();

// Where a fuzzed file lies, as the loaders name it: "tests/data/fuzz/" + name.
std::string fuzzed_path(const std::string& name);

}  // namespace fdi::fuzz
