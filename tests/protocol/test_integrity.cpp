// Tests of what a resume trusts: checkpoints and measurement files carry a checksum and the identity of the run
// that wrote them, and a resume refuses anything else with a message that says why. Every single-bit flip of a
// checkpoint is refused; so are states that no run writes (even with a valid checksum), files of another seed's
// run, of another target, or not the one the checkpoint recorded.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>

#include <unistd.h>

#include <gelmech/protocol.hpp>

using namespace gelmech;
using protocol::scene;

namespace {

namespace fs = std::filesystem;
using law = protocol::consolidation_law<contact::seed_convention>;
using run_t = protocol::consolidation<law, dem::langevin<double>>;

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
  s.n = 150;
  s.phi_targets = {0.2, 0.26};
  s.max_test_strain = 0.003;
  s.probe_every = 0;
  s.max_hold_steps = 1000;
  s.max_relax_steps = 1000;
  s.F0 = 0.025;
  s.snapshot = 0;
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

fs::path scratch(const char* name) {
  const fs::path d = fs::temp_directory_path() / ("gelmech_test_integrity_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

// One run to its first target, shared by the test cases (a few seconds).
struct first_target {
  scene sc = tiny_scene();
  run_t run{sc};
  protocol::phi_measurement m = run.advance();
  run_t::state_type st = run.checkpoint();
};
first_target& shared() {
  static first_target f;
  return f;
}

// The state at the second target's first safe point of its test (inside a target), shared by the cases below.
struct inside_target {
  scene sc = tiny_scene();
  run_t::state_type st;
  inside_target() {
    run_t run(sc);
    run.advance();
    run.on_safe_point([&](const run_t& r) {
      if (st.inside) return;
      auto s = r.save();
      if (s.inside->stage == "test") st = std::move(s);
    });
    run.advance();
  }
};
inside_target& inside() {
  static inside_target f;
  return f;
}

}  // namespace

TEST_CASE("protocol::checkpoint: every single-bit flip is refused, an intact file reads back exactly") {
  auto& f = shared();
  const auto path = scratch("flip.bin");
  protocol::write_checkpoint<run_t>(path.string(), f.sc, f.st, {"c0"});
  const std::string good = slurp(path);
  const auto back = protocol::read_checkpoint<run_t>(path.string(), f.sc);
  CHECK(back.state.particles.x == f.st.particles.x);
  CHECK(back.state.particles.group == f.st.particles.group);
  CHECK(back.state.contacts.size() == f.st.contacts.size());
  // Flip one bit at ~400 offsets spread over the whole file (header, every array, the records, the checksum) and
  // at every byte of the first 64 (magic, format, header length, the start of the header).
  std::size_t refused = 0, tried = 0;
  auto try_flip = [&](std::size_t at, int bit) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ (1 << bit));
    spit(path, bad);
    ++tried;
    const std::string e = error_of([&] { protocol::read_checkpoint<run_t>(path.string(), f.sc); });
    if (!e.empty() && e.find(path.string()) != std::string::npos) ++refused;
    else FAIL_CHECK("a flip of bit " << bit << " at byte " << at << " of " << good.size() << " was accepted: " << e);
  };
  for (std::size_t at = 0; at < 64; ++at) try_flip(at, int(at % 8));
  const std::size_t stride = good.size() / 400 + 1;
  for (std::size_t at = 64; at < good.size(); at += stride) try_flip(at, int(at % 8));
  try_flip(good.size() - 1, 7);  // the last checksum byte
  CHECK(refused == tried);
  // A truncated file and one with bytes appended are refused too.
  spit(path, good.substr(0, good.size() / 2));
  CHECK(error_of([&] { protocol::read_checkpoint<run_t>(path.string(), f.sc); }).find("corrupt") != std::string::npos);
  spit(path, good + "x");
  CHECK(error_of([&] { protocol::read_checkpoint<run_t>(path.string(), f.sc); }).find("corrupt") != std::string::npos);
  fs::remove(path);
}

TEST_CASE("protocol::checkpoint: another run's checkpoint is refused, saying what differs") {
  auto& f = shared();
  const auto path = scratch("other.bin");
  protocol::write_checkpoint<run_t>(path.string(), f.sc, f.st, {"c0"});
  scene seed2 = f.sc;
  seed2.seed = 2;
  CHECK(error_of([&] { protocol::read_checkpoint<run_t>(path.string(), seed2); })
            .find("belongs to a different scene: seed = 1 in the file, 2 in this run") != std::string::npos);
  scene threads = f.sc;
  threads.threads = 2;  // results do not depend on the thread count: the same run
  CHECK_NOTHROW(protocol::read_checkpoint<run_t>(path.string(), threads));
  // Another law or thermostat with the same scene: the identity names the types.
  using drag_run = protocol::consolidation<law, dem::drag<double>>;
  CHECK(error_of([&] { protocol::read_checkpoint<drag_run>(path.string(), f.sc); })
            .find("belongs to another run: it was written by a run with thermostat gelmech::dem::langevin<double>") !=
        std::string::npos);
  // The identity's own comparison, field by field.
  const auto id = protocol::identity_of<law, dem::langevin<double>>(f.sc);
  auto v = id;
  v.version = "9.9.9";
  CHECK(id.mismatch(v) == "was written by a run with gelmech version 9.9.9, this run has " +
                              std::string(gelmech::version_string));
  CHECK(id.mismatch(id).empty());
  CHECK(id.scene_hash.size() == 32);
  fs::remove(path);
}

TEST_CASE("protocol::checkpoint: states no run writes are refused even with a valid checksum") {
  auto& f = shared();
  const auto path = scratch("state.bin");
  auto refused = [&](const std::function<void(run_t::state_type&)>& mutate, std::size_t next, const char* why) {
    auto st = f.st;
    st.next_target = next;
    mutate(st);
    protocol::write_checkpoint<run_t>(path.string(), f.sc, st, std::vector<std::string>(next, "c"));
    const auto e = error_of([&] { protocol::read_checkpoint<run_t>(path.string(), f.sc); });
    CHECK_MESSAGE(e.find(why) != std::string::npos, e);
  };
  auto nothing = [](run_t::state_type&) {};
  refused(nothing, 0, "says the next target is 0 of 2");
  refused(nothing, 3, "says the next target is 3 of 2");
  refused([](auto& st) { st.particles.id[1] = st.particles.id[0]; }, 1, "repeats particle id");
  refused([](auto& st) { st.particles.radius[3] = -0.5; }, 1, "radius or mass that is not finite and > 0");
  refused([](auto& st) { st.particles.mass[3] = std::numeric_limits<double>::quiet_NaN(); }, 1,
          "radius or mass that is not finite and > 0");
  refused([](auto& st) { st.particles.group[3] = 7; }, 1, "in an unknown group 7");
  refused([](auto& st) { st.particles.mode[3] = static_cast<dem::motion>(9); }, 1, "unknown motion mode 9");
  refused([](auto& st) { st.particles.v[5] = std::numeric_limits<double>::infinity(); }, 1, "not finite");
  refused([](auto& st) { st.particles.group[0] = protocol::top_wall; }, 1, "holds 149 free particles, the scene 150");
  // Found by fuzzing (tests/fuzz/corpus/checkpoint/regression-position-4e213): a finite position far outside the
  // box reached the kernel's periodic wrap, whose image count overflowed int (undefined behaviour).
  refused([](auto& st) { st.particles.x[3 * 4] = 4.46109e213; }, 1, "outside the run's box (coordinate 0 = 4.46109e+213)");
  refused([](auto& st) { st.particles.x[3 * 4 + 2] = -1e3; }, 1, "outside the run's box (coordinate 2 = -1000)");
  REQUIRE(!f.st.contacts.empty());
  refused([](auto& st) { st.contacts[0].id_j = 987654321; }, 1, "that are not two of its particles");
  refused([](auto& st) { st.contacts[0].history[0] = std::numeric_limits<double>::quiet_NaN(); }, 1,
          "contact history that is not finite");
  // The writer refuses a checksum list that does not match the targets done.
  CHECK(error_of([&] { protocol::write_checkpoint<run_t>(path.string(), f.sc, f.st, {}); })
            .find("measurement_checksums.size() = 0 must equal the targets done, 1") != std::string::npos);
  // and a state of several materials, which the format (one material) cannot hold
  {
    auto st = f.st;
    st.particles.type[2] = 1;
    const auto e = error_of([&] { protocol::write_checkpoint<run_t>(path.string(), f.sc, st, {"c0"}); });
    CHECK_MESSAGE(e.find("material type of particle id " + std::to_string(st.particles.id[2]) +
                         " = 1 is not 0: the experiment's checkpoint holds scenes of one material") !=
                      std::string::npos,
                  e);
  }
  fs::remove(path);
}

TEST_CASE("protocol::measurement file: checksum, target index and run identity are verified") {
  auto& f = shared();
  const auto id = protocol::identity_of<law, dem::langevin<double>>(f.sc);
  const auto p0 = scratch("phi_0.json");
  const std::string sum = protocol::write_measurement_file(p0, f.m, 0, id);
  const auto back = protocol::read_measurement_file(p0, 0, id, sum);
  CHECK(protocol::to_json(back) == protocol::to_json(f.m));  // the same values bit for bit
  // A changed digit anywhere in the measurement: refused.
  std::string text = slurp(p0);
  std::string bad = text;
  const auto digit = bad.find_first_of("123456789", text.find("\"measurement\""));
  bad[digit] = bad[digit] == '9' ? '8' : static_cast<char>(bad[digit] + 1);
  spit(p0, bad);
  CHECK(error_of([&] { protocol::read_measurement_file(p0, 0, id, sum); }).find("is corrupt") != std::string::npos);
  spit(p0, text.substr(0, text.size() - 3));
  CHECK(error_of([&] { protocol::read_measurement_file(p0, 0, id, sum); }).find("not valid JSON") !=
        std::string::npos);
  spit(p0, text);
  // The file of target 0 where target 1 is expected.
  CHECK(error_of([&] { protocol::read_measurement_file(p0, 1, id, sum); })
            .find("is the measurement of another target (index 0, expected 1)") != std::string::npos);
  // The same measurement written by another seed's run.
  scene seed2 = f.sc;
  seed2.seed = 2;
  const auto id2 = protocol::identity_of<law, dem::langevin<double>>(seed2);
  const std::string sum2 = protocol::write_measurement_file(p0, f.m, 0, id2);
  CHECK(sum2 == sum);  // the measurement itself is the same ...
  CHECK(error_of([&] { protocol::read_measurement_file(p0, 0, id, sum); })
            .find("belongs to another run: it was written by a run with seed 2, this run has 1") != std::string::npos);
  // An intact file of this run that is not the one the checkpoint recorded.
  auto m = f.m;
  m.loading.back().sigma_top *= 1 + 1e-15;
  const std::string other = protocol::write_measurement_file(p0, m, 0, id);
  CHECK(other != sum);
  CHECK(error_of([&] { protocol::read_measurement_file(p0, 0, id, sum); })
            .find("is not the file the checkpoint recorded") != std::string::npos);
  fs::remove(p0);
  CHECK(error_of([&] { protocol::read_measurement_file(p0, 0, id, sum); }).find("is missing") != std::string::npos);
  fs::remove_all(p0.parent_path());
}

TEST_CASE("protocol::checkpoint inside a target: bit flips and states no run writes are refused, intact, exact") {
  auto& f = inside();
  REQUIRE(f.st.inside.has_value());
  const auto path = scratch("inside.bin");
  protocol::write_checkpoint<run_t>(path.string(), f.sc, f.st, {"c0"});
  const std::string good = slurp(path);
  const auto back = protocol::read_checkpoint<run_t>(path.string(), f.sc);
  REQUIRE(back.state.inside.has_value());
  CHECK(back.state.inside->stage == "test");
  CHECK(back.state.inside->increment == 1);
  CHECK(back.state.inside->h_ref == f.st.inside->h_ref);
  CHECK(back.state.inside->modulus == f.st.inside->modulus);
  CHECK(back.state.inside->costs.holds.steps == f.st.inside->costs.holds.steps);
  CHECK(back.state.inside->costs.holds.steps > 0);
  CHECK(protocol::to_json(back.state.inside->measurement) == protocol::to_json(f.st.inside->measurement));
  CHECK(back.state.inside->measurement.snapshot.x == f.st.inside->measurement.snapshot.x);
  CHECK(back.state.inside->measurement.snapshot_coordination == f.st.inside->measurement.snapshot_coordination);
  CHECK(back.state.exact.history == f.st.exact.history);
  CHECK(back.state.exact.x_build == f.st.exact.x_build);
  CHECK(back.state.exact.step0 == f.st.exact.step0);
  CHECK(back.state.exact.list_fingerprint == f.st.exact.list_fingerprint);
  // one bit at ~400 offsets over the whole file
  std::size_t refused = 0, tried = 0;
  const std::size_t stride = good.size() / 400 + 1;
  for (std::size_t at = 0; at < good.size(); at += stride) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ (1 << int(at % 8)));
    spit(path, bad);
    ++tried;
    const std::string e = error_of([&] { protocol::read_checkpoint<run_t>(path.string(), f.sc); });
    if (!e.empty() && e.find(path.string()) != std::string::npos) ++refused;
    else FAIL_CHECK("a flip at byte " << at << " of " << good.size() << " was accepted: " << e);
  }
  CHECK(refused == tried);
  // states no run writes, with a valid checksum
  auto refused_state_of = [&](const scene& sc, const std::function<void(run_t::state_type&)>& mutate,
                              const char* why) {
    auto st = f.st;
    mutate(st);
    protocol::write_checkpoint<run_t>(path.string(), sc, st, std::vector<std::string>(st.next_target, "c"));
    const auto e = error_of([&] { protocol::read_checkpoint<run_t>(path.string(), sc); });
    CHECK_MESSAGE(e.find(why) != std::string::npos, e);
  };
  auto refused_state = [&](const std::function<void(run_t::state_type&)>& mutate, const char* why) {
    refused_state_of(f.sc, mutate, why);
  };
  refused_state([](auto& st) { st.inside->stage = "shear"; }, "at an unknown stage \"shear\"");
  // a flocculation stage: refused at target 0 of a scene without one, and after the first target of a scene with
  // one; the file is written for the scene it is read with, so the run identity agrees
  CHECK(!(f.sc.flocculate_time > 0));
  CHECK(f.st.next_target == 1);
  refused_state(
      [](auto& st) {
        st.inside->stage = "flocculate";
        st.next_target = 0;
      },
      "is inside a flocculation stage");
  {
    scene flocculating = f.sc;
    flocculating.flocculate_time = 100;
    refused_state_of(flocculating, [](auto& st) { st.inside->stage = "flocculate"; },
                     "is inside a flocculation stage");
    // the same stage at target 0 of that scene is a state a run writes: read back
    auto st = f.st;
    st.inside->stage = "flocculate";
    st.next_target = 0;
    protocol::write_checkpoint<run_t>(path.string(), flocculating, st, {});
    CHECK(error_of([&] { protocol::read_checkpoint<run_t>(path.string(), flocculating); }).empty());
  }
  refused_state([](auto& st) { st.next_target = 2; }, "is inside target 2 of 2");
  refused_state([](auto& st) { st.exact.active[0] = 3; }, "a contact flag 3");
  refused_state([](auto& st) { st.exact.step0[0] = st.step + 1; }, "reference step after the saved step");
  refused_state([](auto& st) { st.exact.history[1] = std::numeric_limits<double>::infinity(); }, "not finite");
  refused_state([](auto& st) { st.exact.x_build[3 * 5 + 2] = 1e200; }, "build position outside the run's box");
  refused_state([&](auto& st) { st.contacts = f.st.exact.history.empty() ? st.contacts : shared().st.contacts; },
                "also holds contact records");
  // a list that does not rebuild to the saved one is refused where the run continues
  {
    auto st = f.st;
    st.exact.list_fingerprint ^= 1;
    CHECK(error_of([&] { run_t r(f.sc, st); }).find("neighbour list rebuilt") != std::string::npos);
  }
  fs::remove(path);
}
