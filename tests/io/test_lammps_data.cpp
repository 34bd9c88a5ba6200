// io: LAMMPS data files (atom_style sphere): bitwise round trip, LAMMPS' mass arithmetic, LAMMPS itself reading
// what we write (when lmp is installed; otherwise ctest lists io/lammps_reads_our_files as skipped), atomic
// writes, and error messages that name the file, the line and the field.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <unordered_map>

#if defined(__unix__)
#include <unistd.h>
#endif

#include "gelmech/io.hpp"

using namespace gelmech;
namespace fs = std::filesystem;

namespace {

/// A scratch directory of this test process under the build tree (ctest runs the C++17 and C++20 tests at once).
fs::path scratch(const std::string& name) {
  std::string tag = name;
#if defined(__unix__)
  tag += "_" + std::to_string(static_cast<long long>(::getpid()));
#endif
  const fs::path dir = fs::path(GELMECH_TEST_BINARY_DIR) / "scratch" / tag;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class Real>
bool same_bits(Real a, Real b) {
  return std::memcmp(&a, &b, sizeof(Real)) == 0;
}

/// Free spheres with arbitrary (full-mantissa) coordinates, velocities and spins, non-zero image flags and
/// LAMMPS-representable masses, plus frozen and prescribed wall particles in groups 1 and 2.
template <class Real>
dem::particles<Real> awkward_particles(std::size_t n_free, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  dem::particles<Real> ps;
  std::int64_t id = 7;
  for (std::size_t i = 0; i < n_free; ++i) {
    const Real r = Real(0.3 + 0.4 * u(rng));
    const Real m = io::lammps_sphere_mass(Real(0.5 + 3 * u(rng)), r);
    const std::array<Real, 3> x{Real(10 * u(rng)), Real(10 * u(rng)), Real(-0.5 + 5 * u(rng))};
    const std::array<Real, 3> v{Real(u(rng) - 0.5), Real(1e-7 * (u(rng) - 0.5)), Real(-1e3 * u(rng))};
    const std::array<Real, 3> w{Real(1e-300 * u(rng)), Real(u(rng) - 0.5), Real(0)};
    const std::size_t k = ps.add(id, x, r, m, dem::motion::free, 0, v, w);
    ps.image[3 * k] = static_cast<std::int32_t>(i % 5) - 2;
    ps.image[3 * k + 1] = -7 * static_cast<std::int32_t>(i % 2);
    id += 3;
  }
  const Real m6 = io::lammps_sphere_mass(Real(6 / 3.14159265358979323846), Real(0.5));
  ps.add(id++, {Real(0.5), Real(0.5), Real(-1)}, Real(0.5), m6, dem::motion::frozen, 1);
  ps.add(id++, {Real(1.5), Real(0.5), Real(-1)}, Real(0.5), m6, dem::motion::prescribed, 1, {0, 0, Real(2e-3)});
  ps.add(id++, {Real(1.5), Real(9.5), Real(5)}, Real(0.5), m6, dem::motion::prescribed, 2, {0, 0, Real(-2e-3)});
  return ps;
}

template <class Real>
dem::box<Real> test_box() {
  return dem::box<Real>{{0, 0, Real(-1.5)}, {10, 10, Real(6)}, {true, true, false}};
}

template <class Real>
io::lammps_read_options<Real> wall_kinds() {
  io::lammps_read_options<Real> o;
  o.kind = io::kinds_by_type<Real>({{1, {dem::motion::free, 0}},
                                    {2, {dem::motion::frozen, 1}},
                                    {3, {dem::motion::prescribed, 1}},
                                    {4, {dem::motion::prescribed, 2}}});
  return o;
}

template <class Real>
io::lammps_write_options<Real> wall_types() {
  io::lammps_write_options<Real> o;
  o.type = [](const dem::particles<Real>& p, std::size_t i) {
    if (p.mode[i] == dem::motion::free) return 1;
    if (p.mode[i] == dem::motion::frozen) return 2;
    return p.group[i] == 1 ? 3 : 4;
  };
  return o;
}

template <class Real>
void check_same(const dem::particles<Real>& a, const dem::particles<Real>& b, bool by_id = false) {
  REQUIRE(a.size() == b.size());
  std::unordered_map<std::int64_t, std::size_t> where;
  for (std::size_t j = 0; j < b.size(); ++j) where[b.id[j]] = j;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = by_id ? where.at(a.id[i]) : i;
    CAPTURE(a.id[i]);
    CHECK(a.id[i] == b.id[j]);
    CHECK(a.mode[i] == b.mode[j]);
    CHECK(a.group[i] == b.group[j]);
    CHECK(same_bits(a.radius[i], b.radius[j]));
    CHECK(same_bits(a.mass[i], b.mass[j]));
    for (int k = 0; k < 3; ++k) {
      CHECK(same_bits(a.x[3 * i + k], b.x[3 * j + k]));
      CHECK(same_bits(a.v[3 * i + k], b.v[3 * j + k]));
      CHECK(same_bits(a.omega[3 * i + k], b.omega[3 * j + k]));
      CHECK(a.image[3 * i + k] == b.image[3 * j + k]);
    }
  }
}

std::string message_of_parse(const std::string& text) {
  try {
    (void)io::parse_lammps_data<double>(text, "bad.data");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "<no exception>";
}

const char* const good_header =
    "title line # with a hash\n"
    "\n"
    "2 atoms\n"
    "1 atom types\n"
    "\n"
    "0 10 xlo xhi\n"
    "0 10 ylo yhi\n"
    "-1 5 zlo zhi\n"
    "\n";

}  // namespace

TEST_CASE("io::lammps_data: LAMMPS' sphere mass, 0.9999999999999999 for D = 1, density 6/pi") {
  const double m = io::lammps_sphere_mass(6 / 3.14159265358979323846, 0.5);
  CHECK(m == 0.99999999999999989);
  CHECK(m != 1.0);
  // every mass that comes out of LAMMPS' formula has a density that gives it back exactly
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.1, 5);
  for (int k = 0; k < 10000; ++k) {
    const double r = u(rng) / 4, mass = io::lammps_sphere_mass(u(rng), r);
    const auto d = io::lammps_sphere_density(mass, r);
    REQUIRE(d.has_value());
    CHECK(io::lammps_sphere_mass(*d, r) == mass);
  }
  // ... but density*V skips some doubles (just below 1 for D = 1: 18 of the 400 doubles below 1.0)
  int unreachable = 0;
  double mass = 1.0;
  for (int k = 0; k < 400; ++k) {
    mass = std::nextafter(mass, 0.0);
    unreachable += !io::lammps_sphere_density(mass, 0.5).has_value();
  }
  CHECK(unreachable == 18);
}

TEST_CASE_TEMPLATE("io::lammps_data: write then read is bitwise the same", Real, float, double) {
  const auto dir = scratch("roundtrip");
  const auto ps = awkward_particles<Real>(40, 11);
  const auto b = test_box<Real>();
  const std::string path = (dir / "a.data").string();
  io::write_lammps_data(path, ps, b, wall_types<Real>());
  const auto back = io::read_lammps_data<Real>(path, wall_kinds<Real>());
  check_same(ps, back.particles);
  CHECK(back.has_velocities);
  CHECK(back.has_images);
  CHECK(back.atom_types == 4);
  CHECK(back.type.front() == 1);
  CHECK(back.type.back() == 4);
  for (int d = 0; d < 3; ++d) {
    CHECK(same_bits(back.box.lo[d], b.lo[d]));
    CHECK(same_bits(back.box.hi[d], b.hi[d]));
    CHECK(back.box.periodic[d] == b.periodic[d]);
  }
  // writing what we read gives the same bytes; no temporary file is left behind
  io::lammps_write_options<Real> wo = wall_types<Real>();
  io::write_lammps_data((dir / "b.data").string(), back.particles, back.box, wo);
  CHECK(slurp(dir / "a.data") == slurp(dir / "b.data"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 2);
}

TEST_CASE("io::lammps_data: doubles are written with 17 significant digits (%.17g)") {
  dem::particles<double> ps;
  ps.add(1, {0.1, 1.0 / 3.0, 2.5}, 0.5, io::lammps_sphere_mass(1.9, 0.5));
  const std::string text = io::format_lammps_data(ps, test_box<double>());
  CHECK(text.find("\n1 1 1 1.8999999999999999 0.10000000000000001 0.33333333333333331 2.5 0 0 0\n") != std::string::npos);
  CHECK(text.find("Atoms # sphere\n") != std::string::npos);
  CHECK(text.find("\n-1.5 6 zlo zhi\n") != std::string::npos);
}

TEST_CASE("io::lammps_data: optional image flags, velocities, comments, Pair Coeffs, CRLF") {
  const std::string text = std::string(good_header) +
                           "Pair Coeffs # granular\r\n\r\n1 hooke 1 0.75\r\n\r\n"
                           "Atoms # sphere\r\n\r\n"
                           "5 1 1 1.909859317102744 1.5 2.5 +1.0 # first\r\n"
                           "2 1 2 1.909859317102744 4.5 2.5 1e0\r\n";
  const auto d = io::parse_lammps_data<double>(text, "ok.data");
  CHECK(d.title == "title line # with a hash");
  CHECK_FALSE(d.has_images);
  CHECK_FALSE(d.has_velocities);
  REQUIRE(d.particles.size() == 2);
  CHECK(d.particles.id[0] == 5);
  CHECK(d.particles.radius[1] == 1.0);
  CHECK(d.particles.x[2] == 1.0);
  CHECK(d.particles.mass[0] == 0.99999999999999989);
  CHECK(d.particles.group[0] == 1);  // default kind: free, group = type
  CHECK(d.particles.mode[0] == dem::motion::free);
  CHECK(d.particles.v[0] == 0.0);
}

TEST_CASE("io::lammps_data: malformed input names the file, the line and the field") {
  const std::string atoms = "Atoms # sphere\n\n";
  const std::string a1 = "1 1 1 1.9 1.5 2.5 1.0\n";
  const std::string h = good_header;
  struct bad_case {
    std::string text, expected;
    bool invalid_argument;  // else runtime_error
  };
  const bad_case cases[] = {
      {h + atoms + a1 + "2 1 1 1.9 1.5 abc 1.0\n", "bad.data:13: Atoms field 'y' = 'abc' is not a number", false},
      {h + atoms + a1 + "2 1 1 1.9 1.5 2.5\n", "bad.data:13: Atoms: expected 7 fields as on the first atom line, found 6", false},
      {h + atoms + "1 1 1 1.9 1.5\n", "bad.data:12: Atoms: expected 7 or 10 fields", false},
      {h + atoms + a1 + "1 1 1 1.9 1.5 3.5 1.0\n", "bad.data:13: Atoms field 'id' = 1 appears twice (first on line 12)", false},
      {h + atoms + a1, "Atoms section (line 10) has 1 of 2 lines at the end of the file", false},
      {h + atoms + a1 + "\nVelocities\n\n1 0 0 0 0 0 0\n", "bad.data:14: Atoms section (line 10) has 1 of 2 lines before 'Velocities'", false},
      {h + atoms + a1 + "2 1 1 1.9 4 4 1\n3 1 1 1.9 5 5 1\n", "bad.data:14: Atoms section (line 10) has more than 2 lines", false},
      {h + atoms + a1 + "2 3 1 1.9 1.5 3.5 1.0\n", "bad.data:13: Atoms field 'type' = 3 must lie in [1, 1]", true},
      {h + atoms + a1 + "2 1.5 1 1.9 1.5 3.5 1.0\n", "bad.data:13: Atoms field 'type' = '1.5' is not an integer", false},
      {h + atoms + a1 + "2 1 -1 1.9 1.5 3.5 1.0\n", "bad.data:13: Atoms field 'diameter' = -1 must be > 0", true},
      {h + atoms + a1 + "2 1 1 0 1.5 3.5 1.0\n", "bad.data:13: Atoms field 'density' = 0 must be > 0", true},
      {h + atoms + a1 + "2 1 1 1.9 nan 3.5 1.0\n", "bad.data:13: Atoms field 'x' = 'nan' must be finite", true},
      {h + atoms + a1 + "0 1 1 1.9 2 3.5 1.0\n", "bad.data:13: Atoms field 'id' = 0 must be >= 1", true},
      {h + atoms + a1 + "2 1 1 1.9 2 3.5 1.0\n\nVelocities\n\n1 0 0 0 0 0 0\n9 0 0 0 0 0 0\n",
       "bad.data:18: Velocities field 'id' = 9 is not an atom of the Atoms section", false},
      {h + atoms + a1 + "2 1 1 1.9 2 3.5 1.0\n\nVelocities\n\n1 0 0 0 0 0 0\n2 0 x 0 0 0 0\n",
       "bad.data:18: Velocities field 'vy' = 'x' is not a number", false},
      {"t\n\n2 atoms\n0 10 xlo xhi\n", "the header has no 'atom types' line", false},
      {"t\n\n2 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n\nAtoms\n", "bad.data:8: the header has no 'zlo zhi' line", false},
      {"t\n\n2 atoms\n1 atom types\n10 0 xlo xhi\n", "bad.data:5: header: xlo = 10 must be < xhi = 0", true},
      {"t\n\n2 atoms\n3 bonds\n", "bad.data:4: header: bonds are not supported (atom_style sphere only)", false},
      // found by fuzzing (tests/fuzz/corpus/lammps_data/regression-huge-count): no allocation for a count the file
      // cannot hold
      {"t\n\n333333333333332 atoms\n1 atom types\n0 10 xlo xhi\n0 10 ylo yhi\n0 10 zlo zhi\n\nAtoms\n\n",
       "the header says 333333333333332 atoms, but the file has only", false},
      {"t\n\n2 atoms\n0 0 0 xy xz yz\n", "bad.data:4: header: triclinic boxes (xy xz yz) are not supported", false},
      {"t\n\n2 atoms\n2 atomz\n", "bad.data:4: unknown header line '2 atomz'", false},
      {h + "Atoms # atomic\n\n", "bad.data:10: Atoms section is for atom_style 'atomic', expected 'sphere'", false},
      {h + "Masses\n\n1 1\n", "bad.data:10: section 'Masses' is not supported", false},
      {h + atoms + a1 + "2 1 1 1.9 2 3.5 1.0\nFoo\n", "bad.data:14: Atoms section (line 10) has more than 2 lines", false},
      {h, "no Atoms section (header: 2 atoms)", false},
      {"", "bad.data:1: empty file", false},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const std::string m = message_of_parse(c.text);
    CHECK_MESSAGE(m.find(c.expected) != std::string::npos, m);
    CHECK(m.rfind("gelmech::io::read_lammps_data: ", 0) == 0);
    if (c.invalid_argument) {
      CHECK_THROWS_AS((void)io::parse_lammps_data<double>(c.text, "bad.data"), gelmech::invalid_argument);
    } else {
      CHECK_THROWS_AS((void)io::parse_lammps_data<double>(c.text, "bad.data"), gelmech::runtime_error);
    }
  }
  // an atom type the caller did not map
  io::lammps_read_options<double> o;
  o.kind = io::kinds_by_type<double>({{2, {dem::motion::frozen, 1}}});
  CHECK_THROWS_WITH_AS((void)io::parse_lammps_data<double>(h + atoms + a1 + "2 1 1 1.9 2 3.5 1.0\n", "bad.data", o),
                       "gelmech::io::read_lammps_data: bad.data:12: Atoms field 'type' = 1: atom type 1 has no particle "
                       "kind in the caller's map (types 2)",
                       gelmech::invalid_argument);
  // materials: the kind maps atom types to particles::type (default 0 for every atom); a negative one is refused
  {
    std::string h2 = h;
    h2.replace(h2.find("1 atom types"), 12, "2 atom types");
    const std::string two = h2 + atoms + a1 + "2 2 1 1.9 2 3.5 1.0\n";
    CHECK(io::parse_lammps_data<double>(two, "two.data").particles.type == std::vector<std::int32_t>{0, 0});
    io::lammps_read_options<double> m;
    m.kind = io::kinds_by_type<double>({{1, {dem::motion::free, 0, 0}}, {2, {dem::motion::free, 0, 1}}});
    CHECK(io::parse_lammps_data<double>(two, "two.data", m).particles.type == std::vector<std::int32_t>{0, 1});
    m.kind = io::kinds_by_type<double>({{1, {dem::motion::free, 0, 0}}, {2, {dem::motion::free, 0, -1}}});
    CHECK_THROWS_WITH_AS((void)io::parse_lammps_data<double>(two, "two.data", m),
                         "gelmech::io::read_lammps_data: two.data:13: Atoms field 'type' = 2: the kind's material = -1 "
                         "must be >= 0",
                         gelmech::invalid_argument);
  }
  CHECK_THROWS_WITH_AS((void)io::read_lammps_data<double>("/nonexistent/dir/x.data"),
                       "gelmech::io::read_lammps_data: cannot open '/nonexistent/dir/x.data' for reading",
                       gelmech::runtime_error);
}

TEST_CASE("io::lammps_data: what LAMMPS cannot represent is refused before the file is touched") {
  const auto dir = scratch("refuse");
  const std::string path = (dir / "keep.data").string();
  dem::particles<double> ps;
  ps.add(1, {1, 1, 1}, 0.5, 0.99999999999999989);
  io::write_lammps_data(path, ps, test_box<double>());
  const std::string before = slurp(path);

  auto refused = [&](const dem::particles<double>& q, const dem::box<double>& b, const std::string& expected) {
    CAPTURE(expected);
    CHECK_THROWS_AS(io::write_lammps_data(path, q, b), gelmech::invalid_argument);
    try {
      io::write_lammps_data(path, q, b);
    } catch (const std::exception& e) {
      CHECK_MESSAGE(std::string(e.what()).find(expected) != std::string::npos, e.what());
    }
    CHECK(slurp(path) == before);
  };
  double unreachable = 1.0;
  for (int k = 0; k < 13; ++k) unreachable = std::nextafter(unreachable, 0.0);  // 0.9999999999999986
  auto q = ps;
  q.mass[0] = unreachable;
  refused(q, test_box<double>(), "particle id 1 (index 0): mass = 0.9999999999999986 is not density*(4pi/3 r^3)");
  q = ps;
  q.x[2] = 7.0;
  refused(q, test_box<double>(), "particle id 1 (index 0): position z = 7 lies outside the non-periodic box [-1.5, 6]");
  q = ps;
  q.id[0] = 0;
  refused(q, test_box<double>(), "particle id 0 (index 0): LAMMPS needs ids in [1, 2^31 - 1]");
  q = ps;
  q.add(1, {2, 2, 2}, 0.5, 0.99999999999999989);
  refused(q, test_box<double>(), "particle id 1 (index 1): the id is not unique");

  // the nearest density is written when asked for
  q = ps;
  q.mass[0] = unreachable;
  io::lammps_write_options<double> o;
  o.allow_inexact_mass = true;
  io::write_lammps_data(path, q, test_box<double>(), o);
  const auto back = io::read_lammps_data<double>(path);
  CHECK(back.particles.mass[0] != unreachable);
  CHECK(std::abs(back.particles.mass[0] - unreachable) <= 2e-16);

  // a directory that does not exist: runtime_error, nothing created
  CHECK_THROWS_WITH_AS(io::write_lammps_data((dir / "no" / "x.data").string(), ps, test_box<double>()),
                       doctest::Contains("gelmech::io::write_lammps_data: cannot create"), gelmech::runtime_error);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);
}

#if defined(GELMECH_LMP)
TEST_CASE("io::lammps_data: LAMMPS reads what we write (read_data, write_data, read back: bitwise)") {
  const auto dir = scratch("lammps");
  const auto ps = awkward_particles<double>(30, 5);
  // LAMMPS wraps periodic coordinates outside [lo, hi) on reading: keep them inside so nothing moves
  const auto b = test_box<double>();
  io::write_lammps_data((dir / "ours.data").string(), ps, b, wall_types<double>());
  {
    std::ofstream in(dir / "in.lmp");
    in << "units lj\natom_style sphere\natom_modify map array\nboundary p p f\n"
          "read_data ours.data\nwrite_data theirs.data nocoeff\n";
  }
  const std::string cmd = "cd '" + dir.string() + "' && '" + GELMECH_LMP + "' -in in.lmp -log lmp.log -screen none";
  const int rc = std::system(cmd.c_str());
  INFO("LAMMPS log:\n", slurp(dir / "lmp.log"));
  REQUIRE(rc == 0);
  const std::string theirs = slurp(dir / "theirs.data");
  CHECK(theirs.find("LAMMPS data file via write_data") == 0);
  const auto back = io::read_lammps_data<double>((dir / "theirs.data").string(), wall_kinds<double>());
  check_same(ps, back.particles, true);
  for (int d = 0; d < 3; ++d) {
    CHECK(back.box.lo[d] == b.lo[d]);
    CHECK(back.box.hi[d] == b.hi[d]);
  }
}
#endif
