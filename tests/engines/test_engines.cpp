// engines: gelmech's `liggghts` and `lammps` compatibility modes against LIGGGHTS 3.8.0 and LAMMPS 29Sep2021u2 on
// the reference scenes of tests/reference/engines (docs/engines.md), step by step: x, v, omega, F and torque of
// every atom at every step. Tolerance: 1e-9 of each quantity's scale (its largest |value| over the run) over the
// first 400 steps, as the issue asks; the growth beyond 400 steps is reported (MESSAGE) and bounded loosely.
// The engine data are the stored files, or a live re-run when GELMECH_ENGINE_DATA points at one (engines/live).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gelmech/contact.hpp"
#include "gelmech/dem.hpp"

using namespace gelmech;
using json = nlohmann::json;

namespace {

std::string scene_dir() {
  const char* other = std::getenv("GELMECH_ENGINE_SCENES");  // e.g. longer variants for the growth study
  return other && *other ? std::string(other) : std::string(GELMECH_TEST_SOURCE_DIR) + "/reference/engines";
}
std::string data_dir() {
  const char* live = std::getenv("GELMECH_ENGINE_DATA");
  return live && *live ? std::string(live) : scene_dir();
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot open " << path);
  return json::parse(in);
}

/// frames x atoms x 16 little-endian float64 (tests/reference/engines/README.md).
std::vector<double> read_f64(const std::string& path, std::size_t count) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE_MESSAGE(in.good(), "cannot open " << path);
  std::vector<double> v(count);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(count * sizeof(double)));
  REQUIRE_MESSAGE(static_cast<std::size_t>(in.gcount()) == count * sizeof(double), "short file " << path);
  return v;
}

template <class Real>
std::array<Real, 3> vec(const json& j) {
  return {j.at(0).get<Real>(), j.at(1).get<Real>(), j.at(2).get<Real>()};
}

dem::particles<double> particles_of(const json& scene) {
  dem::particles<double> ps;
  for (const auto& p : scene.at("particles")) {
    const std::string role = p.at("role");
    const dem::motion how =
        role == "free" ? dem::motion::free : role == "frozen" ? dem::motion::frozen : dem::motion::prescribed;
    auto v = vec<double>(p.at("v"));
    if (how == dem::motion::prescribed) v = vec<double>(p.at("move_velocity"));
    ps.add(p.at("id").get<std::int64_t>(), vec<double>(p.at("x")), 0.5 * p.at("diameter").get<double>(),
           p.at("mass").get<double>(), how, 0, v, vec<double>(p.at("omega")), p.value("type", 1) - 1);
  }
  return ps;
}

dem::box<double> box_of(const json& scene) {
  const auto& b = scene.at("box");
  dem::box<double> bx;
  for (int d = 0; d < 3; ++d) {
    bx.lo[d] = b.at("lo").at(d);
    bx.hi[d] = b.at("hi").at(d);
    bx.periodic[d] = b.at("periodic").at(d);
  }
  return bx;
}

contact::liggghts_law<double>::params liggghts_params(const json& c) {
  contact::liggghts_law<double>::params p{};
  p.normal.k_n = c.at("kn");
  p.damping.gamma_n = c.at("gamman");
  p.damping.gamma_t = c.at("gammat");
  p.tangential.k_t = c.at("kt");
  p.tangential.mu = c.at("mu");
  p.rolling.mu_r = c.at("mu_r");
  return p;
}

template <class Law = contact::lammps_law<double>>
typename Law::params lammps_params(const json& c) {
  typename Law::params p{};
  p.normal.k_n = c.at("kn");
  p.cohesion.F0 = c.at("F0");
  if (c.contains("table")) {
    const auto& t = c.at("table");
    REQUIRE(t.at("keyword") == "RSQ");
    REQUIRE(t.at("N").get<int>() == t.at("tablength").get<int>());
    p.cohesion.r_lo = t.at("rlo");
    p.cohesion.cutoff = t.at("cutoff");
    p.cohesion.tablength = t.at("tablength");
  }
  const double damp = c.at("damp");
  p.damping.gamma_n = damp;
  p.damping.gamma_t = c.at("xgammat").get<double>() * damp;
  p.tangential.k_t = c.at("kt");
  p.tangential.mu = c.at("mu");
  p.rolling.k_R = c.at("kR");
  p.rolling.gamma_R = c.at("gammaR");
  p.rolling.mu_R = c.at("muR");
  return p;
}

/// The coefficients of atom types a and b (1-based) of a scene's contact block: a matrix entry's [a-1][b-1], a
/// number as it is (README: `types`).
json pair_contact(const json& c, int a, int b) {
  json out = json::object();
  for (auto it = c.begin(); it != c.end(); ++it)
    out[it.key()] = it.value().is_array() ? it.value().at(a - 1).at(b - 1) : it.value();
  return out;
}

/// The scene's per-type-pair coefficients for one engine's law (one type unless the scene sets `types`).
template <class Law, class ParamsOf>
contact::type_table<Law> table_of(const json& scene, const std::string& engine, ParamsOf params_of) {
  const json& c = scene.at("contact").at(engine);
  const int n = scene.value("types", 1);
  if (n == 1) return contact::type_table<Law>::uniform(params_of(c));
  contact::type_table<Law> t(n);
  for (int a = 1; a <= n; ++a)
    for (int b = a; b <= n; ++b) t.set(a - 1, b - 1, params_of(pair_contact(c, a, b)));
  return t;
}

// max that keeps a NaN: std::max(m, NaN) returns m, so a trajectory gone NaN would pass a "<= tol" check.
double worst(double m, double d) {
  return std::isnan(m) || std::isnan(d) ? std::numeric_limits<double>::quiet_NaN() : std::max(m, d);
}

struct deviation {
  // max |gelmech - engine| / scale for x, v, omega, F, torque, over steps [0, 400] and over the whole run
  std::array<double, 5> first400{}, whole{};
  std::array<double, 5> scale{};
  std::size_t frames = 0;
  std::vector<double> per_frame;  // max over quantities of the relative deviation, per frame
};

/// The scene's plane walls (README: `walls`): with one type the pair law's coefficients (the engines' inputs give
/// the walls the particles' own material), with several those of the wall's type (LIGGGHTS `primitive type T`).
template <class Law>
dem::plane_wall<Law> wall_of(const json& w, const contact::type_table<Law>& lp) {
  typename dem::plane_wall<Law>::params p;
  const std::string axis = w.at("axis");
  REQUIRE_MESSAGE((axis == "x" || axis == "y" || axis == "z"), "wall axis " << axis);
  p.axis = axis[0] - 'x';
  p.position = w.at("position");
  p.side = w.at("side");
  if (w.contains("shear") && !w.at("shear").is_null()) p.shear = vec<double>(w.at("shear"));
  if (lp.types() == 1) return dem::plane_wall<Law>(p, lp(0, 0));
  return dem::plane_wall<Law>(p, lp, w.value("type", 1) - 1);
}

template <class Law, class Terms = dem::no_thermostat>
deviation compare(const json& scene, const std::string& engine, const contact::type_table<Law>& lp,
                  Terms terms = Terms{}) {
  const auto ps = particles_of(scene);
  const std::size_t atoms = ps.size(), frames = scene.at("nsteps").get<std::size_t>() + 1;
  const auto ref = read_f64(data_dir() + "/" + scene.at("name").get<std::string>() + "." + engine + ".f64",
                            frames * atoms * 16);
  dem::settings<double> st;
  st.dt = scene.at("dt");
  st.skin = scene.at("skin");
  if (!scene.at("external").at("gravity").is_null()) st.gravity = vec<double>(scene.at("external").at("gravity"));
  if constexpr (Law::sized_normal) st.time_step_overlap = 0.1;  // Hertz: the guard's stiffness at a large overlap
  if (engine == "liggghts")  // LIGGGHTS' history rule (docs/engines.md 4.31)
    st.contact_distance_factor = scene.at("contact").at("liggghts").at("contact_distance_factor");
  dem::system<Law, Terms> sys(dem::by_type, ps, box_of(scene), lp, st, std::move(terms));
  // the central pair spring of the sliding and rolling scenes: F_a = K (x_b - x_a), F_b = K (x_a - x_b)
  const json& spring = scene.at("external").at("pair_spring");
  std::size_t ia = 0, ib = 0;
  double K = 0;
  if (!spring.is_null()) {
    K = spring.at("K");
    ia = sys.index_of(spring.at("ids").at(0));
    ib = sys.index_of(spring.at("ids").at(1));
  }
  auto extra = [&](auto& s) {
    if (K == 0) return;
    auto& q = s.state_mut();
    for (int k = 0; k < 3; ++k) {
      q.f[3 * ia + k] += K * (q.x[3 * ib + k] - q.x[3 * ia + k]);
      q.f[3 * ib + k] += K * (q.x[3 * ia + k] - q.x[3 * ib + k]);
    }
  };
  sys.setup(extra);  // step 0 with the external forces, as the engines' setup

  deviation dev;
  dev.frames = frames;
  for (std::size_t a = 0; a < atoms; ++a)
    for (std::size_t fr = 0; fr < frames; ++fr)
      for (int q = 0; q < 5; ++q)
        for (int k = 0; k < 3; ++k)
          dev.scale[q] = std::max(dev.scale[q], std::abs(ref[(fr * atoms + a) * 16 + 1 + 3 * q + k]));
  std::vector<std::size_t> index(atoms);
  for (std::size_t a = 0; a < atoms; ++a) index[a] = sys.index_of(static_cast<std::int64_t>(a + 1));
  dev.per_frame.assign(frames, 0.0);
  for (std::size_t fr = 0; fr < frames; ++fr) {
    if (fr > 0) sys.step(extra);
    const auto& p = sys.state();
    for (std::size_t a = 0; a < atoms; ++a) {
      const std::size_t i = index[a];
      const double* r = &ref[(fr * atoms + a) * 16];
      for (int k = 0; k < 3; ++k) {
        const double mine[5] = {p.unwrapped(i, k, sys.domain()), p.v[3 * i + k], p.omega[3 * i + k], p.f[3 * i + k],
                                p.torque[3 * i + k]};
        for (int q = 0; q < 5; ++q) {
          // A quantity that is zero throughout the engine's run (spins in a head-on collision) has scale 0:
          // any deviation from it is infinite, none is 0 (0/0 would be NaN, which worst() keeps).
          const double diff = std::abs(mine[q] - r[1 + 3 * q + k]);
          const double d = dev.scale[q] > 0 ? diff / dev.scale[q]
                                            : (diff == 0 ? 0.0 : std::numeric_limits<double>::infinity());
          dev.whole[q] = worst(dev.whole[q], d);
          dev.per_frame[fr] = worst(dev.per_frame[fr], d);
          if (fr <= 400) dev.first400[q] = worst(dev.first400[q], d);
        }
      }
    }
  }
  return dev;
}

std::string report(const std::string& name, const std::string& engine, const deviation& d) {
  std::ostringstream os;
  os.precision(2);
  os << std::scientific << name << " vs " << engine << " (" << d.frames - 1 << " steps): max deviation / scale "
     << "[x v w F T] first 400 steps:";
  for (double v : d.first400) os << " " << v;
  os << "; whole run:";
  for (double v : d.whole) os << " " << v;
  if (d.frames > 401) {
    os << "; growth (max so far at step):";
    double m = 0;
    std::size_t next = 100;
    for (std::size_t fr = 0; fr < d.frames; ++fr) {
      m = worst(m, d.per_frame[fr]);
      if (fr == next || fr + 1 == d.frames) {
        os << " " << fr << ":" << m;
        next *= 2;
      }
    }
  }
  return os.str();
}

/// The scene with its walls as force terms (the engines define them after gravity, so they follow it here too).
template <class Law>
deviation compare_scene(const json& scene, const std::string& engine, const contact::type_table<Law>& lp) {
  const json walls = scene.value("walls", json::array());
  if (walls.empty()) return compare<Law>(scene, engine, lp);
  using wall_t = dem::plane_wall<Law>;
  if (walls.size() == 1) return compare<Law>(scene, engine, lp, dem::terms<wall_t>(wall_of<Law>(walls[0], lp)));
  REQUIRE_MESSAGE(walls.size() == 2, "the engine test builds scenes with up to two plane walls");
  return compare<Law>(scene, engine, lp,
                      dem::terms<wall_t, wall_t>(wall_of<Law>(walls[0], lp), wall_of<Law>(walls[1], lp)));
}

void check_scene(const std::string& name) {
  const json scene = read_json(scene_dir() + "/" + name + ".json");
  for (const auto& e : scene.at("engines")) {
    const std::string engine = e;
    deviation d;
    if (engine == "liggghts") {
      using law_l = contact::liggghts_law<double>;
      d = compare_scene<law_l>(scene, engine, table_of<law_l>(scene, engine, liggghts_params));
    } else if (scene.at("contact").at(engine).value("normal", std::string("hooke")) == "hertz") {
      using hertz_l = contact::lammps_hertz_law<double>;
      d = compare_scene<hertz_l>(scene, engine, table_of<hertz_l>(scene, engine, lammps_params<hertz_l>));
    } else {
      using law_l = contact::lammps_law<double>;
      d = compare_scene<law_l>(scene, engine, table_of<law_l>(scene, engine, lammps_params<law_l>));
    }
    MESSAGE(report(name, engine, d));
    CAPTURE(engine);
    for (int q = 0; q < 5; ++q) {
      CAPTURE(q);
      // Measured (2026-12): at most 2.9e-14 over every scene and the whole of each run (up to 2000 steps), the
      // engines' own last-bit differences; 1e-12 leaves a margin of 35 and fails on NaN.
      CHECK(d.first400[q] <= 1e-12);
      CHECK(d.whole[q] <= 1e-12);
    }
  }
}

}  // namespace

TEST_CASE("engines::headon: head-on collision") { check_scene("headon"); }
TEST_CASE("engines::oblique_spin: oblique collision with spin") { check_scene("oblique_spin"); }
TEST_CASE("engines::sliding: sustained sliding at the Coulomb cap") { check_scene("sliding"); }
TEST_CASE("engines::rolling_cap: rolling spring reaching its cap") { check_scene("rolling_cap"); }
TEST_CASE("engines::wall_layer: spheres on a frozen wall layer") { check_scene("wall_layer"); }
TEST_CASE("engines::cluster: 50 spheres, periodic x-y, frozen and moving wall layers") { check_scene("cluster"); }
TEST_CASE("engines::cluster_F0: the seed's model (F0 table, k_R = 4 k_t) in LAMMPS") { check_scene("cluster_F0"); }
TEST_CASE("engines::pair_F0: an attractive pair settles at F0/k_n (LAMMPS table)") { check_scene("pair_F0"); }
// Every coefficient distinct (k_n, k_t, gamma_n, gamma_t, mu, mu_r and in LAMMPS k_R, gamma_R, mu_R), two radii
// and masses != 1: a law that swaps two coefficients or mixes up R_i, R_j, R_eff, m_eff fails these (the equal-sphere
// scenes above, with k_n = k_t, gamma_n = gamma_t, mu = mu_r, D = 1, m ~ 1, do not see it).
TEST_CASE("engines::oblique_distinct: big and small sphere, distinct coefficients, three contacts") {
  check_scene("oblique_distinct");
}
TEST_CASE("engines::cluster_distinct: two sizes, periodic x-y, walls, gravity, distinct coefficients") {
  check_scene("cluster_distinct");
}
// Plane walls (LIGGGHTS fix wall/gran primitive zplane, LAMMPS fix wall/gran zplane): a floor with a moving surface
// and a ceiling, two sizes, distinct coefficients; the engines' wall levers and rolling (docs/engines.md 7.6).
TEST_CASE("engines::plane_walls: a sheared floor and a ceiling, two sizes, distinct coefficients") {
  check_scene("plane_walls");
}
// LIGGGHTS' history rule with its default contact_distance_factor 1.0: a separated pair keeps its stale history and
// resumes it at the next contact (docs/engines.md 4.31); gelmech's liggghts mode with the same factor.
TEST_CASE("engines::rattle_cdf1: a pair in and out of contact keeps its stale history (LIGGGHTS, factor 1.0)") {
  check_scene("rattle_cdf1");
}
TEST_CASE("engines::cluster_cdf1: 68 atoms, stale histories through rebuilds and wraps (LIGGGHTS, factor 1.0)") {
  check_scene("cluster_cdf1");
}
// Overlapping wall particles: the engines compute the frozen-frozen and prescribed-frozen pairs and report their
// forces; the compatibility modes do too (dem::wall_pairs::convention).
TEST_CASE("engines::wall_pairs: forces between overlapping frozen and prescribed wall particles") {
  check_scene("wall_pairs");
}
// Hertz (LAMMPS pair granular hertz kn damp): the normal piece written against the slot contract (docs/extending.md).
TEST_CASE("engines::oblique_hertz: big and small sphere, Hertz normal force (LAMMPS)") { check_scene("oblique_hertz"); }
TEST_CASE("engines::cluster_types: two materials, per-type-pair coefficients, two sizes, periodic x-y, walls") {
  check_scene("cluster_types");
}
TEST_CASE("engines::plane_walls_types: two materials, plane walls of material 2 (LIGGGHTS primitive type 2)") {
  check_scene("plane_walls_types");
}
TEST_CASE("engines::cluster_hertz: two sizes, periodic x-y, walls, Hertz normal force (LAMMPS)") {
  check_scene("cluster_hertz");
}
