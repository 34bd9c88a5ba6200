// analysis on the real DEM kernel: a simple-cubic lattice of bonded spheres between two wall layers, compressed
// stepwise and relaxed, whose modulus is known in closed form. Also the per-contact energies, the load-bearing set
// and the contact numbers of the same lattice, and the decompression test of an elastic network.
//
// Geometry: spacing a = D - F0/k_n (every contact rests at delta = F0/k_n, where k_n delta = F0), nx x nx columns
// of nz free spheres, wall layers at z = 0 and z = H0 = (nz + 1) a. Under uniaxial compression with the periodic
// x-y box fixed, the lateral bonds keep their length and each column is nz + 1 springs k_n in series:
// F = k_n dH/(nz + 1) on a column of area a^2, so sigma = k_n dH/((nz + 1) a^2) = (k_n/a) eps with eps = dH/H0.
// The lattice is bonded by F0, so the seed's whole law (friction, rolling) is used; pure compression of aligned
// columns displaces no contact tangentially.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "gelmech/analysis.hpp"
#include "gelmech/contact.hpp"
#include "gelmech/dem.hpp"

using namespace gelmech;

namespace {

using Law = contact::seed_law<double>;
constexpr double F0 = 0.005, kn = 1, a = 1 - F0 / kn;
constexpr int nx = 3, nz = 6;
constexpr double H0 = (nz + 1) * a;
constexpr double area = nx * a * nx * a;

dem::system<Law> lattice() {
  // gamma_n = 2 (per unit effective mass) damps the columns' modes in a few hundred steps at dt = 0.2
  // (critical step 0.76: the kernel accepts up to half of it)
  const Law::params lp{{kn}, {F0}, {2.0, 0.0}, {1.0, 0.5}, {0.5}};
  dem::particles<double> ps;
  std::int64_t id = 1;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j) {
      const double x = (i + 0.5) * a, y = (j + 0.5) * a;
      ps.add(id++, {x, y, 0.0}, 0.5, 1.0, dem::motion::frozen, 1);
      ps.add(id++, {x, y, H0}, 0.5, 1.0, dem::motion::prescribed, 2);
      for (int k = 1; k <= nz; ++k) ps.add(id++, {x, y, k * a}, 0.5, 1.0, dem::motion::free, 0);
    }
  const dem::box<double> b{{0, 0, -1}, {nx * a, nx * a, H0 + 1}, {true, true, false}};
  dem::settings<double> st;
  st.dt = 0.2;
  st.skin = 0.1;
  return dem::system<Law>(ps, b, lp, st);
}

double top_z(const dem::system<Law>& sys) {
  for (std::size_t i = 0; i < sys.state().size(); ++i)
    if (sys.state().group[i] == 2) return sys.state().x[3 * i + 2];
  return 0;
}

/// Moves the top wall to strain eps over 200 steps, stops it and relaxes until the two walls carry the same
/// force to 1e-6 (the seed asks 0.01 %); returns the stress on the top wall (network pushing it up: > 0).
double strain_to(dem::system<Law>& sys, double eps) {
  const int nmove = 200;
  const double dz = (H0 * (1 - eps)) - top_z(sys);
  sys.set_group_velocity(2, {0, 0, dz / (nmove * sys.config().dt)});
  sys.run(nmove);
  sys.set_group_velocity(2, {0, 0, 0});
  for (int k = 0; k < 400; ++k) {
    sys.run(50);
    const double ft = sys.group_force(2)[2], fb = sys.group_force(1)[2];
    const double scale = std::max(std::abs(ft), 1e-12);
    if (std::abs(ft + fb) <= 1e-6 * scale && sys.energies().kinetic <= 1e-20 + 1e-12 * std::abs(ft)) return ft / area;
  }
  FAIL("the lattice did not relax at eps = " << eps);
  return 0;
}

}  // namespace

TEST_CASE("analysis::elastic_modulus: a bonded simple-cubic lattice in the DEM kernel has E = k_n/a") {
  auto sys = lattice();
  std::vector<double> eps{0}, sig{sys.group_force(2)[2] / area};
  for (int s = 1; s <= 10; ++s) {
    const double e = 0.001 * s;
    sig.push_back(strain_to(sys, e));
    eps.push_back((H0 - top_z(sys)) / H0);
  }
  const auto m = analysis::elastic_modulus(eps, sig);
  // each stress is relaxed to 1e-6 of its value; the measured deviation is ~2e-6: 1e-4 leaves a wide margin
  // while a wrong geometry (k_n/D = 1 instead of k_n/a = 1.005, or a column counted twice) is 0.5 % or more off
  CHECK(m.criterion_met);
  CHECK(m.n_points == 11);
  CHECK(m.modulus.value == doctest::Approx(kn / a).epsilon(1e-4));
  CHECK(std::abs(m.intercept.value) < 1e-6 * m.modulus.value);
  // a Hookean network never yields under compression: the curve stays above the offset line
  CHECK(analysis::offset_yield(eps, sig, m).status == analysis::offset_yield_status::not_reached);

  // every free particle has 4 lateral and 2 axial contacts (walls included)
  const auto h = analysis::contact_number_distribution(sys.state(), sys.contact_numbers());
  CHECK(h.n == std::size_t(nx * nx * nz));
  CHECK(h.counts.size() == 7);
  CHECK(h.counts[6] == h.n);
  CHECK(h.mean.value == 6);

  // load-bearing set of the next increment: the 63 axial contacts (9 columns x 7 springs) take up the rise
  // equally; 95 % of it needs ceil(0.95 x 63) = 60 of the 171 contacts (63 axial + 108 lateral)
  const auto before = analysis::contact_energies(sys);
  // the per-contact energies add up to the kernel's own elastic tally
  double sum = 0;
  for (const auto& c : before) sum += c.elastic();
  CHECK(sum == doctest::Approx(sys.energies().elastic()).epsilon(1e-12));
  strain_to(sys, 0.011);
  const auto after = analysis::contact_energies(sys);
  CHECK(before.size() == 171);
  const auto changes = analysis::energy_changes(before, after);
  REQUIRE(changes.size() == 171);
  const auto lb = analysis::load_bearing(changes, analysis::free_particles(sys.state()));
  REQUIRE(lb.loaded);
  CHECK(lb.set_size == 60);
  CHECK(lb.contact_fraction == doctest::Approx(60.0 / 171));
  std::size_t axial = 0;
  const double top = changes[lb.order.front()].rise();
  for (const auto& c : changes) axial += c.rise() > 1e-6 * top ? 1 : 0;
  CHECK(axial == 63);
  // each free particle sits in two axial springs: the 3 left out untouch at most 2 particles
  CHECK(lb.particles_counted == std::size_t(nx * nx * nz));
  CHECK(lb.particles_in_set >= lb.particles_counted - 2);
  // the energy rise of an axial spring: (k_n/2)((delta + d)^2 - delta^2) with d = dH/7 per spring
  const double d = 0.001 * H0 / (nz + 1), delta0 = F0 / kn + 0.010 * H0 / (nz + 1);
  CHECK(top == doctest::Approx(0.5 * kn * ((delta0 + d) * (delta0 + d) - delta0 * delta0)).epsilon(1e-3));
}

TEST_CASE("analysis::region_between_walls and correlation_length on dem::particles") {
  const auto sys = lattice();
  const auto reg = analysis::region_between_walls(sys.state(), sys.domain(), 1, 2);
  CHECK(reg.lo[2] == 0.5);  // inner surfaces of the wall layers
  CHECK(reg.hi[2] == doctest::Approx(H0 - 0.5));
  CHECK(reg.length(0) == doctest::Approx(nx * a));
  CHECK(reg.periodic[0]);
  CHECK(!reg.periodic[2]);
  analysis::box_counting_options<double> o;
  o.sides = {a};
  o.min_cubes = 2;
  const auto r = analysis::correlation_length(sys.state(), reg, o);
  CHECK(r.particles == std::size_t(nx * nx * nz));  // the free particles only (the walls lie on the faces)
  REQUIRE(r.curve.size() == 1);
  CHECK(r.curve[0].grid == std::array<std::size_t, 3>{3, 3, 5});  // floor((H0 - 1)/a) = 5 layers of cubes
  // by volume each centre counts pi D^3/6 (the grid's faces pass through the layers' centres here, so the ratio
  // itself depends on rounding and is not checked)
  CHECK(analysis::correlation_length(sys.state(), reg, o, analysis::density_measure::volume).curve[0].mean ==
        doctest::Approx(r.curve[0].mean * 3.14159265358979 / 6));
  const auto bad = [&] { analysis::region_between_walls(sys.state(), sys.domain(), 1, 7); };
  CHECK_THROWS_WITH_AS(bad(), "gelmech::analysis::region_between_walls: top_group = 7 has no particles",
                       gelmech::invalid_argument);
}

TEST_CASE("analysis::decompression_yield: an elastic lattice recovers every amplitude") {
  // compress to each amplitude, unload stepwise to eps = 0 (the seed's protocol) and hand the unloading branches to
  // decompression_yield: the residual strain is where each branch returns to the stress of the relaxed lattice.
  // A Hookean network recovers it to the relaxation tolerance (stresses agree to 1e-6 of their value, so the
  // zero-stress strain sits within ~1e-6 x amplitude of 0; 1e-6 absolute is far below the 1 % criterion, 4e-5).
  auto sys = lattice();
  const double sig0 = sys.group_force(2)[2] / area;
  std::vector<analysis::stress_strain_curve<double>> branches;
  for (const double A : {0.004, 0.008, 0.012}) {
    analysis::stress_strain_curve<double> b;
    b.stress.push_back(strain_to(sys, A));
    b.strain.push_back((H0 - top_z(sys)) / H0);
    for (int k = 3; k >= 0; --k) {
      b.stress.push_back(strain_to(sys, A * k / 4.0));
      b.strain.push_back((H0 - top_z(sys)) / H0);
    }
    branches.push_back(b);
  }
  const auto r = analysis::decompression_yield(branches, {}, sig0);
  CHECK(!r.yielded);
  CHECK(r.amplitudes[2] == doctest::Approx(0.012).epsilon(1e-9));
  CHECK(r.yield_strain == r.amplitudes[2]);
  for (const double x : r.residual_strains) CHECK(std::abs(x) < 1e-6);
  CHECK(r.yield_stress == doctest::Approx(0.012 * kn / a).epsilon(1e-4));
}
