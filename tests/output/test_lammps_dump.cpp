// io: LAMMPS dump frames: the exact layout LAMMPS' reader expects, type = group + 1, box bounds from the box
// (widened along bounded axes to the particles), every value read back exactly for float and double, appended
// frames keep the earlier ones byte for byte, and arrays of the wrong size are refused before any file changes.
// LAMMPS itself reads these files in the output/lammps_reader ctest case (run_reader.py, read_dump.lmp).
#include <doctest/doctest.h>

#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "gelmech/io/lammps_dump.hpp"
#include "output/sample.hpp"
#include "output/scratch.hpp"

namespace io = gelmech::io;
using gelmech_test::make_output_sample;
using gelmech_test::slurp;

namespace {
struct dump_frame {
  std::uint64_t step = 0;
  std::size_t n = 0;
  std::string bounds_flags;
  double bounds[3][2]{};
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

// A strict reader of the layout write_lammps_dump_frame produces (LAMMPS' reader_native accepts more).
std::vector<dump_frame> parse_dump(const std::string& text) {
  std::istringstream in(text);
  std::vector<dump_frame> frames;
  std::string line;
  auto number = [](const std::string& s) {
    double v = 0;
    REQUIRE(io::detail::parse_double(s, v));
    return v;
  };
  while (std::getline(in, line)) {
    dump_frame f;
    REQUIRE(line == "ITEM: TIMESTEP");
    std::getline(in, line);
    f.step = std::stoull(line);
    std::getline(in, line);
    REQUIRE(line == "ITEM: NUMBER OF ATOMS");
    std::getline(in, line);
    f.n = std::stoull(line);
    std::getline(in, line);
    REQUIRE(line.rfind("ITEM: BOX BOUNDS ", 0) == 0);
    f.bounds_flags = line.substr(17);
    for (auto& b : f.bounds) {
      std::getline(in, line);
      std::istringstream ls(line);
      std::string lo, hi;
      ls >> lo >> hi;
      b[0] = number(lo);
      b[1] = number(hi);
    }
    std::getline(in, line);
    REQUIRE(line.rfind("ITEM: ATOMS ", 0) == 0);
    std::istringstream cs(line.substr(12));
    for (std::string c; cs >> c;) f.columns.push_back(c);
    for (std::size_t i = 0; i < f.n; ++i) {
      REQUIRE(std::getline(in, line));
      std::istringstream ls(line);
      std::vector<double> row;
      for (std::string w; ls >> w;) row.push_back(number(w));
      REQUIRE(row.size() == f.columns.size());
      f.rows.push_back(row);
    }
    frames.push_back(f);
  }
  return frames;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE_TEMPLATE("io::lammps_dump: one frame reads back exactly", Real, float, double) {
  const auto s = make_output_sample<Real>(11);
  const auto& p = s.particles;
  std::ostringstream os;
  io::write_lammps_dump_frame(os, 1234, p, s.box, s.coordination, s.extra);
  const std::string text = os.str();
  CHECK(text.rfind("ITEM: TIMESTEP\n1234\nITEM: NUMBER OF ATOMS\n11\nITEM: BOX BOUNDS pp pp ff\n", 0) == 0);
  const auto frames = parse_dump(text);
  REQUIRE(frames.size() == 1);
  const auto& f = frames[0];
  CHECK(f.columns == std::vector<std::string>{"id", "type", "x", "y", "z", "radius", "vx", "vy", "vz", "c_coord",
                                              "stress_zz", "cluster"});
  for (int d = 0; d < 2; ++d) {  // periodic: the box's bounds
    CHECK(static_cast<Real>(f.bounds[d][0]) == s.box.lo[d]);
    CHECK(static_cast<Real>(f.bounds[d][1]) == s.box.hi[d]);
  }
  // Bounded z: widened to enclose particle 1 (centre at z = -0.75, below box.lo = 0); hi as the box says.
  CHECK(static_cast<Real>(f.bounds[2][0]) == Real(p.x[3 * 1 + 2] - p.radius[1]));
  CHECK(static_cast<Real>(f.bounds[2][1]) == s.box.hi[2]);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& r = f.rows[i];
    CHECK(r[0] == double(p.id[i]));
    CHECK(r[1] == double(p.group[i] + 1));
    for (int k = 0; k < 3; ++k) {
      CHECK(static_cast<Real>(r[2 + k]) == p.x[3 * i + k]);
      CHECK(static_cast<Real>(r[6 + k]) == p.v[3 * i + k]);
    }
    CHECK(static_cast<Real>(r[5]) == p.radius[i]);
    CHECK(r[9] == s.coordination[i]);
    CHECK(r[10] == s.extra[0].values[i]);
    CHECK(r[11] == s.extra[1].values[i]);
  }
  CHECK(f.rows.back()[0] == 2147483000.0);
}

TEST_CASE("io::lammps_dump: without coordination or extras only the standard columns, periodicity from the box") {
  auto s = make_output_sample<double>(3);
  s.box.periodic = {false, true, true};
  for (std::size_t i = 0; i < 3; ++i) s.particles.x[3 * i + 2] = 1;  // inside along z, which is periodic now
  std::ostringstream os;
  io::write_lammps_dump_frame(os, 0, s.particles, s.box);
  const auto f = parse_dump(os.str()).at(0);
  CHECK(f.bounds_flags == "ff pp pp");
  CHECK(f.columns == std::vector<std::string>{"id", "type", "x", "y", "z", "radius", "vx", "vy", "vz"});

  // A centre exactly at hi of a bounded axis is outside [lo, hi), where LAMMPS loses atoms: hi moves to its top;
  // a centre below lo moves lo to its bottom. (Until 2026-12-25 this case never ran under ctest: its name held a
  // ';', at which CMake split it, and its first check expected lo to move for a centre inside the box.)
  s.box.periodic = {true, true, false};
  s.particles.x[3 * 2 + 2] = s.box.hi[2];
  s.particles.x[3 * 1 + 2] = s.box.lo[2] - 0.25;
  const auto b = io::lammps_dump_bounds(s.particles, s.box, 2);
  CHECK(b[0] == s.particles.x[3 * 1 + 2] - s.particles.radius[1]);
  CHECK(b[1] == s.box.hi[2] + s.particles.radius[2]);
  s.particles.x[3 * 1 + 2] = s.box.lo[2];  // exactly at lo is inside
  CHECK(io::lammps_dump_bounds(s.particles, s.box, 2)[0] == s.box.lo[2]);

  gelmech::dem::particles<double> none;  // an empty frame is still a valid frame
  std::ostringstream empty;
  io::write_lammps_dump_frame(empty, 7, none, s.box);
  CHECK(parse_dump(empty.str()).at(0).n == 0);
}

TEST_CASE("io::lammps_dump: files: one per frame replaced atomically, appended frames keep the earlier ones") {
  const auto d = gelmech_test::scratch_dir("lammps_dump_files");
  const auto s0 = make_output_sample<double>(5, 0), s1 = make_output_sample<double>(5, 1);
  io::write_lammps_dump(d / "frame.100.dump", 100, s0.particles, s0.box, s0.coordination);
  CHECK(parse_dump(slurp(d / "frame.100.dump")).size() == 1);

  io::append_lammps_dump(d / "traj.dump", 0, s0.particles, s0.box);
  const std::string first = slurp(d / "traj.dump");
  io::append_lammps_dump(d / "traj.dump", 100, s1.particles, s1.box);
  io::append_lammps_dump(d / "traj.dump", 200, s0.particles, s0.box);
  const std::string all = slurp(d / "traj.dump");
  CHECK(all.compare(0, first.size(), first) == 0);
  const auto frames = parse_dump(all);
  REQUIRE(frames.size() == 3);
  CHECK(frames[0].step == 0);
  CHECK(frames[1].step == 100);
  CHECK(frames[2].step == 200);
  CHECK(frames[1].rows[2][2] == s1.particles.x[3 * 2]);
  CHECK(gelmech_test::listing(d) == std::vector<std::string>{"frame.100.dump", "traj.dump"});
}

TEST_CASE("io::lammps_dump: arrays of the wrong size and bad column names are refused, the file unchanged") {
  const auto d = gelmech_test::scratch_dir("lammps_dump_checks");
  auto s = make_output_sample<double>(4);
  const auto path = d / "x.dump";
  io::write_lammps_dump(path, 1, s.particles, s.box);
  const std::string before = slurp(path);

  CHECK(message_of([&] { io::write_lammps_dump(path, 2, s.particles, s.box, std::vector<int>{1, 2, 3}); }) ==
        "gelmech::io::write_lammps_dump: coordination.size() = 3 must equal the number of particles N = 4");
  auto extra = s.extra;
  extra[1].values.pop_back();
  CHECK(message_of([&] { io::append_lammps_dump(path, 2, s.particles, s.box, {}, extra); }) ==
        "gelmech::io::append_lammps_dump: extra[1].values.size() ('cluster') = 3 must equal the number of "
        "particles N = 4");
  CHECK_THROWS_AS(io::write_lammps_dump(path, 2, s.particles, s.box, {}, {{"radius", {1, 2, 3, 4}}}),
                  gelmech::invalid_argument);
  CHECK_THROWS_AS(io::write_lammps_dump(path, 2, s.particles, s.box, {}, {{"two words", {1, 2, 3, 4}}}),
                  gelmech::invalid_argument);
  CHECK_THROWS_AS(io::write_lammps_dump(path, 2, s.particles, s.box, {}, {{"a", {1, 2, 3, 4}}, {"a", {1, 2, 3, 4}}}),
                  gelmech::invalid_argument);
  auto torn = s.particles;
  torn.radius.pop_back();
  CHECK(message_of([&] { io::write_lammps_dump(path, 2, torn, s.box); }) ==
        "gelmech::io::write_lammps_dump: particles.radius.size() = 3 must equal 4 (N = 4)");
  auto flat = s.box;
  flat.hi[0] = flat.lo[0];
  CHECK_THROWS_AS(io::write_lammps_dump(path, 2, s.particles, flat), gelmech::invalid_argument);
  CHECK(slurp(path) == before);
}
