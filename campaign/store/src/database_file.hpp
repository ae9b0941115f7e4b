#pragma once
// The results database as a file, before SQLite opens it: what a writer may do to the path it is
// given (a directory is refused; --force deletes only fdibench results, and only once a new file
// is known to be creatable beside it), and the lock that keeps a second writer out.
#include <string>

namespace fdi::database_file {

// Throws StoreError when `path` exists and is not a regular file (a directory given as --db).
void check_is_file_path(const std::string& path);

// Whether `path` is an fdibench results database: SQLite, with the campaign record. Else false,
// and `why` says what it is instead.
bool is_results_database(const std::string& path, std::string& why);

// --force: removes the results database at `path` with its -wal and -shm files. Throws StoreError,
// having removed nothing, when it is not fdibench results, when another process writes it, or when
// no file can be created in its directory (the new database could not be written).
void remove_results_database(const std::string& path);

// Removes the database files at `path` (it, -wal, -shm) without any check: for a file this process
// made and failed to finish (merge's partial output).
void remove_database_files(const std::string& path) noexcept;

// An exclusive advisory lock (flock) on the database file for as long as a store writes to it: a
// second `fdibench run` or `merge` on the same file is refused instead of interleaving its
// transactions with the first one's. The kernel drops it when the process ends, a SIGKILL
// included, so that --resume after a kill finds the file free. (flock locks are apart from the
// POSIX locks SQLite takes; this descriptor is closed only after SQLite has closed the file, since
// closing any descriptor of a file drops the process's POSIX locks on it.)
class WriterLock {
 public:
  // Opens (creating it when absent: an empty file is an empty SQLite database) and locks `path`.
  // Throws StoreError when the file cannot be created or another process holds the lock.
  explicit WriterLock(const std::string& path);
  ~WriterLock();
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace fdi::database_file
