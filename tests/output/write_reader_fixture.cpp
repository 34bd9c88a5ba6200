// Writes the files that the external readers check (check_vtk.py with VTK, read_dump.lmp with LAMMPS)
// together with the values they must find, as CSV (exact: max_digits10 digits).
//   output_reader_fixture <out dir>   ->  <out>/vtk/...  <out>/lammps/...
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "gelmech/io/csv.hpp"
#include "gelmech/io/gsd.hpp"
#include "gelmech/io/lammps_dump.hpp"
#include "gelmech/io/vtk.hpp"
#include "output/sample.hpp"

namespace fs = std::filesystem;
namespace io = gelmech::io;
using gelmech_test::make_output_sample;
using gelmech_test::output_sample;

namespace {

template <class Real>
void save_expected(const fs::path& path, const output_sample<Real>& s) {
  io::csv_table t("expected", {"id", "type", "group", "x", "y", "z", "radius", "vx", "vy", "vz", "coordination",
                               "stress_zz", "cluster"});
  const auto& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)  // Real -> double is exact for float and double
    t.add_row({std::int64_t(p.id[i]), std::int64_t(p.group[i] + 1), std::int64_t(p.group[i]), double(p.x[3 * i]),
               double(p.x[3 * i + 1]), double(p.x[3 * i + 2]), double(p.radius[i]), double(p.v[3 * i]),
               double(p.v[3 * i + 1]), double(p.v[3 * i + 2]), std::int64_t(s.coordination[i]), s.extra[0].values[i],
               s.extra[1].values[i]});
  t.save(path);
}

/// The bounds a dump must carry: the box along periodic axes; along bounded ones the box, widened to enclose
/// the whole sphere of every particle whose centre is outside [lo, hi) (LAMMPS loses such atoms).
template <class Real>
void save_expected_box(const fs::path& path, const output_sample<Real>& s) {
  io::csv_table t("expected_box", {"lo", "hi", "periodic"});
  const auto& p = s.particles;
  for (int d = 0; d < 3; ++d) {
    Real lo = s.box.lo[d], hi = s.box.hi[d];
    for (std::size_t i = 0; i < p.size() && !s.box.periodic[d]; ++i) {
      if (p.x[3 * i + d] < s.box.lo[d]) lo = std::min(lo, Real(p.x[3 * i + d] - p.radius[i]));
      if (p.x[3 * i + d] >= s.box.hi[d]) hi = std::max(hi, Real(p.x[3 * i + d] + p.radius[i]));
    }
    t.add_row({double(lo), double(hi), std::int64_t(s.box.periodic[d])});
  }
  t.save(path);
}

/// A contact network on the sample: contact c joins particles (c, c + 1 + c % 3), with a branch vector that
/// crosses the periodic boundary for every third one, and forces that need all digits.
gelmech::dem::contact_force<double> sample_contact(const output_sample<double>& s, std::size_t c) {
  gelmech::dem::contact_force<double> e;
  e.i = c;
  e.j = c + 1 + c % 3;
  e.id_i = s.particles.id[e.i];
  e.id_j = s.particles.id[e.j];
  e.branch = {0.1 + 0.01 * double(c), -0.3 / 7, c % 3 == 0 ? -9.0 : 1.0 / 3};
  e.overlap = 1e-3 / double(c + 1);
  e.normal = (c % 2 ? -1.0 : 1.0) * 0.01 / double(c + 3);
  e.tangential = 0.004 / double(c + 1);
  return e;
}

/// The contacts and where their two points must be (x_i and x_i + branch).
void save_expected_contacts(const fs::path& path, const output_sample<double>& s,
                            const std::vector<gelmech::dem::contact_force<double>>& c) {
  io::csv_table t("expected_contacts", {"id_i", "id_j", "xi", "yi", "zi", "bx", "by", "bz", "normal_force",
                                        "tangential_force", "overlap"});
  for (const auto& e : c)
    t.add_row({e.id_i, e.id_j, s.particles.x[3 * e.i], s.particles.x[3 * e.i + 1], s.particles.x[3 * e.i + 2],
               e.branch[0], e.branch[1], e.branch[2], e.normal, e.tangential, e.overlap});
  t.save(path);
}

/// A GSD frame's particles in storage order (the reader must find them in increasing id) with their images.
void save_expected_gsd(const fs::path& path, const output_sample<double>& s, std::uint64_t step,
                       const std::vector<double>& log) {
  io::csv_table t("expected_gsd", {"step", "id", "group", "x", "y", "z", "vx", "vy", "vz", "ix", "iy", "iz",
                                   "radius", "mass", "log_a", "log_b"});
  const auto& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    t.add_row({std::int64_t(step), std::int64_t(p.id[i]), std::int64_t(p.group[i]), p.x[3 * i], p.x[3 * i + 1],
               p.x[3 * i + 2], p.v[3 * i], p.v[3 * i + 1], p.v[3 * i + 2], std::int64_t(p.image[3 * i]),
               std::int64_t(p.image[3 * i + 1]), std::int64_t(p.image[3 * i + 2]), p.radius[i], p.mass[i], log[0],
               log[1]});
  t.save(path);
}

/// Frame k of the GSD fixture: the sample, stored in reverse id order, with image counts and one particle each
/// just below lo and at hi of the periodic x axis (the kernel wraps at list rebuilds only).
output_sample<double> gsd_sample(unsigned k) {
  auto s = make_output_sample<double>(23, k);
  gelmech::dem::particles<double> r;
  const auto& p = s.particles;
  for (std::size_t i = p.size(); i-- > 0;) {
    r.add(p.id[i], {p.x[3 * i], p.x[3 * i + 1], p.x[3 * i + 2]}, p.radius[i], 1.0 + 0.125 * double(i % 4), p.mode[i],
          p.group[i], {p.v[3 * i], p.v[3 * i + 1], p.v[3 * i + 2]});
    r.image[r.image.size() - 3] = static_cast<std::int32_t>(i % 5) - 2;
    r.image[r.image.size() - 2] = static_cast<std::int32_t>(k) - static_cast<std::int32_t>(i % 2);
  }
  r.x[3 * 2] = s.box.lo[0] - 0.01 * (k + 1);
  r.x[3 * 5] = s.box.hi[0];
  s.particles = r;
  return s;
}

void write_gsd(const fs::path& dir) {
  const std::vector<std::string> types{"network", "bottom_wall", "top_wall"}, logs{"a", "b"};
  {
    io::gsd_trajectory t(dir / "traj.gsd", types, logs);
    for (unsigned k = 0; k < 3; ++k) {
      const auto s = gsd_sample(k);
      const std::vector<double> log{0.1 * k + 1.0 / 3, -double(k)};
      t.append(100 * k, s.box, s.particles, log);
      save_expected_gsd(dir / ("traj_" + std::to_string(k) + ".csv"), s, 100 * k, log);
    }
  }
  // resumed at step 100: frame 2 is dropped and two others follow; 300 frames grow the index past its first block
  fs::copy_file(dir / "traj.gsd", dir / "resumed.gsd");
  auto t = io::gsd_trajectory::resume(dir / "resumed.gsd", types, logs, 100);
  for (unsigned k = 2; k < 300; ++k) {
    const auto s = gsd_sample(k + 10);
    const std::vector<double> log{double(k) / 7, 1e-300 * k};
    t.append(1000 + k, s.box, s.particles, log);
    if (k < 4 || k == 299) save_expected_gsd(dir / ("resumed_" + std::to_string(k) + ".csv"), s, 1000 + k, log);
  }
}

void write_all(const fs::path& out) {
  const fs::path vtk = out / "vtk", lmp = out / "lammps", gsd = out / "gsd";
  fs::remove_all(out);
  fs::create_directories(vtk);
  fs::create_directories(lmp);
  fs::create_directories(gsd);
  write_gsd(gsd);

  const auto sd = make_output_sample<double>(23);
  io::write_vtp(vtk / "particles.vtp", sd.particles, sd.coordination, sd.extra, 1.5);
  save_expected(vtk / "particles.csv", sd);
  const auto sf = make_output_sample<float>(23);
  io::write_vtp(vtk / "particles_float.vtp", sf.particles, sf.coordination, sf.extra, 1.5);
  save_expected(vtk / "particles_float.csv", sf);
  io::write_vtp(vtk / "empty.vtp", gelmech::dem::particles<double>{});
  std::vector<gelmech::dem::contact_force<double>> contacts;
  for (std::size_t c = 0; c < 12; ++c) contacts.push_back(sample_contact(sd, c));
  io::write_contact_vtp(vtk / "contacts.vtp", sd.particles, contacts, 2.5);
  save_expected_contacts(vtk / "contacts.csv", sd, contacts);
  io::vtp_series series(vtk / "series.pvd");
  for (unsigned k = 0; k < 3; ++k) {
    const auto s = make_output_sample<double>(7 + k, k);
    series.write(0.125 * k, s.particles, s.coordination, s.extra);
    save_expected(vtk / ("series_" + std::to_string(k) + ".csv"), s);
  }

  // LAMMPS: one single-frame file and a three-frame file (same ids in every frame, as a trajectory has).
  auto s7 = make_output_sample<double>(23, 7);
  s7.particles.x[3 * 4 + 2] = s7.box.hi[2];  // a centre exactly at hi: LAMMPS would lose it without the widening
  io::write_lammps_dump(lmp / "single.dump", 7, s7.particles, s7.box, s7.coordination, s7.extra);
  save_expected(lmp / "single_7.csv", s7);
  save_expected_box(lmp / "single_7_box.csv", s7);
  for (unsigned k = 0; k < 3; ++k) {
    const auto s = make_output_sample<double>(23, k);
    io::append_lammps_dump(lmp / "traj.dump", 100 * k, s.particles, s.box, s.coordination, s.extra);
    save_expected(lmp / ("traj_" + std::to_string(100 * k) + ".csv"), s);
    save_expected_box(lmp / ("traj_" + std::to_string(100 * k) + "_box.csv"), s);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <out dir>\n", argv[0]);
    return 2;
  }
  try {
    write_all(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "output_reader_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
