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

void write_all(const fs::path& out) {
  const fs::path vtk = out / "vtk", lmp = out / "lammps";
  fs::remove_all(out);
  fs::create_directories(vtk);
  fs::create_directories(lmp);

  const auto sd = make_output_sample<double>(23);
  io::write_vtp(vtk / "particles.vtp", sd.particles, sd.coordination, sd.extra, 1.5);
  save_expected(vtk / "particles.csv", sd);
  const auto sf = make_output_sample<float>(23);
  io::write_vtp(vtk / "particles_float.vtp", sf.particles, sf.coordination, sf.extra, 1.5);
  save_expected(vtk / "particles_float.csv", sf);
  io::write_vtp(vtk / "empty.vtp", gelmech::dem::particles<double>{});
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
