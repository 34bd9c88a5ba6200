// io: write_file_atomically and staged_directory: a failed write (a throwing writer, a failing stream, a
// missing directory) keeps the previous file and leaves no temporary; a staged directory replaces the previous
// one only on commit, through the atomic exchange and through the portable two-rename path.
#include <doctest/doctest.h>

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gelmech/io/atomic_file.hpp"
#include "output/scratch.hpp"

using gelmech_test::listing;
using gelmech_test::scratch_dir;
using gelmech_test::slurp;
using gelmech_test::spit;
namespace fs = std::filesystem;
namespace io = gelmech::io;

TEST_CASE("io::write_file_atomically: writes the content and leaves no temporary") {
  const auto d = scratch_dir("atomic_writes");
  io::write_file_atomically(d / "a.txt", [](std::ostream& os) { os << "first\n"; });
  CHECK(slurp(d / "a.txt") == "first\n");
  io::write_file_atomically(d / "a.txt", [](std::ostream& os) { os << "second\n"; });
  CHECK(slurp(d / "a.txt") == "second\n");
  io::write_file_atomically(d / "empty.txt", [](std::ostream&) {});
  CHECK(fs::file_size(d / "empty.txt") == 0);
  CHECK(listing(d) == std::vector<std::string>{"a.txt", "empty.txt"});
}

TEST_CASE("io::write_file_atomically: a throwing writer keeps the old file and its exception") {
  const auto d = scratch_dir("atomic_throw");
  spit(d / "result.csv", "old content\n");
  struct writer_failed : std::exception {};
  CHECK_THROWS_AS(io::write_file_atomically(d / "result.csv",
                                            [](std::ostream& os) {
                                              os << std::string(1 << 20, 'x');  // already on disk in part
                                              throw writer_failed{};
                                            }),
                  writer_failed);
  CHECK(slurp(d / "result.csv") == "old content\n");
  CHECK(listing(d) == std::vector<std::string>{"result.csv"});

  // The same for a file that did not exist: it stays absent.
  CHECK_THROWS_AS(io::write_file_atomically(d / "new.csv", [](std::ostream&) { throw writer_failed{}; }), writer_failed);
  CHECK(listing(d) == std::vector<std::string>{"result.csv"});
}

TEST_CASE("io::write_file_atomically: a failing stream throws runtime_error naming the path") {
  const auto d = scratch_dir("atomic_badbit");
  spit(d / "frame.vtp", "old");
  const fs::path target = d / "frame.vtp";
  try {
    io::write_file_atomically(target, [](std::ostream& os) {
      os << "partial";
      os.setstate(std::ios::badbit);  // what a full disk does to an ofstream
    });
    FAIL("no exception");
  } catch (const gelmech::runtime_error& e) {
    CHECK(std::string(e.what()).find("gelmech::io::write_file_atomically") != std::string::npos);
    CHECK(std::string(e.what()).find(target.string()) != std::string::npos);
  }
  CHECK(slurp(target) == "old");
  CHECK(listing(d) == std::vector<std::string>{"frame.vtp"});
}

TEST_CASE("io::write_file_atomically: a missing directory or a directory as target is an error naming the path") {
  const auto d = scratch_dir("atomic_paths");
  const fs::path missing = d / "no_such_dir" / "x.txt";
  try {
    io::write_file_atomically(missing, [](std::ostream& os) { os << 1; });
    FAIL("no exception");
  } catch (const gelmech::runtime_error& e) {
    CHECK(std::string(e.what()).find(missing.string()) != std::string::npos);
  }
  fs::create_directory(d / "sub");
  CHECK_THROWS_AS(io::write_file_atomically(d / "sub", [](std::ostream& os) { os << 1; }), gelmech::runtime_error);
  CHECK(fs::is_directory(d / "sub"));
  CHECK_THROWS_AS(io::write_file_atomically(d / "x.txt", nullptr), gelmech::runtime_error);
  CHECK(listing(d) == std::vector<std::string>{"sub"});
}

namespace {
// A previous result directory with two files.
void make_previous(const fs::path& dir) {
  fs::create_directory(dir);
  spit(dir / "a.csv", "old a");
  spit(dir / "only_old.csv", "old only");
}
}  // namespace

TEST_CASE("io::staged_directory: without commit the previous directory stays intact and the staging goes") {
  const auto d = scratch_dir("staged_no_commit");
  const fs::path out = d / "run";
  make_previous(out);
  struct failed_midway : std::exception {};
  CHECK_THROWS_AS(([&] {
                    io::staged_directory stage(out);
                    CHECK(stage.path().parent_path() == out.parent_path());
                    CHECK(stage.path().filename().string().rfind("run.partial-", 0) == 0);
                    io::write_file_atomically(stage.path() / "a.csv", [](std::ostream& os) { os << "new a"; });
                    throw failed_midway{};
                  }()),
                  failed_midway);
  CHECK(listing(d) == std::vector<std::string>{"run"});
  CHECK(listing(out) == std::vector<std::string>{"a.csv", "only_old.csv"});
  CHECK(slurp(out / "a.csv") == "old a");

  { io::staged_directory stage(out); }  // destroyed without commit and without files
  CHECK(listing(d) == std::vector<std::string>{"run"});
}

TEST_CASE("io::staged_directory: commit replaces the previous directory as a whole") {
  const auto d = scratch_dir("staged_commit");
  const fs::path out = d / "run";
  make_previous(out);
  {
    io::staged_directory stage(out);
    io::write_file_atomically(stage.path() / "a.csv", [](std::ostream& os) { os << "new a"; });
    fs::create_directory(stage.path() / "frames");
    io::write_file_atomically(stage.path() / "frames" / "f0.vtp", [](std::ostream& os) { os << "frame"; });
    CHECK(slurp(out / "a.csv") == "old a");  // nothing visible before commit
    stage.commit();
    CHECK(stage.committed());
    CHECK_THROWS_AS(stage.commit(), gelmech::runtime_error);
  }
  CHECK(listing(d) == std::vector<std::string>{"run"});
  CHECK(listing(out) == std::vector<std::string>{"a.csv", "frames"});
  CHECK(slurp(out / "a.csv") == "new a");
  CHECK(slurp(out / "frames" / "f0.vtp") == "frame");
}

TEST_CASE("io::staged_directory: commit creates a directory that did not exist, trailing slash accepted") {
  const auto d = scratch_dir("staged_create");
  io::staged_directory stage(d / "fresh" / "");
  CHECK(stage.final_path() == d / "fresh");
  spit(stage.path() / "x", "1");
  stage.commit();
  CHECK(listing(d) == std::vector<std::string>{"fresh"});
  CHECK(slurp(d / "fresh" / "x") == "1");
}

TEST_CASE("io::staged_directory: the portable two-rename commit replaces and removes the old copy") {
  const auto d = scratch_dir("staged_two_renames");
  const fs::path out = d / "run";
  make_previous(out);
  io::staged_directory stage(out);
  spit(stage.path() / "b.csv", "new b");
  stage.commit_by_two_renames();
  CHECK(listing(d) == std::vector<std::string>{"run"});
  CHECK(listing(out) == std::vector<std::string>{"b.csv"});
}

TEST_CASE("io::staged_directory: a stale staging directory of our pid is cleared, a file as final is refused") {
  const auto d = scratch_dir("staged_stale");
  const fs::path out = d / "run";
  fs::path stale = out;
  stale += ".partial-" + std::to_string(gelmech::io::detail::process_id());  // as a crashed run would leave it
  fs::create_directory(stale);
  spit(stale / "torn", "x");
  io::staged_directory stage(out);
  CHECK(stage.path() == stale);
  CHECK(listing(stage.path()).empty());
  stage.commit();
  CHECK(listing(d) == std::vector<std::string>{"run"});
  CHECK(listing(out).empty());

  spit(d / "plain_file", "x");
  CHECK_THROWS_AS(io::staged_directory(d / "plain_file"), gelmech::runtime_error);
  CHECK_THROWS_AS(io::staged_directory(d / "missing_parent" / "run"), gelmech::runtime_error);
}

TEST_CASE("io::staged_directory: the atomic exchange swaps two directories where the kernel offers it") {
  const auto d = scratch_dir("staged_exchange");
  fs::create_directory(d / "a");
  fs::create_directory(d / "b");
  spit(d / "a" / "in_a", "");
  spit(d / "b" / "in_b", "");
  if (!gelmech::io::detail::exchange_paths(d / "a", d / "b")) {
    MESSAGE("renameat2(RENAME_EXCHANGE) unavailable here: commit() uses the two-rename path");
    CHECK(listing(d / "a") == std::vector<std::string>{"in_a"});  // a failed exchange changed nothing
    return;
  }
  CHECK(listing(d / "a") == std::vector<std::string>{"in_b"});
  CHECK(listing(d / "b") == std::vector<std::string>{"in_a"});
}
