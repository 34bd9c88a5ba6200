// Tests of the consolidation experiment: the scene (Table I defaults, validation naming the parameter, JSON and
// overrides), the initial configuration (no overlaps, phi0, wall layers), the protocol on a tiny network (static
// equilibrium at the walls, checkpoint round trip bitwise), and the evaluation glue on measurements with a known
// answer.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gelmech/protocol.hpp>

using namespace gelmech;
using protocol::scene;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

scene tiny_scene() {
  scene s;
  s.n = 200;
  s.phi_targets = {0.2, 0.26};
  s.strain_increment = 1e-3;
  s.max_test_strain = 0.004;
  s.probe_every = 2;
  s.max_hold_steps = 3000;
  s.max_relax_steps = 3000;
  s.F0 = 0.025;
  s.snapshot = 0;
  return s;
}

// The last target's test (its reports from seen[first] on, phase "test at phi 0.26"; total: the run's steps): from
// its second increment on (the first one's report has only the estimate: a suspension's test ends at the second) and
// while increments remain, its reports never say that nothing remains, and their estimate of the remaining steps is
// within a factor of 3 of what actually remained (measured: 1.7-1.8 with the default window, the estimate's floor;
// 0.38-0.78 with windows of 25 steps, from the test's own increments, where the estimate before this said 0).
void check_last_test(const std::vector<protocol::progress_info>& seen, std::size_t first, double total) {
  std::vector<const protocol::progress_info*> last_test;
  for (std::size_t k = first; k < seen.size(); ++k)
    if (seen[k].phase.find("test at phi 0.26") == 0) last_test.push_back(&seen[k]);
  REQUIRE(last_test.size() >= 3);
  for (std::size_t k = 1; k + 1 < last_test.size(); ++k) {
    const double actual = total - last_test[k]->steps_done;
    const double ratio = last_test[k]->steps_remaining / actual;
    MESSAGE("report ", k, " of the last test: remaining ", last_test[k]->steps_remaining, " of ", actual);
    CHECK(actual > 0);
    CHECK(ratio >= 1.0 / 3);  // fails on NaN
    CHECK(ratio <= 3.0);
  }
}

// A measurement's JSON with its costs' wall seconds zeroed (the steps stay compared).
nlohmann::json without_seconds(const protocol::phi_measurement& m) {
  auto j = protocol::to_json(m);
  for (auto& [stage, c] : j["costs"].items()) c[1] = 0;  // [steps, seconds]
  return j;
}

// Runs the scene in `work` (resumed if asked) and kills it (an exception from the progress callback) at the
// `at`-th progress report whose phase begins with `phase`; CHECKs that it died there.
struct killed {};
template <class Law>
void run_until_killed(const scene& s, const std::filesystem::path& work, bool resume, const std::string& phase,
                      int at) {
  int seen = 0;
  protocol::progress_callback die = [&](const protocol::progress_info& p) {
    if (p.phase.rfind(phase, 0) == 0 && ++seen == at) throw killed{};
  };
  auto run = [&] { protocol::run_scene<Law, dem::langevin<double>>(s, work, resume, die); };
  CHECK_THROWS_AS(run(), killed);
}

}  // namespace

TEST_CASE("protocol::scene: the defaults are Table I and the Gilabert bound holds by the stated margin") {
  const scene s;
  CHECK_NOTHROW(s.validate());
  CHECK(s.F0 == 0.005);
  CHECK(s.kt == 1);
  CHECK(s.mu == 0.5);
  CHECK(s.mu_r == 0.5);
  CHECK(s.V_over_V0 == 0.6);
  CHECK(s.phi0 == 0.06);
  // sqrt(m D / F0) * 2 V0 / H_min = 0.05 / margin, by construction of V0 (to rounding).
  CHECK(s.gilabert_number() == doctest::Approx(0.05 / s.gilabert_margin).epsilon(1e-12));
  // kT = (0.6 V0)^2 m.
  CHECK(s.kT() == doctest::Approx(0.36 * s.wall_speed() * s.wall_speed()).epsilon(1e-14));
  // phi0 = N (pi/6) / (L^2 H0) and H0 / L = aspect.
  const double L = s.box_side(), H = s.initial_gap();
  CHECK(double(s.n) * scene::pi / 6 / (L * L * H) == doctest::Approx(0.06).epsilon(1e-13));
  CHECK(H / L == doctest::Approx(s.aspect).epsilon(1e-13));
  const scene p = protocol::paper_preset();
  CHECK_NOTHROW(p.validate());
  CHECK(p.n == 20000);
  CHECK(p.box_side() == 30);
  CHECK(p.initial_gap() == doctest::Approx(20000 * scene::pi / 6 / (0.06 * 900)).epsilon(1e-13));  // 193.9 D
}

TEST_CASE("protocol::scene: bad values are refused, naming the parameter and the value") {
  scene s;
  s.mu = -1;
  CHECK(error_of([&] { s.validate(); }).find("gelmech::protocol::scene: mu = -1 must be finite and >= 0") != std::string::npos);
  s = scene{};
  s.phi_targets = {0.3, 0.2};
  CHECK(error_of([&] { s.validate(); }).find("phi_targets = 0.2") != std::string::npos);
  s = scene{};
  s.restitution = 0;
  CHECK(error_of([&] { s.validate(); }).find("restitution = 0") != std::string::npos);
  s = scene{};
  s.V0 = 1;  // far too fast for F0 = 0.005
  CHECK(error_of([&] { s.validate(); }).find("must be < 0.05") != std::string::npos);
  s = scene{};
  CHECK(error_of([&] { protocol::apply_override(s, "mue=0.3"); }).find("mue is not a scene parameter") !=
        std::string::npos);
  // Did you mean: the nearest key for a slip of one or two letters, nothing for a word that is no key at all.
  CHECK(error_of([&] { protocol::apply_override(s, "mue=0.3"); }).find("did you mean mu?") != std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "equilibrum_rtol=1e-3"); })
            .find("did you mean equilibrium_rtol?") != std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "Max_Hold_Step=100"); }).find("did you mean max_hold_steps?") !=
        std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "temperature=1"); }).find("--print-scene lists them") !=
        std::string::npos);
  CHECK(protocol::nearest_scene_key("dt") == "dt_fraction");  // the one key it begins
  CHECK(protocol::nearest_scene_key("xyz") == "");
  CHECK(protocol::nearest_scene_key("phi_target") == "phi_targets");
  CHECK(protocol::nearest_scene_key("rollin") == "rolling");
  CHECK(protocol::scene_keys().size() == protocol::to_json(scene{}).size());  // every key, once
  CHECK(error_of([&] { protocol::apply_override(s, "n=abc"); }).find("n = \"abc\" has the wrong type") !=
        std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "rolling=maybe"); }).find("rolling = maybe") !=
        std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "novalue"); }).find("must be key=value") != std::string::npos);
  CHECK(error_of([&] { protocol::read_scene_file("/nonexistent/scene.json"); }).find("cannot be opened") !=
        std::string::npos);
}

TEST_CASE("protocol::scene: numbers are not coerced: integers are integral and in range, flags are booleans") {
  scene s;
  CHECK(error_of([&] { protocol::apply_override(s, "n=100.7"); }).find("n = 100.7 must be an integer") !=
        std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "threads=1.9"); }).find("threads = 1.9 must be an integer") !=
        std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "equilibrium_window=true"); })
            .find("equilibrium_window = true has the wrong type (expected an integer)") != std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "probe_every=4294967296"); })
            .find("probe_every = 4294967296 must be an integer in [-2147483648, 2147483647]") != std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "seed=-1"); })
            .find("seed = -1 must be an integer in [0, 18446744073709551615]") != std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "seed=1.8446744073709552e19"); }).find("seed = ") !=
        std::string::npos);  // 2^64 as a double: one past the range
  CHECK(error_of([&] { protocol::apply_override(s, "brownian=1"); })
            .find("brownian = 1 has the wrong type (expected true or false)") != std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "mu=true"); })
            .find("mu = true has the wrong type (expected a number)") != std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "phi_targets=[0.2,true]"); })
            .find("phi_targets = [0.2,true] has the wrong type") != std::string::npos);
  CHECK(error_of([&] { protocol::apply_override(s, "threads=100000"); }).empty());  // in int's range ...
  CHECK(error_of([&] { s.validate(); }).find("threads = 100000 must lie in [0, 1024]") != std::string::npos);  // ...
  // Integral values in any JSON spelling are taken exactly (2e4 is 20000); the set of stated keys is reported.
  scene t;
  std::set<std::string> stated;
  protocol::apply_override(t, "n=2e4", &stated);
  protocol::apply_override(t, "seed=18446744073709551615", &stated);
  protocol::apply_override(t, "max_hold_steps=-0.0", &stated);
  CHECK(t.n == 20000);
  CHECK(t.seed == 18446744073709551615ull);
  CHECK(t.max_hold_steps == 0);
  CHECK(stated == std::set<std::string>{"max_hold_steps", "n", "seed"});
  CHECK(!stated.count("F0"));
}

TEST_CASE("protocol::scene: JSON round trip and command-line overrides") {
  scene s;
  protocol::apply_override(s, "n=1234");
  protocol::apply_override(s, "phi_targets=[0.15,0.25]");
  protocol::apply_override(s, "rolling=reff");
  protocol::apply_override(s, "name=my run");
  protocol::apply_override(s, "brownian=false");
  protocol::apply_override(s, "F0=0.025");
  CHECK(s.n == 1234);
  CHECK(s.phi_targets == std::vector<double>{0.15, 0.25});
  CHECK(s.rolling == protocol::rolling_model::reff);
  CHECK(s.name == "my run");
  CHECK(!s.brownian);
  CHECK(s.F0 == 0.025);
  const auto j = protocol::to_json(s);
  scene t;
  protocol::apply_json(t, j);
  CHECK(protocol::to_json(t) == j);
  // A file with comments, applied over a preset.
  const auto path = std::filesystem::temp_directory_path() / "gelmech_test_scene.json";
  {
    std::ofstream f(path);
    f << "{\n  // the seed's stronger attraction\n  \"F0\": 0.025, \"mu_r\": 0.25\n}\n";
  }
  const scene u = protocol::read_scene_file(path.string(), protocol::paper_preset());
  CHECK(u.F0 == 0.025);
  CHECK(u.mu_r == 0.25);
  CHECK(u.n == 20000);
  std::filesystem::remove(path);
}

TEST_CASE("protocol::initial configuration: N spheres without overlap at phi0 between two wall layers") {
  scene s;
  s.n = 800;
  const auto c = protocol::make_initial_configuration(s);
  const auto& p = c.particles;
  const double L = c.side, H = c.gap;
  const auto nw = static_cast<std::size_t>(std::floor(L));
  REQUIRE(c.wall_particles == nw * nw);
  REQUIRE(p.size() == 800 + 2 * nw * nw);
  std::size_t free = 0, bottom = 0, top = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.group[i] == protocol::network) {
      ++free;
      CHECK(p.mode[i] == dem::motion::free);
      CHECK(p.x[3 * i + 2] >= 1.0);
      CHECK(p.x[3 * i + 2] <= H - 1.0);
    } else {
      CHECK(p.mode[i] == dem::motion::prescribed);
      const double z = p.x[3 * i + 2];
      if (p.group[i] == protocol::bottom_wall) {
        ++bottom;
        CHECK(z == 0.0);
      }
      if (p.group[i] == protocol::top_wall) {
        ++top;
        CHECK(z == H);
      }
    }
  }
  CHECK(free == 800);
  CHECK(bottom == nw * nw);
  CHECK(top == nw * nw);
  CHECK(double(free) * scene::pi / 6 / (L * L * H) == doctest::Approx(s.phi0).epsilon(1e-13));
  // No two free spheres overlap (periodic x-y), brute force over all pairs.
  double dmin2 = 1e300;
  for (std::size_t i = 0; i < 800; ++i)
    for (std::size_t j = i + 1; j < 800; ++j) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = p.x[3 * i + k] - p.x[3 * j + k];
        if (k < 2) d -= L * std::round(d / L);
        d2 += d * d;
      }
      dmin2 = std::min(dmin2, d2);
    }
  CHECK(dmin2 >= 1.0);
  // Deterministic in the seed; another seed places differently.
  const auto c2 = protocol::make_initial_configuration(s);
  CHECK(c2.particles.x == p.x);
  s.seed = 2;
  const auto c3 = protocol::make_initial_configuration(s);
  CHECK(c3.particles.x != p.x);
}

TEST_CASE("protocol::spatial order: the free particles sorted by cells, every array with its particle") {
  scene s;
  s.n = 800;
  // Which scenes sort: "auto" from spatial_order_min_particles particles on (free and wall).
  CHECK_FALSE(protocol::orders_by_cells(scene{}));  // the default scene: 1000 + 2 x 100 particles
  scene big;
  big.n = 5000;
  CHECK(protocol::total_particles(big) >= double(protocol::spatial_order_min_particles));
  CHECK(protocol::orders_by_cells(big));
  big.spatial_order = "placement";
  CHECK_FALSE(protocol::orders_by_cells(big));
  s.spatial_order = "cells";
  CHECK(protocol::orders_by_cells(s));
  scene bad;
  bad.spatial_order = "morton";
  CHECK(error_of([&] { bad.validate(); }) ==
        "gelmech::protocol::scene: spatial_order = morton must be auto, cells or placement");

  // Every array follows its particle: give each particle distinct values of every field (functions of its id).
  auto c = protocol::make_initial_configuration(s);
  auto& p = c.particles;
  const std::size_t n = p.size();
  auto value = [](std::int64_t id, int k) { return 0.001 * double(id) + 1e-7 * k; };
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      p.v[3 * i + k] = value(p.id[i], k);
      p.omega[3 * i + k] = value(p.id[i], 3 + k);
      p.f[3 * i + k] = value(p.id[i], 6 + k);
      p.torque[3 * i + k] = value(p.id[i], 9 + k);
      p.image[3 * i + k] = static_cast<std::int32_t>(p.id[i] % 7) + k;
    }
    p.radius[i] = 0.5 + 1e-6 * double(p.id[i]);
    p.mass[i] = 1 + 1e-5 * double(p.id[i]);
    if (p.group[i] == protocol::network) p.group[i] = static_cast<std::int32_t>(10 + p.id[i] % 5);
  }
  const auto before = p;
  protocol::order_by_cells(c);
  REQUIRE(p.size() == n);
  std::vector<std::size_t> where(n + 1);
  for (std::size_t i = 0; i < n; ++i) where[static_cast<std::size_t>(before.id[i])] = i;
  std::set<std::int64_t> ids(p.id.begin(), p.id.end());
  CHECK(ids.size() == n);
  std::size_t moved = 0, mismatched = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t o = where[static_cast<std::size_t>(p.id[i])];
    moved += o != i;
    bool same = p.radius[i] == before.radius[o] && p.mass[i] == before.mass[o] && p.mode[i] == before.mode[o] &&
                p.group[i] == before.group[o];
    for (int k = 0; k < 3; ++k)
      same = same && p.x[3 * i + k] == before.x[3 * o + k] && p.v[3 * i + k] == before.v[3 * o + k] &&
             p.omega[3 * i + k] == before.omega[3 * o + k] && p.f[3 * i + k] == before.f[3 * o + k] &&
             p.torque[3 * i + k] == before.torque[3 * o + k] && p.image[3 * i + k] == before.image[3 * o + k];
    mismatched += !same;
  }
  CHECK(mismatched == 0);
  CHECK(moved > 700);  // the placement order is random: almost every free particle moves
  // The wall layers keep their places after the free particles; the free ones run through the cells in order.
  for (std::size_t i = s.n; i < n; ++i) CHECK(p.id[i] == before.id[i]);
  const double L = c.side, nc = std::floor(L);
  auto key = [&](std::size_t i) {
    const double cx = std::min(nc - 1, std::floor(p.x[3 * i] * nc / L));
    const double cy = std::min(nc - 1, std::floor(p.x[3 * i + 1] * nc / L));
    return (std::floor(p.x[3 * i + 2]) * nc + cy) * nc + cx;
  };
  std::size_t descents = 0;
  for (std::size_t i = 1; i < static_cast<std::size_t>(s.n); ++i) descents += key(i) < key(i - 1);
  CHECK(descents == 0);
}

TEST_CASE("protocol::spatial order: the same physics in either order, to round-off") {
  // The kernel keys its noise and its pair histories by id, so a reordered state runs the same trajectory up to
  // the order of the force sums: after 3000 steps of compression (phi0 = 0.3, ~280 contacts at the end, Brownian
  // noise, friction and rolling) the positions by id agree to 1e-11 D (measured 8.9e-14: round-off carried by the
  // chaos of 3000 steps; the bound leaves a factor 110), while another noise seed moves them by 1.5 D.
  scene s = tiny_scene();
  s.phi0 = 0.3;  // dense enough for many contacts per particle within the 3000 steps
  s.phi_targets = {0.35};
  s.kt = 0.7;  // every coefficient distinct (k_t != k_n, mu != mu_r)
  s.mu = 0.4;
  s.mu_r = 0.3;
  const auto c0 = protocol::make_initial_configuration(s);
  auto c1 = c0;
  protocol::order_by_cells(c1);
  using law = protocol::consolidation_law<contact::seed_convention>;
  using sys_t = dem::system<law, dem::langevin<double>>;
  auto run = [&](const protocol::initial_configuration& c, std::uint64_t seed) {
    dem::settings<double> st;
    st.dt = 0.05;
    st.skin = s.skin;
    const double kT = 1e-4;
    sys_t sys(c.particles, c.box, protocol::law_params<law>(s), st, dem::langevin<double>({kT, 100.0, true, seed}));
    sys.set_group_velocity(protocol::bottom_wall, {0, 0, 0.01});
    sys.set_group_velocity(protocol::top_wall, {0, 0, -0.01});
    sys.run(3000);
    std::vector<double> x(3 * c.particles.size());
    const auto& p = sys.state();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int k = 0; k < 3; ++k) x[3 * std::size_t(p.id[i] - 1) + k] = p.unwrapped(i, k, sys.domain());
    return x;
  };
  const auto a = run(c0, 7), b = run(c1, 7), other = run(c0, 8);
  double dab = 0, dother = 0;  // largest differences; a NaN is kept (it fails both checks)
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double d = std::abs(a[k] - b[k]), e = std::abs(a[k] - other[k]);
    if (!(d <= dab)) dab = d;
    if (!(e <= dother)) dother = e;
  }
  CHECK(dab <= 1e-11);
  CHECK(dother >= 1e-6);
}

TEST_CASE("protocol::consolidation: the first test's strains, a checkpoint continues bitwise") {
  const scene s = tiny_scene();
  using law = protocol::consolidation_law<contact::seed_convention>;
  using run_t = protocol::consolidation<law, dem::langevin<double>>;
  run_t a(s);
  CHECK(a.dt() == doctest::Approx(s.dt_fraction * a.system().time_step_limit().dt_critical).epsilon(1e-15));
  const auto m0 = a.advance();
  CHECK(m0.phi == doctest::Approx(s.phi_targets[0]).epsilon(0.05));  // the free-wall relaxation opens the gap a bit
  REQUIRE(m0.loading.size() >= 3);  // (static equilibrium is checked independently: the virial test case below)
  // Strains are those of the gap relative to the relaxed gap.
  CHECK(m0.loading[1].strain == doctest::Approx(s.strain_increment).epsilon(1e-12));

  const auto st = a.checkpoint();
  const auto path = (std::filesystem::temp_directory_path() / "gelmech_test_checkpoint.bin").string();
  protocol::write_checkpoint<run_t>(path, s, st, {"m0"});
  const auto m1 = a.advance();

  const auto back = protocol::read_checkpoint<run_t>(path, s);
  CHECK(back.state.step == st.step);
  CHECK(back.state.particles.x == st.particles.x);
  CHECK(back.measurement_checksums == std::vector<std::string>{"m0"});
  REQUIRE(back.state.contacts.size() == st.contacts.size());
  run_t b(s, back.state);
  CHECK(b.next_target() == 1);
  const auto m1b = b.advance();
  REQUIRE(m1b.loading.size() == m1.loading.size());
  for (std::size_t k = 0; k < m1.loading.size(); ++k) {
    CHECK(m1b.loading[k].sigma_top == m1.loading[k].sigma_top);  // bitwise: the same state, the same arithmetic
    CHECK(m1b.loading[k].hold_steps == m1.loading[k].hold_steps);
  }
  CHECK(b.system().state().x == a.system().state().x);

  // A checkpoint of another scene is refused, naming what differs; a truncated file is an error, not a restart.
  scene other = s;
  other.mu = 0.4;
  CHECK(error_of([&] { protocol::read_checkpoint<run_t>(path, other); })
            .find("belongs to a different scene: mu = 0.5 in the file, 0.4 in this run") != std::string::npos);
  std::filesystem::resize_file(path, 200);
  CHECK(error_of([&] { protocol::read_checkpoint<run_t>(path, s); }).find("corrupt") != std::string::npos);
  std::filesystem::remove(path);

  // The raw measurement survives its JSON form exactly.
  const auto j = protocol::to_json(m1);
  const auto m1j = protocol::phi_measurement_from(nlohmann::json::parse(j.dump()));
  CHECK(protocol::to_json(m1j) == j);
  CHECK(m1j.loading.back().sigma_bottom == m1.loading.back().sigma_bottom);
}

TEST_CASE("protocol::run_scene: checkpoints inside a target are exact: interrupted in each stage, the same run") {
  // The same tiny run three ways: without checkpoints inside targets; with one at every safe point (checkpoint_every
  // 1e-9 s), uninterrupted; and with them, killed (an exception from the progress callback) in the second target's
  // compression, its relaxation and its test, each time resumed from the last checkpoint inside that stage. All
  // three give the same measurements (their costs' wall seconds aside) and the same final state, bit for bit.
  namespace fs = std::filesystem;
  using law = protocol::consolidation_law<contact::seed_convention>;
  using run_t = protocol::consolidation<law, dem::langevin<double>>;
  scene s = tiny_scene();
  const fs::path root = fs::temp_directory_path() / "gelmech_test_inside";
  fs::remove_all(root);
  s.checkpoint_every = 0;
  const auto plain = protocol::run_scene<law, dem::langevin<double>>(s, root / "plain", false);
  REQUIRE(plain.complete);
  REQUIRE(plain.measurements.size() == 2);
  s.checkpoint_every = 1e-9;
  const auto every = protocol::run_scene<law, dem::langevin<double>>(s, root / "every", false);
  REQUIRE(every.measurements.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) CHECK(without_seconds(every.measurements[k]) == without_seconds(plain.measurements[k]));

  const fs::path work = root / "killed";
  // (phase prefix, occurrence at which the run dies, stage of the checkpoint it must resume from)
  const std::vector<std::tuple<std::string, int, std::string>> kills = {
      {"compress to phi 0.26", 20, "compress"}, {"relax at phi 0.26", 3, "relax"}, {"test at phi 0.26, strain 0.003", 1, "test"}};
  bool resume = false;
  for (const auto& [phase, at, stage] : kills) {
    run_until_killed<law>(s, work, resume, phase, at);
    resume = true;
    const auto saved = protocol::read_checkpoint<run_t>((work / "checkpoint.bin").string(), s);
    REQUIRE(saved.state.inside.has_value());
    CHECK(saved.state.inside->stage == stage);
    CHECK(saved.state.next_target == 1);
    CHECK(saved.state.contacts.empty());
    if (stage == "test") {
      CHECK(saved.state.inside->increment == 2);
      CHECK(saved.state.inside->measurement.snapshot.size() == saved.state.particles.size());
    }
  }
  const auto resumed = protocol::run_scene<law, dem::langevin<double>>(s, work, true);
  REQUIRE(resumed.complete);
  REQUIRE(resumed.measurements.size() == 2);
  CHECK(resumed.resumed_at == 1);
  for (std::size_t k = 0; k < 2; ++k)
    CHECK(without_seconds(resumed.measurements[k]) == without_seconds(plain.measurements[k]));
  // the last checkpoint (after the last target) is the same state in all three
  const auto a = protocol::read_checkpoint<run_t>((root / "plain" / "checkpoint.bin").string(), s);
  const auto b = protocol::read_checkpoint<run_t>((work / "checkpoint.bin").string(), s);
  CHECK(!b.state.inside.has_value());
  CHECK(a.state.step == b.state.step);
  CHECK(a.state.particles.x == b.state.particles.x);
  CHECK(a.state.particles.v == b.state.particles.v);
  fs::remove_all(root);
}

namespace {

// The flocculation stage's scene: the tiny scene with 4000 t at fixed walls, a sample every 500 t.
scene flocculation_scene() {
  scene s = tiny_scene();
  s.flocculate_time = 4000;
  s.flocculate_every = 500;
  return s;
}

// Contacts between free particles found from the positions alone (minimum image in x and y, overlap > 0), and the
// largest cluster they form, by union-find: independent of the kernel's list and of analysis::contact_clusters.
struct network_from_positions {
  double z_mean = 0, largest = 0;
  std::size_t clusters = 0;
};
network_from_positions network_of(const dem::particles<double>& p, double L) {
  std::vector<std::size_t> free, parent;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.group[i] == protocol::network) free.push_back(i);
  parent.resize(free.size());
  for (std::size_t a = 0; a < parent.size(); ++a) parent[a] = a;
  auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::size_t contacts = 0;
  for (std::size_t a = 0; a < free.size(); ++a)
    for (std::size_t b = a + 1; b < free.size(); ++b) {
      const std::size_t i = free[a], j = free[b];
      double r2 = 0;
      for (int d = 0; d < 3; ++d) {
        double x = p.x[3 * j + d] - p.x[3 * i + d];
        if (d < 2) x -= L * std::round(x / L);
        r2 += x * x;
      }
      const double reach = p.radius[i] + p.radius[j];
      if (r2 < reach * reach) {
        ++contacts;
        parent[find(a)] = find(b);
      }
    }
  std::vector<std::size_t> size(free.size(), 0);
  network_from_positions n;
  for (std::size_t a = 0; a < free.size(); ++a) {
    const std::size_t r = find(a);
    n.clusters += size[r] == 0;
    n.largest = std::max(n.largest, double(++size[r]));
  }
  n.largest /= double(free.size());
  n.z_mean = 2.0 * double(contacts) / double(free.size());
  return n;
}

}  // namespace

TEST_CASE("protocol::consolidation: the flocculation stage holds the walls, samples the network, and ends in time") {
  using law = protocol::consolidation_law<contact::seed_convention>;
  using run_t = protocol::consolidation<law, dem::langevin<double>>;
  const scene s = flocculation_scene();
  run_t run(s);
  const double dt = run.dt();
  const std::uint64_t total = run_t::flocculation_steps(s, dt);
  CHECK(total == static_cast<std::uint64_t>(std::llround(4000 / dt)));
  const double h0 = run.gap();
  // The walls during the stage, and the network at its end found again from the positions.
  double max_gap_change = 0;
  network_from_positions at_end;
  run.observe(1, [&](const run_t::system_type& sys, const protocol::run_sample& r) {
    if (std::string(r.stage) != "flocculate") return;
    max_gap_change = std::max(max_gap_change, std::abs(r.gap - h0));
    if (r.step == total) at_end = network_of(sys.state(), run.side());
  });
  protocol::phi_measurement m = run.prepare();
  run.complete(m);
  CHECK(max_gap_change == 0.0);  // fixed walls: the gap stays H0 exactly
  CHECK(m.flocculation_end == "time");
  // samples at 0, 500, ..., 3500 t (every rounded to steps) and the stage's end at 4000 t
  const auto every = static_cast<std::uint64_t>(std::llround(500 / dt));
  REQUIRE(m.flocculation.size() == 9);
  for (std::size_t k = 0; k + 1 < m.flocculation.size(); ++k) {
    CHECK(m.flocculation[k].step == k * every);
    CHECK(m.flocculation[k].time == double(k * every) * dt);
  }
  const auto& last = m.flocculation.back();
  CHECK(last.step == total);
  CHECK(m.costs.flocculate.steps == total);
  // the last sample is the network the positions show
  CHECK(last.z_mean == doctest::Approx(at_end.z_mean).epsilon(1e-12));
  CHECK(last.largest == doctest::Approx(at_end.largest).epsilon(1e-12));
  CHECK(last.clusters == at_end.clusters);
  // Physics: 200 isolated spheres (no contact at phi0) flocculate: contacts and clusters grow, and the largest
  // cluster does not fill the box yet (measured: z 1.81, 32 clusters, the largest 17.5 %).
  CHECK(m.flocculation.front().z_mean == 0.0);
  CHECK(m.flocculation.front().clusters == 200);
  CHECK(last.z_mean > 1.5);
  CHECK(last.clusters < 50);
  CHECK(last.largest < 0.5);
  // The compression that follows starts from H0: the same steps as a run without the stage.
  scene plain_scene = tiny_scene();
  run_t plain(plain_scene);
  auto pm = plain.advance();
  CHECK(pm.flocculation.empty());
  CHECK(pm.flocculation_end.empty());
  CHECK(pm.costs.flocculate.steps == 0);
  CHECK(m.costs.compress.steps == pm.costs.compress.steps);
  CHECK(m.step == pm.step + total + (m.relax_steps - pm.relax_steps));
  // Flocculation changes the network that is compressed (a check that the stage is not idle).
  CHECK(m.contact_numbers != pm.contact_numbers);
}

TEST_CASE("protocol::consolidation: the flocculation stage ends when the largest cluster spans, or at a mean z") {
  using law = protocol::consolidation_law<contact::seed_convention>;
  using run_t = protocol::consolidation<law, dem::langevin<double>>;
  for (const std::string until : {"spanning", "coordination"}) {
    CAPTURE(until);
    scene s = tiny_scene();
    s.flocculate_time = 40000;
    s.flocculate_every = 1000;
    s.flocculate_until = until;
    s.flocculate_z = 2.0;
    run_t run(s);
    const auto m = run.prepare();
    CHECK(m.flocculation_end == until);
    REQUIRE(m.flocculation.size() >= 3);
    // it ended at the first sample that meets the criterion (measured: spanning at 12000 t, z >= 2 at 7000 t)
    auto met = [&](const protocol::flocculation_sample& f) { return until == "spanning" ? f.spans : f.z_mean >= 2.0; };
    for (std::size_t k = 0; k + 1 < m.flocculation.size(); ++k) CHECK_FALSE(met(m.flocculation[k]));
    CHECK(met(m.flocculation.back()));
    CHECK(m.flocculation.back().time < 40000 / 2);
  }
}

TEST_CASE("protocol::run_scene: a run killed in its flocculation, or in the compression after it, resumes exactly") {
  namespace fs = std::filesystem;
  using law = protocol::consolidation_law<contact::seed_convention>;
  using run_t = protocol::consolidation<law, dem::langevin<double>>;
  scene s = flocculation_scene();
  s.phi_targets = {0.2};
  const fs::path root = fs::temp_directory_path() / "gelmech_test_flocculation";
  fs::remove_all(root);
  s.checkpoint_every = 0;
  const auto plain = protocol::run_scene<law, dem::langevin<double>>(s, root / "plain", false);
  REQUIRE(plain.measurements.size() == 1);
  REQUIRE(plain.measurements[0].flocculation.size() == 9);
  CHECK(protocol::to_json(plain.measurements[0]).contains("flocculation"));
  // the measurement file reads back with the stage's record
  CHECK(protocol::to_json(protocol::phi_measurement_from(protocol::to_json(plain.measurements[0]))) ==
        protocol::to_json(plain.measurements[0]));
  s.checkpoint_every = 1e-9;
  const fs::path work = root / "killed";
  const std::vector<std::tuple<std::string, int, std::string>> kills = {
      {"flocculate", 5, "flocculate"}, {"compress to phi 0.2", 10, "compress"}};
  bool resume = false;
  for (const auto& [phase, at, stage] : kills) {
    run_until_killed<law>(s, work, resume, phase, at);
    resume = true;
    const auto saved = protocol::read_checkpoint<run_t>((work / "checkpoint.bin").string(), s);
    REQUIRE(saved.state.inside.has_value());
    CHECK(saved.state.inside->stage == stage);
    CHECK(saved.state.next_target == 0);
    // the samples so far travel with the checkpoint (4 after the 4th of 8 chunks, plus the start; all 9 later)
    CHECK(saved.state.inside->measurement.flocculation.size() == (stage == "flocculate" ? 5u : 9u));
    // another scene's stage is refused: without flocculation, the checkpoint is not of its run
    scene other = s;
    other.flocculate_time = 0;
    CHECK_THROWS(protocol::read_checkpoint<run_t>((work / "checkpoint.bin").string(), other));
  }
  const auto resumed = protocol::run_scene<law, dem::langevin<double>>(s, work, true);
  REQUIRE(resumed.measurements.size() == 1);
  CHECK(without_seconds(resumed.measurements[0]) == without_seconds(plain.measurements[0]));
  // The results folder: flocculation.csv holds every sample, summary.json the stage's entry.
  const fs::path results = root / "results";
  fs::create_directories(results);
  protocol::write_study(results, {protocol::study_run{"floc", root / "plain", plain, protocol::evaluate_run(plain)}});
  std::ifstream csv(results / "flocculation.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  REQUIRE(lines.size() == 10);
  CHECK(lines[0] == "run,F0,seed,time,step,z_mean,largest_cluster,clusters,spans,extent_z");
  const auto& last = plain.measurements[0].flocculation.back();
  CAPTURE(lines[9]);
  std::vector<std::string> cells;
  std::stringstream row(lines[9]);
  for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
  REQUIRE(cells.size() == 10);
  CHECK(cells[0] == "floc");
  CHECK(std::stod(cells[3]) == last.time);  // written to round-trip
  CHECK(std::stod(cells[4]) == double(last.step));
  CHECK(std::stod(cells[5]) == last.z_mean);
  CHECK(std::stod(cells[7]) == double(last.clusters));
  std::ifstream sj(results / "summary.json");
  const auto summary = nlohmann::json::parse(sj);
  const auto& fj = summary.at("runs").at(0).at("flocculation");
  CHECK(fj.at("end") == "time");
  CHECK(fj.at("steps").get<std::uint64_t>() == last.step);
  CHECK(fj.at("z_mean").get<double>() == last.z_mean);
  CHECK(fj.at("spanning_at").is_null() == !last.spans);
  fs::remove_all(root);
}

TEST_CASE("protocol::scene: the flocculation keys are checked, and left out of a run's identity without the stage") {
  scene s;
  s.flocculate_time = -1;
  CHECK(error_of([&] { s.validate(); }).find("flocculate_time = -1") != std::string::npos);
  s = scene{};
  s.flocculate_until = "spanning";
  CHECK(error_of([&] { s.validate(); }).find("flocculate_until = spanning needs flocculate_time > 0") !=
        std::string::npos);
  s.flocculate_time = 100;
  s.validate();
  s.flocculate_until = "percolation";
  CHECK(error_of([&] { s.validate(); }).find("flocculate_until = percolation must be time, spanning or") !=
        std::string::npos);
  s.flocculate_until = "coordination";
  CHECK(error_of([&] { s.validate(); }).find("flocculate_z = 0 must be > 0 with flocculate_until = coordination") !=
        std::string::npos);
  s.flocculate_z = 3;
  s.flocculate_every = 0;
  CHECK(error_of([&] { s.validate(); }).find("flocculate_every = 0") != std::string::npos);
  // Identity: without the stage its keys are not hashed (a run of gelmech before the stage keeps its identity);
  // with it, each of them is.
  using law = protocol::consolidation_law<contact::seed_convention>;
  using th = dem::langevin<double>;
  scene a;
  scene b = a;
  b.flocculate_every = 7;
  b.flocculate_until = "time";
  CHECK(protocol::identity_of<law, th>(a).scene_hash == protocol::identity_of<law, th>(b).scene_hash);
  CHECK_FALSE(protocol::identity_scene_json(a).contains("flocculate_time"));
  a.flocculate_time = b.flocculate_time = 1000;
  CHECK(protocol::identity_of<law, th>(a).scene_hash != protocol::identity_of<law, th>(b).scene_hash);
}

TEST_CASE("protocol::consolidation: a held state's wall stress is the network's virial stress, at rest") {
  // Independent of the hold's own criterion (top and bottom stresses agree and stop changing): for pairwise
  // forces, sum over contacts (x_i - x_j) . f_i<-j = sum over particles x_i . F_i, so in static equilibrium (F_i = 0
  // on every free particle) the contacts' virial W_zz equals the walls' L^2 (z_top sigma_top - z_bottom sigma_bottom).
  // Both are computed here from the state (contact forces through for_each_contact, wall positions from the
  // particles), compared with the stresses the protocol recorded, and the free particles' residual forces must be
  // small against the load. Both Table I attractions, damped and FIRE holds.
  for (const double F0 : {0.005, 0.025})
    for (const std::string method : {"damped", "fire"}) {
      CAPTURE(F0);
      CAPTURE(method);
      scene s = tiny_scene();
      s.F0 = F0;
      s.hold_method = method;
      s.max_hold_steps = 20000;
      using law = protocol::consolidation_law<contact::seed_convention>;
      using run_t = protocol::consolidation<law, dem::langevin<double>>;
      run_t a(s);
      const auto m = a.advance();
      REQUIRE(m.loading.size() >= 3);
      for (const auto& q : m.loading) CHECK(q.converged);  // the tiny scene's holds converge
      const auto& last = m.loading.back();  // advance() ends on this hold (the probes test copies)
      const auto& sys = a.system();
      const auto& p = sys.state();
      double z_top = 0, z_bottom = 0, residual = 0, load = 0;
      std::size_t n_top = 0, n_bottom = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.group[i] == protocol::top_wall) z_top += p.x[3 * i + 2], ++n_top;
        if (p.group[i] == protocol::bottom_wall) z_bottom += p.x[3 * i + 2], ++n_bottom;
      }
      REQUIRE(n_top > 0);
      REQUIRE(n_bottom > 0);
      z_top /= double(n_top);
      z_bottom /= double(n_bottom);
      const double z_mid = 0.5 * (z_top + z_bottom), L = a.side();
      double W = 0;
      sys.for_each_contact([&](std::size_t, std::size_t, const auto& ps, const auto& f, const double*) {
        W += ps.r * ps.n[2] * f[2];  // (x_i - x_j)_z = r n_z; f: the force on i
        load += std::abs(ps.r * ps.n[2] * f[2]);
      });
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.group[i] == protocol::network) residual += std::abs((p.x[3 * i + 2] - z_mid) * p.f[3 * i + 2]);
      const double W_walls = L * L * ((z_top - z_mid) * last.sigma_top - (z_bottom - z_mid) * last.sigma_bottom);
      const double H = z_top - z_bottom;
      // The network is compressed: it pushes both walls apart, with a secant modulus of a gel at phi 0.2 (measured
      // 0.05 k_n / D for both attractions; a suspension has none, a crystal ~1).
      CHECK(last.sigma() > 0);
      const double modulus = (last.sigma() - m.loading.front().sigma()) / last.strain;
      CHECK(modulus > 1e-3);
      CHECK(modulus < 0.3);
      // The virial stress of the network equals the wall stress: W / (L^2 H) against sigma, to the residual
      // forces' share (x F summed over free particles bounds |W - W_walls| exactly) plus round-off.
      CHECK(std::abs(W - W_walls) <= residual + 1e-12 * load);
      CHECK(std::abs(W / (L * L * H) - last.sigma()) <= 1e-3 * last.sigma());  // measured <= 2e-5
      // At rest: the residual forces carry less than 0.1 % of what the contacts carry (the sum of |r_z f_z|;
      // measured 2.6e-6 ... 6.3e-5 of it).
      CHECK(residual <= 1e-3 * load);
    }
}

TEST_CASE("protocol::consolidation: progress counts every step and estimates the rest") {
  const scene s = tiny_scene();
  using law = protocol::consolidation_law<contact::seed_convention>;
  using run_t = protocol::consolidation<law, dem::langevin<double>>;
  std::vector<protocol::progress_info> seen;
  run_t a(s, [&](const protocol::progress_info& p) { seen.push_back(p); });
  const auto m0 = a.advance();
  const std::size_t first = seen.size();
  const auto m1 = a.advance();
  REQUIRE(first > 2);
  REQUIRE(seen.size() > first + 2);
  for (std::size_t k = 0; k < seen.size(); ++k) {
    CHECK(std::isfinite(seen[k].steps_remaining));
    CHECK(seen[k].steps_remaining >= 0);
    if (k > 0) CHECK(seen[k].steps_done >= seen[k - 1].steps_done);
  }
  // The second target's reports count the first target's steps (its recorded costs) plus their own.
  CHECK(seen[first].steps_done > double(m0.costs.steps()));
  CHECK(seen.back().steps_done <= double(m0.costs.steps() + m1.costs.steps()));
  // The first compression's reports: done + left is the whole compression (exact), plus the tests' estimates.
  const double dt = run_t::time_step(s);
  const double compress0 = (s.initial_gap() - s.gap_at(s.phi_targets[0])) / 2 / (s.wall_speed() * dt);
  CHECK(seen[0].phase.find("compress to phi 0.2") == 0);
  CHECK(std::abs(double(m0.costs.compress.steps) - compress0) <= 1.0);
  CHECK(run_t::estimated_steps(s) > compress0);
  CHECK(seen[0].steps_done + seen[0].steps_remaining >= compress0);
  check_last_test(seen, first, double(m0.costs.steps() + m1.costs.steps()));
}

TEST_CASE("protocol::consolidation: a test that outgrows its estimate is extrapolated from its own increments") {
  // One target and windows of 25 steps: the protocol's estimate (four windows per hold) is far below the holds this
  // test needs and no earlier test corrects it, so the remaining steps must come from the test's own increments.
  scene s = tiny_scene();
  s.phi_targets = {0.26};
  s.equilibrium_window = 25;
  using law = protocol::consolidation_law<contact::seed_convention>;
  using run_t = protocol::consolidation<law, dem::langevin<double>>;
  std::vector<protocol::progress_info> seen;
  run_t a(s, [&](const protocol::progress_info& p) { seen.push_back(p); });
  const auto m0 = a.advance();
  REQUIRE(m0.loading.size() > 3);  // gelled: the test runs all its increments
  check_last_test(seen, 0, double(m0.costs.steps()));
}

TEST_CASE("protocol::consolidation: FIRE holds reach a static state the damped holds only approach") {
  // An independent check of static equilibrium (the code tests wall stresses; this looks at every free particle's
  // residual force): after the same loading, measured rms residual 2.8e-7 (damped) against 1.0e-8 (FIRE), the largest
  // 1.6e-6 against 8.8e-8, with the same wall stress to 2e-4 relative.
  auto run = [](const char* method) {
    scene s = tiny_scene();
    s.phi_targets = {0.26};
    s.probe_every = 0;
    s.hold_method = method;
    using law = protocol::consolidation_law<contact::seed_convention>;
    protocol::consolidation<law, dem::langevin<double>> c(s);
    const auto m = c.advance();
    const auto& p = c.system().state();
    double f2 = 0, fmax = 0;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mode[i] == dem::motion::free) {
        double a = 0;
        for (int k = 0; k < 3; ++k) a += p.f[3 * i + k] * p.f[3 * i + k];
        f2 += a;
        fmax = std::max(fmax, std::sqrt(a));
        ++n;
      }
    std::size_t steps = 0;
    bool converged = true;
    for (const auto& q : m.loading) {
      steps += q.hold_steps;
      converged = converged && q.converged;
    }
    return std::make_tuple(std::sqrt(f2 / n), fmax, m.loading.back().sigma(), steps, converged);
  };
  const auto [rms_d, max_d, sigma_d, steps_d, conv_d] = run("damped");
  const auto [rms_f, max_f, sigma_f, steps_f, conv_f] = run("fire");
  CHECK(conv_d);
  CHECK(conv_f);
  CHECK(rms_f < 0.2 * rms_d);
  CHECK(max_f < 1e-3 * tiny_scene().F0);
  CHECK(steps_f <= steps_d);
  CHECK(std::abs(sigma_f - sigma_d) <= 1e-2 * std::abs(sigma_d));
  CHECK(sigma_d > 0);
  // Bad values are refused.
  scene bad = tiny_scene();
  bad.hold_method = "newton";
  CHECK(error_of([&] { bad.validate(); }).find("hold_method = newton must be damped or fire") != std::string::npos);
  bad.hold_method = "fire";
  bad.dt_fraction = 0.35;
  CHECK(error_of([&] { bad.validate(); }).find("dt_fraction = 0.35 must be <= 0.3 with hold_method = fire") !=
        std::string::npos);
}

TEST_CASE("protocol::consolidation: a state shows a modulus only if its stress rises by gel_stress") {
  // The measured cases of docs/accuracy.md: gelled states rose by >= 3.1e-5 over two increments, suspensions by
  // at most 2.1e-7 or fell (by up to 1.4e-6: the case an |rise| test took for a gel).
  CHECK(protocol::shows_modulus(1.965e-6, 1.965e-6 + 3.13e-5, 1e-6));
  CHECK(protocol::shows_modulus(0.0, 1e-6, 1e-6));
  CHECK(!protocol::shows_modulus(1.933e-6, 1.933e-6 - 1.428e-6, 1e-6));
  CHECK(!protocol::shows_modulus(6.971e-7, 6.971e-7 + 2.115e-7, 1e-6));
  CHECK(!protocol::shows_modulus(0.0, 9.99e-7, 1e-6));
  CHECK(!protocol::shows_modulus(0.0, std::numeric_limits<double>::quiet_NaN(), 1e-6));
  CHECK(protocol::shows_modulus(0.0, 0.0, 0.0));  // gel_stress = 0: any rise or none, but not a fall
  CHECK(!protocol::shows_modulus(0.0, -1e-12, 0.0));
}

TEST_CASE("protocol::evaluate: a measurement with a known modulus, yield points and load-bearing set") {
  // Loading: sigma = E eps up to eps_k = 0.01, then flat at E eps_k: the 0.1 % offset line E (eps - 0.001) meets the
  // plateau at eps = eps_k + 0.001, stress E eps_k.
  const double E = 2.5, ek = 0.01;
  protocol::phi_measurement m;
  m.phi_target = m.phi = 0.3;
  m.gap = 10;
  for (int k = 0; k <= 20; ++k) {
    protocol::stress_point p;
    p.strain = 1e-3 * k;
    p.sigma_top = p.sigma_bottom = E * std::min(p.strain, ek);
    p.converged = true;
    m.loading.push_back(p);
  }
  // Probes: recovered at 0.004 and 0.008, not at 0.012 and 0.016: decompression yield strain 0.008.
  for (double a : {0.004, 0.008, 0.012, 0.016}) {
    protocol::probe pr;
    pr.from_strain = a;
    protocol::stress_point p;
    p.strain = a;
    p.sigma_top = p.sigma_bottom = E * std::min(a, ek);
    pr.unloading.push_back(p);
    pr.residual_strain = a < 0.01 ? 1e-5 : a - ek;
    pr.recovered = a < 0.01;
    m.probes.push_back(pr);
  }
  // Contacts: 4 free particles (ids 1..4) in a chain, the last touching a wall particle (id 10). Rises
  // (1,2) 0.7, (2,3) 0.26, (3,4) 0.03, (4,10) 0.01 of a total 1.0: the two largest carry 0.96 >= 95 %, the largest
  // alone 0.7 < 95 %. The set touches free particles 1, 2, 3 of 4.
  m.ids = {1, 2, 3, 4};
  m.positions = {0.5, 0.5, 1, 1.5, 0.5, 1, 2.5, 0.5, 1, 3.5, 0.5, 1};
  m.contact_numbers = {1, 2, 2, 2};
  m.contact_numbers_free = {1, 2, 2, 1};
  auto c = [](std::int64_t i, std::int64_t j, double e) {
    protocol::contact_energy x;
    x.id_i = i;
    x.id_j = j;
    x.normal = e;
    return x;
  };
  m.energies_before = {c(1, 2, 0.1), c(2, 3, 0.1), c(3, 4, 0.1), c(4, 10, 0.1)};
  m.energies_after = {c(1, 2, 0.8), c(2, 3, 0.36), c(3, 4, 0.13), c(4, 10, 0.11)};
  protocol::run_output run;
  run.side = 4;
  run.parameters.offset = 1e-3;
  run.parameters.recovery_tolerance = 5e-4;
  const auto p = protocol::evaluate_phi(m, run);
  CHECK(p.gelled);
  CHECK(p.E == doctest::Approx(E).epsilon(1e-12));
  CHECK(p.linear_points == 11);
  CHECK(p.offset_yield_strain == doctest::Approx(ek + 1e-3).epsilon(1e-12));
  CHECK(p.offset_yield_stress == doctest::Approx(E * ek).epsilon(1e-12));
  CHECK(p.decompression_yield_strain == 0.008);
  CHECK(p.decompression_yielded);
  CHECK(p.alpha_contacts == doctest::Approx(0.5).epsilon(1e-15));     // 2 of 4 contacts
  CHECK(p.alpha_particles == doctest::Approx(0.75).epsilon(1e-15));   // particles 1, 2, 3 of the 4 free ones
  CHECK(p.z_mean == doctest::Approx(7.0 / 4).epsilon(1e-15));
  CHECK(p.z_free_mean == doctest::Approx(6.0 / 4).epsilon(1e-15));
  // One layer of four spheres at z = 1: the sample's extent is [0.5, 1.5], one bin (narrower than 2 D) of
  // phi = 4 (pi/6) / (4^2 x 1); its quarters hold caps of height 1/4 (5 pi/192 each) and, in the middle, half-spheres
  // less those caps (11 pi/192): phi_stratification = 5/11 - 1.
  REQUIRE(p.profile_phi.size() == 1);
  CHECK(p.profile_edges == std::vector<double>{0.5, 1.5});
  CHECK(p.profile_phi[0] == doctest::Approx(4 * scene::pi / 6 / 16).epsilon(1e-14));
  CHECK(p.phi_stratification == doctest::Approx(5.0 / 11 - 1).epsilon(1e-13));
}
