// io: GSD trajectories and the contact network's dump-local frames. What a reader finds in a GSD file is checked by
// the gsd package itself (output/gsd_reader: check_gsd.py); these cases check what the writer refuses, the file
// layer's fixed parts, and that a resumed trajectory keeps exactly the frames up to its step.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "gelmech/io/gsd.hpp"
#include "gelmech/io/lammps_dump.hpp"
#include "output/sample.hpp"
#include "output/scratch.hpp"

namespace io = gelmech::io;
using gelmech_test::make_output_sample;
using gelmech_test::scratch_dir;
using gelmech_test::slurp;

namespace {
const std::vector<std::string> types{"network", "bottom_wall", "top_wall"};

template <class T>
T read_le(const std::string& bytes, std::size_t at) {
  T v{};
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}
}  // namespace

TEST_CASE("io::gsd_trajectory: the header of a GSD 2.0 file in the hoomd schema 1.4") {
  const auto d = scratch_dir("gsd_header");
  {
    io::gsd_trajectory t(d / "t.gsd", types, {"phi"});
    const auto s = make_output_sample<double>(5);
    t.append(42, s.box, s.particles, {0.25});
    CHECK(t.frames() == 1);
  }
  const std::string b = slurp(d / "t.gsd");
  REQUIRE(b.size() > 256);
  CHECK(read_le<std::uint64_t>(b, 0) == 0x65DF65DF65DF65DFull);             // magic
  CHECK(read_le<std::uint32_t>(b, 40) == ((1u << 16) | 4));                  // schema version 1.4
  CHECK(read_le<std::uint32_t>(b, 44) == (2u << 16));                        // file layer 2.0
  CHECK(std::string(b.data() + 48) .rfind("gelmech ", 0) == 0);              // application
  CHECK(std::string(b.data() + 112) == "hoomd");                             // schema
  const auto names_at = read_le<std::uint64_t>(b, 24);
  CHECK(std::string(b.data() + names_at) == "configuration/step");           // chunk id 0
}

TEST_CASE("io::gsd_trajectory: bad input is refused with the parameter and its value") {
  const auto d = scratch_dir("gsd_errors");
  auto s = make_output_sample<double>(6);
  io::gsd_trajectory t(d / "t.gsd", types, {"a", "b"});
  CHECK(message_of([&] { t.append(0, s.box, s.particles, {1.0}); }).find("log_values.size() = 1") != std::string::npos);
  auto bad = s;
  bad.particles.group[2] = 3;
  CHECK(message_of([&] { t.append(0, bad.box, bad.particles, {1.0, 2.0}); }).find("= 3") != std::string::npos);
  CHECK(t.frames() == 0);
  t.append(0, s.box, s.particles, {1.0, 2.0});
  const auto more = make_output_sample<double>(7);
  CHECK(message_of([&] { t.append(1, more.box, more.particles, {1.0, 2.0}); }).find("particle count = 7") !=
        std::string::npos);
  CHECK(t.frames() == 1);
  CHECK(message_of([] { io::gsd_trajectory(std::filesystem::path("x.gsd"), {}, {}); }).find("types is empty") !=
        std::string::npos);
  CHECK(message_of([] { io::gsd_trajectory(std::filesystem::path("x.gsd"), {"a"}, {""}); }).find("log name") !=
        std::string::npos);
  // resume refuses files it did not write, or wrote with other names
  gelmech_test::spit(d / "not.gsd", std::string(300, 'x'));
  CHECK(message_of([&] { io::gsd_trajectory::resume(d / "not.gsd", types, {"a", "b"}, 0); })
            .find("not a GSD 2.0 file") != std::string::npos);
  CHECK(message_of([&] { io::gsd_trajectory::resume(d / "t.gsd", types, {"a", "c"}, 0); }).find("name list") !=
        std::string::npos);
}

TEST_CASE("io::gsd_trajectory: a resumed trajectory keeps the frames up to its step and continues after them") {
  const auto d = scratch_dir("gsd_resume");
  const auto s = make_output_sample<double>(9);
  {
    io::gsd_trajectory t(d / "t.gsd", types, {});
    for (std::uint64_t k = 0; k < 5; ++k) t.append(10 * k, s.box, s.particles);
  }
  for (std::uint64_t keep : {0u, 9u, 10u, 25u, 40u, 1000u}) {
    std::filesystem::copy_file(d / "t.gsd", d / "r.gsd", std::filesystem::copy_options::overwrite_existing);
    auto r = io::gsd_trajectory::resume(d / "r.gsd", types, {}, keep);
    const std::uint64_t kept = std::min<std::uint64_t>(5, keep / 10 + 1);
    CHECK(r.frames() == kept);
    r.append(keep + 1, s.box, s.particles);
    CHECK(r.frames() == kept + 1);
    // a changed particle count is still refused after a resume (frame 0's N is read back)
    const auto other = make_output_sample<double>(4);
    CHECK_THROWS(r.append(keep + 2, other.box, other.particles));
  }
}

TEST_CASE("io::lammps_dump_local: one entry per contact in the layout of LAMMPS' dump local") {
  const auto s = make_output_sample<double>(4);
  gelmech::dem::contact_force<double> c;
  c.i = 0;
  c.j = 2;
  c.id_i = s.particles.id[0];
  c.id_j = s.particles.id[2];
  c.branch = {0.5, -0.25, 1.0 / 3};
  c.overlap = 0.01;
  c.normal = -0.004;
  c.tangential = 0.125;
  c.force = {1.5, -2.0, 0.0};
  std::ostringstream os;
  io::write_lammps_dump_local_frame(os, 17, s.particles, s.box, std::vector<gelmech::dem::contact_force<double>>{c, c});
  std::istringstream in(os.str());
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  REQUIRE(lines.size() == 11);
  CHECK(lines[0] == "ITEM: TIMESTEP");
  CHECK(lines[1] == "17");
  CHECK(lines[2] == "ITEM: NUMBER OF ENTRIES");
  CHECK(lines[3] == "2");
  CHECK(lines[4] == "ITEM: BOX BOUNDS pp pp ff");
  CHECK(lines[8] == "ITEM: ENTRIES index id_i id_j normal_force tangential_force overlap branch_x branch_y branch_z fx fy fz");
  CHECK(lines[9] == "1 " + std::to_string(c.id_i) + " " + std::to_string(c.id_j) +
                        " -0.0040000000000000001 0.125 0.01 0.5 -0.25 0.33333333333333331 1.5 -2 0");
  CHECK(lines[10].rfind("2 ", 0) == 0);
}
