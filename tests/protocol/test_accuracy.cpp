// The accuracy presets: each preset is exactly the variant of the accuracy study whose errors it reports
// (scripts/accuracy/variants.json), any changed knob makes a scene custom (so no bound is carried to settings that
// were not measured), and the compiled bounds are the committed study's (docs/accuracy/summary.json).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gelmech/protocol/accuracy.hpp"

namespace gp = gelmech::protocol;

namespace {
const std::string root = std::string(GELMECH_TEST_SOURCE_DIR) + "/..";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), path);
  return nlohmann::json::parse(in);
}

/// The study's variant `name` as a scene: the defaults with its keys set (what study.py runs).
gp::scene variant_scene(const std::string& name) {
  const auto spec = read_json(root + "/scripts/accuracy/variants.json");
  gp::scene s;
  gp::apply_json(s, spec["base"]["set"]);
  for (const auto& v : spec["variants"])
    if (v["name"] == name) {
      gp::apply_json(s, v.value("set", nlohmann::json::object()));
      return s;
    }
  FAIL("no variant " << name);
  return s;
}
}  // namespace

TEST_CASE("protocol::accuracy: each preset is the study's measured variant, and the defaults are balanced") {
  CHECK(gp::accuracy_of(gp::scene{}) == gp::accuracy::balanced);
  CHECK(gp::accuracy_of(gp::paper_preset()) == gp::accuracy::balanced);
  CHECK(gp::accuracy_of(variant_scene("default")) == gp::accuracy::balanced);
  CHECK(gp::accuracy_of(variant_scene("accurate")) == gp::accuracy::accurate);
  CHECK(gp::accuracy_of(variant_scene("preset_fast")) == gp::accuracy::fast);
  for (auto a : {gp::accuracy::fast, gp::accuracy::balanced, gp::accuracy::accurate}) {
    gp::scene s = gp::paper_preset();
    gp::apply_accuracy(s, a);
    CHECK(gp::accuracy_of(s) == a);
    CHECK(gp::knobs_differing(s, a).empty());
    CHECK_NOTHROW(s.validate());  // fast's FIRE holds need dt_fraction <= 0.3: the preset respects it
    // Physics untouched: the paper's scale, attraction and wall speed stay.
    CHECK(s.n == 20000);
    CHECK(s.F0 == gp::scene{}.F0);
    CHECK(s.wall_speed() == gp::paper_preset().wall_speed());
    CHECK(gp::accuracy_from(gp::to_string(a)) == a);
  }
  // The presets differ from each other (else accuracy_of could not tell them apart).
  CHECK(gp::knobs_differing(variant_scene("accurate"), gp::accuracy::fast).size() >= 5);
  CHECK(gp::knobs_differing(variant_scene("default"), gp::accuracy::accurate).size() >= 5);
}

TEST_CASE("protocol::accuracy: one changed knob makes a scene custom and is named") {
  struct change {
    const char* key;
    nlohmann::json value;
  };
  const change changes[] = {{"dt_fraction", 0.2},         {"equilibrium_rtol", 2e-4},  {"equilibrium_atol", 2e-7},
                            {"equilibrium_window", 150},  {"max_hold_steps", 30000},   {"hold_method", "fire"},
                            {"probe_every", 3},           {"relax_stress", 2e-6},      {"max_relax_steps", 50000}};
  static_assert(std::size(changes) == std::size(gp::accuracy_knob_names));
  for (const auto& c : changes) {
    CAPTURE(c.key);
    CHECK(std::count(std::begin(gp::accuracy_knob_names), std::end(gp::accuracy_knob_names), std::string(c.key)) == 1);
    gp::scene s;
    gp::apply_json(s, nlohmann::json{{c.key, c.value}});
    CHECK(gp::accuracy_of(s) == gp::accuracy::custom);
    const auto d = gp::knobs_differing(s, gp::accuracy::balanced);
    REQUIRE(d.size() == 1);
    CHECK(d[0] == c.key);
    const std::string text = gp::describe_accuracy(s);
    CHECK(text.find("custom") != std::string::npos);
    CHECK(text.find(std::string("balanced in ") + c.key) != std::string::npos);
    CHECK(gp::bounds_of(gp::accuracy_of(s)) == nullptr);
  }
  // Physics keys are not knobs: changing them keeps the preset (its bound then says where it was measured).
  gp::scene s;
  s.F0 = 0.025;
  s.n = 2000;
  CHECK(gp::accuracy_of(s) == gp::accuracy::balanced);
  CHECK_THROWS_WITH_AS(gp::accuracy_from("slow"), doctest::Contains("accuracy = slow"), gelmech::invalid_argument);
  CHECK_THROWS_AS(gp::knobs_of(gp::accuracy::custom), gelmech::invalid_argument);
}

TEST_CASE("protocol::accuracy: the compiled bounds are the committed study's") {
  const auto summary = read_json(root + "/docs/accuracy/summary.json");
  const auto& sm = summary["summaries"];
  const std::string ref = summary["reference"];
  const double ref_steps = summary["costs"][ref]["steps_per_run"];
  struct expect {
    gp::accuracy preset;
    std::vector<std::string> variants;
  };
  for (const auto& e : {expect{gp::accuracy::fast, {"preset_fast"}}, expect{gp::accuracy::balanced, {"default"}},
                        expect{gp::accuracy::accurate, {"accurate_dt", "accurate_eq"}}}) {
    CAPTURE(gp::to_string(e.preset));
    const gp::accuracy_bounds* b = gp::bounds_of(e.preset);
    REQUIRE(b != nullptr);
    for (const auto& q : b->quantities) {
      CAPTURE(q.quantity);
      // Each statistic is the worst over the preset's variants (bounds.py): the largest rms, systematic part and
      // difference, and the shift largest in standard errors.
      std::vector<const nlohmann::json*> cands;
      for (const auto& v : e.variants)
        if (sm.contains(v) && sm[v].contains(q.quantity)) cands.push_back(&sm[v][q.quantity]);
      REQUIRE(!cands.empty());
      auto worst = [&](const char* key) {
        double x = -1;
        for (const auto* o : cands) x = std::max(x, (*o)[key].get<double>());
        return nlohmann::json(x);
      };
      const nlohmann::json* shift = nullptr;
      double best_z = -2;
      for (const auto* o : cands) {
        const double z = (*o)["bias_se"].is_null() ? -1.0 : std::abs((*o)["bias"].get<double>()) /
                                                                (*o)["bias_se"].get<double>();
        if (z > best_z) best_z = z, shift = o;
      }
      // The header prints three significant digits: agreement to 0.5 % of each value.
      auto same = [](double compiled, const nlohmann::json& j) {
        if (j.is_null()) return std::isnan(compiled);  // not measurable (a state with one pair): NaN, never a number
        const double x = j.get<double>();
        return std::abs(compiled - x) <= 5e-3 * std::abs(x);
      };
      CHECK(same(q.rms, worst("rms")));
      CHECK(same(q.systematic, worst("systematic")));
      CHECK(same(q.max_abs, worst("max_abs")));
      CHECK(same(q.bias, (*shift)["bias"]));
      CHECK(same(q.bias_se, (*shift)["bias_se"]));
      // Consistency of the statistics themselves: the largest difference is at least their rms, which is at least
      // the systematic part of it and the size of their mean.
      CHECK(q.max_abs >= q.rms * (1 - 5e-3));
      CHECK(q.rms >= q.systematic * (1 - 5e-3));
      CHECK(q.rms >= std::abs(q.bias) * (1 - 5e-3));
      CHECK(q.relative == (q.quantity[0] != 'b'));
    }
    if (e.preset != gp::accuracy::accurate) {
      const double steps = summary["costs"][e.variants[0]]["steps_per_run"];
      CHECK(std::abs(b->steps_per_run - steps) <= 5e-3 * steps);
      CHECK(std::abs(b->cost_vs_accurate - steps / ref_steps) <= 5e-3 * steps / ref_steps);
    } else {
      CHECK(b->cost_vs_accurate == 1.0);
    }
  }
  // What the presets are for: fast costs least, accurate most.
  CHECK(gp::bounds_of(gp::accuracy::fast)->steps_per_run < gp::bounds_of(gp::accuracy::balanced)->steps_per_run);
  CHECK(gp::bounds_of(gp::accuracy::balanced)->steps_per_run < gp::bounds_of(gp::accuracy::accurate)->steps_per_run);
  CHECK(gp::bounds_of(gp::accuracy::custom) == nullptr);
}
