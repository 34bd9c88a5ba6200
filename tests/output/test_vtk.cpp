// io: VTK PolyData and ParaView collections: the document's structure (arrays, types, one vertex per point),
// values read back exactly from the text, the .pvd of a series lists its frames with relative names, and
// arrays of the wrong size are refused. VTK's own reader checks these files in the output/vtk_reader ctest case
// (check_vtk.py).
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "gelmech/io/vtk.hpp"
#include "output/sample.hpp"
#include "output/scratch.hpp"

namespace io = gelmech::io;
using gelmech_test::make_output_sample;
using gelmech_test::slurp;

namespace {
// The numbers inside <DataArray ... Name="name" ...> ... </DataArray>.
std::vector<double> array_values(const std::string& doc, const std::string& name) {
  const std::regex re("<DataArray [^>]*Name=\"" + name + "\"[^>]*>([^<]*)</DataArray>");
  std::smatch m;
  REQUIRE(std::regex_search(doc, m, re));
  std::istringstream in(m[1].str());
  std::vector<double> v;
  for (std::string w; in >> w;) {
    double x = 0;
    REQUIRE(io::detail::parse_double(w, x));
    v.push_back(x);
  }
  return v;
}

std::string array_tag(const std::string& doc, const std::string& name) {
  const std::regex re("<DataArray [^>]*Name=\"" + name + "\"[^>]*>");
  std::smatch m;
  REQUIRE(std::regex_search(doc, m, re));
  return m[0].str();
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

TEST_CASE_TEMPLATE("io::vtk: a vtp document holds every array, exactly", Real, float, double) {
  const auto s = make_output_sample<Real>(9);
  const auto& p = s.particles;
  std::ostringstream os;
  io::write_vtp_document(os, p, s.coordination, s.extra, 2.5);
  const std::string doc = os.str();
  CHECK(doc.find("<Piece NumberOfPoints=\"9\" NumberOfVerts=\"9\"") != std::string::npos);
  const std::string real = std::is_same_v<Real, float> ? "Float32" : "Float64";
  CHECK(array_tag(doc, "position").find("type=\"" + real + "\" Name=\"position\" NumberOfComponents=\"3\"") != std::string::npos);
  CHECK(array_tag(doc, "coordination").find("Int32") != std::string::npos);
  CHECK(array_tag(doc, "id").find("Int64") != std::string::npos);
  CHECK(array_tag(doc, "stress_zz").find("Float64") != std::string::npos);

  const auto x = array_values(doc, "position"), v = array_values(doc, "velocity"), r = array_values(doc, "radius");
  const auto z = array_values(doc, "coordination"), id = array_values(doc, "id"), g = array_values(doc, "group");
  const auto e0 = array_values(doc, "stress_zz"), e1 = array_values(doc, "cluster");
  REQUIRE(x.size() == 27);
  REQUIRE(v.size() == 27);
  for (std::size_t i = 0; i < 27; ++i) {
    CHECK(static_cast<Real>(x[i]) == p.x[i]);
    CHECK(static_cast<Real>(v[i]) == p.v[i]);
  }
  for (std::size_t i = 0; i < 9; ++i) {
    CHECK(static_cast<Real>(r[i]) == p.radius[i]);
    CHECK(z[i] == s.coordination[i]);
    CHECK(id[i] == double(p.id[i]));
    CHECK(g[i] == p.group[i]);
    CHECK(e0[i] == s.extra[0].values[i]);
    CHECK(e1[i] == s.extra[1].values[i]);
  }
  const auto conn = array_values(doc, "connectivity"), off = array_values(doc, "offsets");
  for (std::size_t i = 0; i < 9; ++i) {
    CHECK(conn[i] == double(i));
    CHECK(off[i] == double(i + 1));
  }
  CHECK(array_values(doc, "TimeValue") == std::vector<double>{2.5});
}

TEST_CASE("io::vtk: without coordination, extras or time those arrays are absent") {
  const auto s = make_output_sample<double>(2);
  std::ostringstream os;
  io::write_vtp_document(os, s.particles);
  CHECK(os.str().find("coordination") == std::string::npos);
  CHECK(os.str().find("FieldData") == std::string::npos);
  CHECK(os.str().find("Name=\"group\"") != std::string::npos);
}

TEST_CASE("io::vtk: write_vtp checks sizes and names before touching the file") {
  const auto d = gelmech_test::scratch_dir("vtk_checks");
  const auto s = make_output_sample<double>(4);
  const auto path = d / "p.vtp";
  io::write_vtp(path, s.particles, s.coordination, s.extra);
  const std::string before = slurp(path);
  CHECK(message_of([&] { io::write_vtp(path, s.particles, std::vector<int>(5, 0)); }) ==
        "gelmech::io::write_vtp: coordination.size() = 5 must equal the number of particles N = 4");
  CHECK(message_of([&] { io::write_vtp(path, s.particles, {}, {{"velocity", {1, 2, 3, 4}}}); }) ==
        "gelmech::io::write_vtp: extra[0].name = 'velocity' is a standard column");
  CHECK_THROWS_AS(io::write_vtp(path, s.particles, {}, {{"a<b", {1, 2, 3, 4}}}), gelmech::invalid_argument);
  CHECK_THROWS_AS(io::write_vtp(path, s.particles, {}, {{"ok", {1, 2}}}), gelmech::invalid_argument);
  CHECK(slurp(path) == before);
}

TEST_CASE("io::vtk: a series writes numbered frames and a pvd listing them with their times") {
  const auto d = gelmech_test::scratch_dir("vtk_series");
  io::vtp_series series(d / "gel.pvd");
  for (unsigned k = 0; k < 3; ++k) {
    const auto s = make_output_sample<double>(5, k);
    const auto frame = series.write(0.25 * k, s.particles, s.coordination);
    CHECK(frame == d / ("gel_00000" + std::to_string(k) + ".vtp"));
  }
  CHECK(gelmech_test::listing(d) ==
        std::vector<std::string>{"gel.pvd", "gel_000000.vtp", "gel_000001.vtp", "gel_000002.vtp"});
  CHECK(slurp(d / "gel.pvd") ==
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n"
        "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"gel_000000.vtp\"/>\n"
        "    <DataSet timestep=\"0.25\" group=\"\" part=\"0\" file=\"gel_000001.vtp\"/>\n"
        "    <DataSet timestep=\"0.5\" group=\"\" part=\"0\" file=\"gel_000002.vtp\"/>\n"
        "  </Collection>\n"
        "</VTKFile>\n");
  CHECK(array_values(slurp(d / "gel_000002.vtp"), "TimeValue") == std::vector<double>{0.5});
  const auto s = make_output_sample<double>(5);
  CHECK_THROWS_AS(series.write(std::nan(""), s.particles), gelmech::invalid_argument);
  CHECK(series.entries().size() == 3);

  io::write_pvd(d / "odd.pvd", {{0.1, "sub dir/a&b.vtp"}});
  CHECK(slurp(d / "odd.pvd").find("file=\"sub dir/a&amp;b.vtp\"") != std::string::npos);
  CHECK_THROWS_AS(io::write_pvd(d / "bad.pvd", {{INFINITY, "a.vtp"}}), gelmech::invalid_argument);
}
