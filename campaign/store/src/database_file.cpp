#include "database_file.hpp"

#include <fcntl.h>
#include <sqlite3.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "fdi/store/results_store.hpp"

namespace fdi::database_file {
namespace fs = std::filesystem;

void check_is_file_path(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st) || fs::is_regular_file(st)) return;
  if (fs::is_directory(st)) {
    throw StoreError(fmt::format("{} is a directory, not a results database: name the database file (e.g. {}/NAME.db)",
                                 path, fs::path(path).lexically_normal().string()));
  }
  throw StoreError(fmt::format("{} is not a regular file, not a results database", path));
}

bool is_results_database(const std::string& path, std::string& why) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    why = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    return false;
  }
  sqlite3_stmt* s = nullptr;
  bool ok = false;
  if (sqlite3_prepare_v2(db, "SELECT 1 FROM campaign WHERE key = 'hash'", -1, &s, nullptr) != SQLITE_OK) {
    const std::string err = sqlite3_errmsg(db);
    why = err.find("not a database") != std::string::npos ? "the file is not SQLite"
          : err.find("no such table") != std::string::npos ? "a SQLite database without fdibench's campaign record"
                                                            : err;
  } else {
    ok = sqlite3_step(s) == SQLITE_ROW;
    if (!ok) why = "a SQLite database without fdibench's campaign record";
  }
  sqlite3_finalize(s);
  sqlite3_close(db);
  return ok;
}

namespace {

// Creates and removes one file beside `path`: throws StoreError when the directory takes none.
void check_directory_writable(const std::string& path) {
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  std::string probe = (dir / ".fdibench-write-test-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    throw StoreError(fmt::format("{}: cannot create a file in {} ({}); nothing was removed", path, dir.string(),
                                 std::strerror(errno)));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void remove_results_database(const std::string& path) {
  check_is_file_path(path);
  if (!fs::exists(path)) return;
  std::string why;
  if (!is_results_database(path, why)) {
    throw StoreError(fmt::format(
        "{} is not an fdibench results database ({}): --force deletes only those; nothing was removed. "
        "Choose another --db",
        path, why));
  }
  {
    const WriterLock in_use(path);  // throws when another process writes it
    check_directory_writable(path);
  }
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix);
}

void remove_database_files(const std::string& path) noexcept {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path + suffix, ec);
}

WriterLock::WriterLock(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw StoreError(fmt::format("{}: cannot create or open the results database for writing: {}", path,
                                 std::strerror(errno)));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      throw StoreError(fmt::format(
          "{} is being written by another fdibench process (a run, --resume or merge): wait for it to end, or "
          "use another --db",
          path));
    }
    throw StoreError(fmt::format("{}: cannot lock the results database: {}", path, std::strerror(err)));
  }
}

WriterLock::~WriterLock() {
  if (fd_ >= 0) ::close(fd_);  // the lock goes with the descriptor
}

}  // namespace fdi::database_file
