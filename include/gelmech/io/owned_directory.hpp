// Folders gelmech may replace or remove: those it made itself. A program marks each folder it creates (a results
// folder, a work folder of checkpoints) with a small marker file; before it replaces or removes a folder it checks
// that the folder is absent, empty or marked, so a mistyped --out never deletes a user's own files. Also here: the
// removal of the staging folders (<final>.partial-<pid>, <final>.old-<pid>) that killed processes left behind.
#pragma once

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/core/version.hpp"
#include "gelmech/io/atomic_file.hpp"

#if GELMECH_IO_POSIX
#include <signal.h>
#endif

namespace gelmech::io {

/// The marker's file name inside a folder gelmech made.
inline constexpr const char* owner_marker = ".gelmech-owned";

/// Marks `dir` (an existing folder) as made by gelmech; `kind` says what it holds ("results", "work").
inline void mark_owned(const std::filesystem::path& dir, const std::string& kind) {
  write_file_atomically(dir / owner_marker, [&](std::ostream& os) {
    os << "{\"written_by\": \"gelmech " << gelmech::version_string << "\", \"kind\": \"" << kind
       << "\", \"note\": \"gelmech programs replace or remove this folder as a whole\"}\n";
  });
}

/// What is at a path, as far as replacing it is concerned.
enum class ownership {
  absent,           ///< nothing there
  empty,            ///< an empty directory (nothing to lose)
  owned,            ///< a directory gelmech marked (or one the caller's `legacy` test recognises)
  foreign,          ///< a directory with other content
  not_a_directory,  ///< a file, a device, a socket ...
  symlink,          ///< a symbolic link (never followed: its target is not ours to replace)
};

/// Classifies `p`. `legacy`, if given, may recognise a folder gelmech wrote before it wrote markers.
inline ownership ownership_of(const std::filesystem::path& p,
                              const std::function<bool(const std::filesystem::path&)>& legacy = {}) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::symlink_status(p, ec);
  if (ec || !fs::exists(st)) return ownership::absent;
  if (fs::is_symlink(st)) return ownership::symlink;
  if (!fs::is_directory(st)) return ownership::not_a_directory;
  if (fs::is_empty(p, ec) && !ec) return ownership::empty;
  if (fs::is_regular_file(fs::symlink_status(p / owner_marker, ec))) return ownership::owned;
  if (legacy && legacy(p)) return ownership::owned;
  return ownership::foreign;
}

/// Throws gelmech::invalid_argument "<where>: <param> = '<p>' ..." unless `p` is absent, empty or owned.
inline void require_replaceable(const std::filesystem::path& p, const char* where, const char* param,
                                const std::function<bool(const std::filesystem::path&)>& legacy = {}) {
  const char* why = nullptr;
  switch (ownership_of(p, legacy)) {
    case ownership::absent:
    case ownership::empty:
    case ownership::owned: return;
    case ownership::foreign:
      why = "is an existing folder that gelmech did not make (it has no .gelmech-owned marker): refusing to "
            "replace it; choose a new folder, or remove this one yourself";
      break;
    case ownership::not_a_directory: why = "exists and is not a folder: refusing to replace it"; break;
    case ownership::symlink: why = "is a symbolic link: refusing to replace it (name the folder itself)"; break;
  }
  throw_invalid_argument(where, param, detail::quoted(p), why);
}

namespace detail {
/// Whether a process with this pid exists (kill(pid, 0): EPERM means it exists but is not ours).
inline bool process_alive(long pid) noexcept {
#if GELMECH_IO_POSIX
  if (pid <= 0) return true;  // not a pid we could have written: leave it alone
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
#else
  (void)pid;
  return true;
#endif
}
}  // namespace detail

/// Removes the staging siblings `<final>.partial-<pid>` and `<final>.old-<pid>` (io::staged_directory) of
/// processes that no longer run, and returns what it removed. Those of live processes (another study writing the
/// same folder) are left alone.
inline std::vector<std::filesystem::path> remove_stale_stages(const std::filesystem::path& final_path) {
  namespace fs = std::filesystem;
  std::vector<fs::path> removed;
  const fs::path dir = detail::parent_or_dot(final_path);
  const std::string base = final_path.filename().string();
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    for (const char* tag : {".partial-", ".old-"}) {
      const std::string prefix = base + tag;
      if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string digits = name.substr(prefix.size());
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
      std::error_code e2;
      if (!fs::is_directory(fs::symlink_status(it->path(), e2))) continue;
      if (detail::process_alive(std::strtol(digits.c_str(), nullptr, 10))) continue;
      detail::remove_quietly(it->path());
      removed.push_back(it->path());
    }
  }
  return removed;
}

}  // namespace gelmech::io
