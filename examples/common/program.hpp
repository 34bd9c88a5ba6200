// What gelmech's programs share: their exit codes and how they run a helper program (without a shell).
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "gelmech/core/nearest_name.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
extern char** environ;
#endif

namespace gelmech_programs {

/// Exit codes of gelmech's programs (README, docs/protocol.md).
enum exit_code : int {
  exit_ok = 0,               ///< done
  exit_error = 1,            ///< bad input (a parameter, a file) or a run that failed; the message says which
  exit_usage = 2,            ///< the command line does not parse (unknown option, missing value)
  exit_stopped = 3,          ///< stopped early as asked (--stop-after); the work folder keeps the state
  exit_figures_failed = 4,   ///< the results are written, but the figure script failed
};

/// CLI11 check for an unsigned option: digits only, so "-1" is refused rather than wrapped to 2^64 - 1.
inline CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
          return "must be an integer >= 0, got " + s;
        return "";
      },
      "INT>=0");
}

/// The long option (--name) nearest to each unknown one of the command line, as "did you mean --seed?" lines.
inline std::string option_suggestions(const CLI::App& app, const std::vector<std::string>& unknown) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options())
    for (const auto& n : o->get_lnames()) names.push_back(n);
  std::string out;
  for (const auto& arg : unknown) {
    if (arg.size() < 2 || arg[0] != '-') continue;
    std::string name = arg.substr(arg[1] == '-' ? 2 : 1);
    name = name.substr(0, name.find('='));
    const std::string best = gelmech::nearest_name(name, names);
    if (!best.empty()) out += arg + ": did you mean --" + best + "?\n";
  }
  return out;
}

/// Parses the command line. Returns -1 to go on, else the exit code to return: exit_ok after --help or --version,
/// exit_usage for a command line that does not parse (with "did you mean" for a misspelt option).
inline int parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return -1;
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr)
      std::fputs(option_suggestions(app, app.remaining()).c_str(), stderr);
    return rc == 0 ? exit_ok : exit_usage;
  }
}

/// Runs argv[0] (looked up in PATH) with the arguments argv, without a shell (no quoting, no expansion), waits for
/// it and returns "" if it exited with status 0, else what went wrong ("exited with status 1", "was killed by
/// signal 9", "cannot be started: No such file or directory").
inline std::string run_program(const std::vector<std::string>& argv) {
#if defined(__unix__) || defined(__APPLE__)
  if (argv.empty()) return "no program given";
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (rc != 0) return "cannot be started: " + std::string(std::strerror(rc));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return "cannot be waited for: " + std::string(std::strerror(errno));
  if (WIFEXITED(status)) {
    if (WEXITSTATUS(status) == 0) return "";
    // posix_spawnp reports an exec failure through status 127 of the child on some C libraries.
    return "exited with status " + std::to_string(WEXITSTATUS(status));
  }
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "ended abnormally";
#else
  (void)argv;
  return "running a program is not supported on this platform";
#endif
}

/// A data file of an installed program: `relative` (e.g. ../share/gelmech/plot_results.py) from the folder of the
/// running executable if that file exists, else `fallback` (the source tree the program was built from).
inline std::string default_data_file(const std::string& relative, const std::string& fallback) {
  if (relative.empty()) return fallback;
  std::error_code ec;
#if defined(__linux__)
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path candidate = (exe.parent_path() / relative).lexically_normal();
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate.string();
  }
#endif
  return fallback;
}

}  // namespace gelmech_programs
