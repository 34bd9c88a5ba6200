// protocol::phi_columns: every measured quantity of a target phi described once, and the docs' table in step.
#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "gelmech/protocol/columns.hpp"

using namespace gelmech::protocol;

TEST_CASE("protocol::phi_columns: each name reads its own field (all fields distinct)") {
  phi_properties p;
  phi_measurement m;
  // Every field a different value, so a getter that reads a neighbour's field is seen.
  p.phi_target = 0.24;
  p.phi = 0.2372;
  p.gap = 41.5;
  p.z_mean = 3.1;
  p.z_se = 0.02;
  p.z_free_mean = 2.9;
  p.q = 1.85;
  p.q_se = 0.07;
  p.q_status = "fit";
  p.gelled = true;
  p.E = 0.066;
  p.E_se = 8.6e-5;
  p.strain_zero = -0.0003;
  p.linear_points = 7;
  p.offset_yield_strain = 0.011;
  p.offset_yield_stress = 4.4e-4;
  p.decompression_yield_strain = 0.012;
  p.decompression_yield_stress = 5.1e-4;
  p.decompression_yielded = false;
  p.alpha_contacts = 0.47;
  p.alpha_particles = 0.683;
  p.holds = 19;
  p.holds_unconverged = 2;
  p.max_wall_mismatch = 9.1e-5;
  p.phi_stratification = 0.137;
  m.relax_steps = 2400;
  m.relaxed = true;
  const std::map<std::string, column_value> expected{
      {"phi_target", 0.24},
      {"phi", 0.2372},
      {"gap", 41.5},
      {"z_mean", 3.1},
      {"z_se", 0.02},
      {"z_free_mean", 2.9},
      {"q", 1.85},
      {"q_se", 0.07},
      {"q_status", std::string("fit")},
      {"gelled", true},
      {"E", 0.066},
      {"E_se", 8.6e-5},
      {"strain_zero", -0.0003},
      {"linear_points", std::uint64_t(7)},
      {"yield_strain_offset", 0.011},
      {"yield_stress_offset", 4.4e-4},
      {"yield_strain_decompression", 0.012},
      {"yield_stress_decompression", 5.1e-4},
      {"decompression_yielded", false},
      {"alpha_contacts", 0.47},
      {"alpha_particles", 0.683},
      {"holds", std::uint64_t(19)},
      {"holds_unconverged", std::uint64_t(2)},
      {"max_wall_mismatch", 9.1e-5},
      {"relax_steps", std::uint64_t(2400)},
      {"relaxed", true},
      {"phi_stratification", 0.137}};
  std::set<std::string> seen;
  for (const auto& c : phi_columns()) {
    CAPTURE(c.name);
    CHECK(seen.insert(c.name).second);  // unique
    const auto it = expected.find(c.name);
    REQUIRE(it != expected.end());
    CHECK(c.get(p, m) == it->second);
  }
  CHECK(seen.size() == expected.size());
}

TEST_CASE("protocol::phi_columns: the console table shows phi, z, E, eps_y, P_Y, q, alpha in that order") {
  std::string order;
  for (const auto* c : console_columns()) order += std::string(c->console.label) + " ";
  CHECK(order == "phi z E eps_y P_Y q alpha ");
}

TEST_CASE("protocol::phi_columns: docs/protocol.md lists every column with its unit") {
  std::ifstream in(std::string(GELMECH_TEST_SOURCE_DIR) + "/../docs/protocol.md");
  REQUIRE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  for (const auto& c : phi_columns()) {
    CAPTURE(c.name);
    const std::string row = std::string("| `") + c.name + "` | " + c.unit + " | " + c.meaning + " |";
    CHECK(doc.find(row) != std::string::npos);
  }
}
