// Crash-safe output: a file is written to a temporary sibling, flushed, fsync'ed and renamed over its target,
// so a reader (or a restart after a crash) sees either the complete old file or the complete new one, never a
// torn one. staged_directory does the same for a directory of files (one frame set, one result folder).
#pragma once

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <string>
#include <system_error>
#include <utility>

#include "gelmech/core/error.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/syscall.h>
#endif
#define GELMECH_IO_POSIX 1
#else
#include <process.h>  // _getpid
#define GELMECH_IO_POSIX 0
#endif

namespace gelmech::io {

namespace detail {

inline long process_id() noexcept {
#if GELMECH_IO_POSIX
  return static_cast<long>(::getpid());
#else
  return static_cast<long>(::_getpid());
#endif
}

/// 'path' for messages (appended piecewise: GCC 12 warns falsely, -Wrestrict, about "'" + s + "'").
inline std::string quoted(const std::filesystem::path& p) {
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

[[noreturn]] inline void throw_io(const char* where, const std::string& what) {
  throw gelmech::runtime_error(std::string(where) + ": " + what);
}

/// fsync of a file or directory by path; false (errno set) on failure. A no-op returning true off POSIX.
inline bool fsync_path(const std::filesystem::path& p, bool directory) noexcept {
#if GELMECH_IO_POSIX
  const int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) return false;
  int rc;
  do rc = ::fsync(fd);
  while (rc != 0 && errno == EINTR);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  // Some file systems cannot fsync a directory (EINVAL); the rename is then as durable as they make it.
  return rc == 0 || (directory && (errno == EINVAL || errno == EROFS));
#else
  (void)p;
  (void)directory;
  return true;
#endif
}

inline std::filesystem::path parent_or_dot(const std::filesystem::path& p) {
  const auto parent = p.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

/// Creates a new, empty file that did not exist (O_EXCL), so two writers never share a temporary.
inline bool create_exclusive(const std::filesystem::path& p) noexcept {
#if GELMECH_IO_POSIX
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
  if (fd < 0) return false;
  ::close(fd);
  return true;
#else
  std::error_code ec;
  if (std::filesystem::exists(p, ec)) return false;
  std::ofstream f(p, std::ios::binary);
  return static_cast<bool>(f);
#endif
}

inline std::atomic<unsigned long>& temp_counter() noexcept {
  static std::atomic<unsigned long> n{0};
  return n;
}

/// Removes a path and everything below it, ignoring errors (used on failure paths only).
inline void remove_quietly(const std::filesystem::path& p) noexcept {
  std::error_code ec;
  std::filesystem::remove_all(p, ec);
}

/// Atomically exchanges two existing paths (Linux renameat2 RENAME_EXCHANGE). False when the kernel or the
/// file system cannot, so the caller falls back to two renames.
inline bool exchange_paths(const std::filesystem::path& a, const std::filesystem::path& b) noexcept {
#if defined(__linux__) && defined(SYS_renameat2) && defined(AT_FDCWD)
  constexpr unsigned int rename_exchange = 1u << 1;  // RENAME_EXCHANGE of <linux/fs.h>
  return ::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), rename_exchange) == 0;
#else
  (void)a;
  (void)b;
  return false;
#endif
}

}  // namespace detail

/// Writes `path` atomically: `write` fills a stream on a temporary file `.<name>.tmp-<pid>-<n>` in the same
/// directory (hidden, so that a wildcard such as `frame.*.dump` in OVITO never matches it); the stream is
/// checked, flushed, closed and fsync'ed, then renamed over `path` and the directory fsync'ed. If `write`
/// throws, or any step fails, the temporary is removed, `path` keeps its previous content (or stays absent),
/// and gelmech::runtime_error naming `path` is thrown (a writer's own exception is rethrown unchanged).
/// The new file gets default permissions (0666 & ~umask); a symbolic link at `path` is replaced, not followed.
inline void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  constexpr const char* where = "gelmech::io::write_file_atomically";
  if (path.empty() || !path.has_filename()) detail::throw_io(where, "path " + detail::quoted(path) + " names no file");
  if (!write) detail::throw_io(where, "no writer given for " + detail::quoted(path));
  const fs::path dir = detail::parent_or_dot(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    detail::throw_io(where, "cannot write " + detail::quoted(path) + ": directory " + detail::quoted(dir) +
                                " does not exist");
  if (fs::is_directory(path, ec)) detail::throw_io(where, "cannot write " + detail::quoted(path) + ": it is a directory");

  fs::path tmp;
  for (int attempt = 0;; ++attempt) {  // a stale temporary of a dead process with our pid only costs a retry
    std::string name(1, '.');  // built piecewise, see quoted()
    name += path.filename().string();
    name += ".tmp-" + std::to_string(detail::process_id()) + "-" + std::to_string(detail::temp_counter().fetch_add(1));
    tmp = dir / name;
    if (detail::create_exclusive(tmp)) break;
    if (attempt == 100 || errno != EEXIST)
      detail::throw_io(where, "cannot create a temporary file beside " + detail::quoted(path) + ": " +
                                  std::strerror(errno));
  }
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) detail::throw_io(where, "cannot open a temporary file for " + detail::quoted(path));
      out.exceptions(std::ios::goodbit);  // failures are detected from the state below, not by exceptions
      write(out);
      out.flush();
      if (!out) detail::throw_io(where, "writing " + detail::quoted(path) + " failed (disk full or I/O error)");
      out.close();
      if (out.fail()) detail::throw_io(where, "closing " + detail::quoted(path) + " failed (disk full or I/O error)");
    }
    if (!detail::fsync_path(tmp, false))
      detail::throw_io(where, "fsync of " + detail::quoted(path) + " failed: " + std::strerror(errno));
    fs::rename(tmp, path, ec);  // rename(2): atomic replacement on POSIX
    if (ec) detail::throw_io(where, "cannot rename the temporary onto " + detail::quoted(path) + ": " + ec.message());
  } catch (...) {
    detail::remove_quietly(tmp);
    throw;
  }
  if (!detail::fsync_path(dir, true))  // makes the rename itself durable
    detail::throw_io(where, "fsync of the directory of " + detail::quoted(path) + " failed: " + std::strerror(errno));
}

/// A directory built under a temporary name and published at once. Files are written into `path()`, the
/// sibling `<final>.partial-<pid>`; `commit()` makes it `<final>`, replacing a previous `<final>` as a whole.
/// Without commit (an exception unwinding, an early return) the destructor removes the staging directory and a
/// previous `<final>` stays untouched. A stale `<final>.partial-<pid>` (left by a crashed process that had our
/// pid) is removed on construction: one staged_directory per final path at a time in a process.
///
/// On Linux commit() exchanges the two directories with one renameat2(RENAME_EXCHANGE), so `<final>` is never
/// absent; elsewhere (or on file systems without it) `<final>` is renamed to `<final>.old-<pid>`, the staging
/// directory renamed to `<final>`, and the old one removed; a crash between the two renames leaves the previous
/// version at `<final>.old-<pid>`.
class staged_directory {
 public:
  explicit staged_directory(std::filesystem::path final_path) : final_(std::move(final_path)) {
    namespace fs = std::filesystem;
    constexpr const char* where = "gelmech::io::staged_directory";
    while (!final_.empty() && !final_.has_filename()) final_ = final_.parent_path();  // "out/" -> "out"
    if (final_.empty()) detail::throw_io(where, "the final path is empty");
    const fs::path dir = detail::parent_or_dot(final_);
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
      detail::throw_io(where, "cannot stage " + detail::quoted(final_) + ": directory " + detail::quoted(dir) +
                                  " does not exist");
    if (fs::exists(final_, ec) && !fs::is_directory(final_, ec))
      detail::throw_io(where, "cannot stage " + detail::quoted(final_) + ": it exists and is not a directory");
    staging_ = final_;
    staging_ += ".partial-" + std::to_string(detail::process_id());
    fs::remove_all(staging_, ec);
    if (ec) detail::throw_io(where, "cannot remove the stale " + detail::quoted(staging_) + ": " + ec.message());
    if (!fs::create_directory(staging_, ec) || ec)
      detail::throw_io(where, "cannot create " + detail::quoted(staging_) + ": " + ec.message());
  }

  staged_directory(const staged_directory&) = delete;
  staged_directory& operator=(const staged_directory&) = delete;
  staged_directory(staged_directory&& o) noexcept
      : final_(std::move(o.final_)), staging_(std::move(o.staging_)), done_(std::exchange(o.done_, true)) {}
  staged_directory& operator=(staged_directory&&) = delete;

  ~staged_directory() {
    if (!done_) detail::remove_quietly(staging_);
  }

  /// Where to write the files (the staging directory).
  const std::filesystem::path& path() const noexcept { return staging_; }
  /// Where they will be after commit().
  const std::filesystem::path& final_path() const noexcept { return final_; }
  bool committed() const noexcept { return done_; }

  /// Publishes the staging directory as final_path(). Throws gelmech::runtime_error naming the path on failure
  /// (the staging directory is then still removed by the destructor; the previous version stays in place).
  void commit() {
    namespace fs = std::filesystem;
    constexpr const char* where = "gelmech::io::staged_directory::commit";
    if (done_) detail::throw_io(where, detail::quoted(final_) + " was already committed");
    fsync_tree();
    const fs::path dir = detail::parent_or_dot(final_);
    std::error_code ec;
    if (fs::exists(fs::symlink_status(final_, ec))) {
      if (!fs::is_directory(fs::symlink_status(final_, ec)))
        detail::throw_io(where, "cannot replace " + detail::quoted(final_) + ": it is not a directory");
      if (detail::exchange_paths(staging_, final_)) {
        done_ = true;  // staging_ now holds the previous version
        detail::remove_quietly(staging_);
        detail::fsync_path(dir, true);
        return;
      }
      commit_by_two_renames();
      return;
    }
    fs::rename(staging_, final_, ec);
    if (ec) detail::throw_io(where, "cannot rename " + detail::quoted(staging_) + " to " + detail::quoted(final_) + ": " + ec.message());
    done_ = true;
    detail::fsync_path(dir, true);
  }

  /// The portable commit: previous -> `FINAL.old-PID`, staging -> `FINAL`, remove the old one. Public for tests
  /// of the fallback path; commit() uses it when the atomic exchange is unavailable.
  void commit_by_two_renames() {
    namespace fs = std::filesystem;
    constexpr const char* where = "gelmech::io::staged_directory::commit";
    if (done_) detail::throw_io(where, detail::quoted(final_) + " was already committed");
    std::error_code ec;
    fs::path old = final_;
    old += ".old-" + std::to_string(detail::process_id());
    const bool had_previous = fs::exists(fs::symlink_status(final_, ec));
    if (had_previous) {
      fs::remove_all(old, ec);
      fs::rename(final_, old, ec);
      if (ec) detail::throw_io(where, "cannot move the previous " + detail::quoted(final_) + " aside: " + ec.message());
    }
    fs::rename(staging_, final_, ec);
    if (ec) {
      std::error_code back;
      if (had_previous) fs::rename(old, final_, back);  // put the previous version back
      detail::throw_io(where, "cannot rename " + detail::quoted(staging_) + " to " + detail::quoted(final_) + ": " + ec.message());
    }
    done_ = true;
    detail::fsync_path(detail::parent_or_dot(final_), true);
    if (had_previous) detail::remove_quietly(old);
  }

 private:
  // Files written by write_file_atomically are already durable; this also covers files written by other means.
  void fsync_tree() const {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec)) detail::fsync_path(it->path(), false);
    detail::fsync_path(staging_, true);
  }

  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool done_ = false;
};

}  // namespace gelmech::io
