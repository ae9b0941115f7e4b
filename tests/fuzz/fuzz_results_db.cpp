// Fuzz target: a results database file as the reading commands meet it: fdibench list (the
// campaign record, the digest, every run), report (the detection and estimation tables, the
// failures first), tune (the threshold sweep) and merge (into a new database, then read back).
// The fuzzer's bytes are the file; a StoreError (or TuneError, a request the database cannot
// answer) is the expected end of a bad one. The file is written under /dev/shm when it exists: a
// write and an open per input, on memory.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fdi/analysis/failure_summary.hpp"
#include "fdi/analysis/table_writers.hpp"
#include "fdi/store/report.hpp"
#include "fdi/store/results_store.hpp"
#include "fdi/store/tuning_runs.hpp"

namespace {

namespace fs = std::filesystem;

// Made once, removed when the fuzzer exits (a crash leaves it, with its input beside the
// finding). Never destroyed before that: the exit handler still reads it.
const fs::path& work_dir() {
  static const fs::path* dir = [] {
    const std::string base = fs::is_directory("/dev/shm") ? "/dev/shm" : fs::temp_directory_path().string();
    std::string pattern = base + "/fdibench-fuzz-db-XXXXXX";
    if (!mkdtemp(pattern.data())) std::abort();
    auto* p = new fs::path(pattern);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(work_dir(), ec);
    });
    return p;
  }();
  return *dir;
}

void remove_database(const fs::path& p) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal", ".partial"}) fs::remove(p.string() + suffix);
}

void read_as_the_commands_do(const std::string& path) {
  const fdi::ResultsStore store(path, fdi::ResultsStore::Mode::read);
  (void)store.finished_at();
  (void)store.results_digest();
  store.for_each_run([](const fdi::StoredRun&) {}, false);
  fdi::failure_summary_markdown(fdi::failure_summary(store));
  (void)fdi::write_table(fdi::report_rows(store), fdi::TableFormat::markdown);
  (void)fdi::write_table(fdi::report_rows(store, true), fdi::TableFormat::json);
  (void)fdi::estimation_records(store);
  try {
    (void)fdi::tune_store(store, {});
  } catch (const fdi::TuneError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path in = work_dir() / "in.db", out = work_dir() / "merged.db";
  remove_database(in);
  remove_database(out);
  {
    std::ofstream f(in, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    read_as_the_commands_do(in.string());
    fdi::merge_results(out.string(), {in.string()});
    read_as_the_commands_do(out.string());
  } catch (const fdi::StoreError&) {
  }
  return 0;
}
