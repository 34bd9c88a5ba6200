// JSON form of the raw measurements of a consolidation run (one file per target phi), so that a resumed run
// carries the measurements of the phis it does not repeat. Doubles are written by nlohmann::json with their
// shortest round-trip form: reading back gives the same values bit for bit. A measurement file wraps the measurement
// with the index of its target, the run's identity and the checksum of the measurement's JSON text, so a resume
// refuses a changed file, one of another target or one of another run.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gelmech/io/atomic_file.hpp"
#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/integrity.hpp"

namespace gelmech::protocol {

inline nlohmann::json to_json(const stress_point& p) {
  return {p.strain, p.sigma_top, p.sigma_bottom, p.hold_steps, p.converged};
}
inline stress_point stress_point_from(const nlohmann::json& j) {
  stress_point p;
  p.strain = j.at(0).get<double>();
  p.sigma_top = j.at(1).get<double>();
  p.sigma_bottom = j.at(2).get<double>();
  p.hold_steps = j.at(3).get<std::uint64_t>();
  p.converged = j.at(4).get<bool>();
  return p;
}

inline nlohmann::json to_json(const phi_measurement& m) {
  nlohmann::json j;
  j["phi_target"] = m.phi_target;
  j["phi"] = m.phi;
  j["gap"] = m.gap;
  j["step"] = m.step;
  j["relax_steps"] = m.relax_steps;
  j["relaxed"] = m.relaxed;
  j["ids"] = m.ids;
  j["positions"] = m.positions;
  j["contact_numbers"] = m.contact_numbers;
  j["contact_numbers_free"] = m.contact_numbers_free;
  auto pts = nlohmann::json::array();
  for (const auto& p : m.loading) pts.push_back(to_json(p));
  j["loading"] = pts;
  auto probes = nlohmann::json::array();
  for (const auto& pr : m.probes) {
    auto u = nlohmann::json::array();
    for (const auto& p : pr.unloading) u.push_back(to_json(p));
    probes.push_back({{"from_strain", pr.from_strain},
                      {"unloading", u},
                      {"residual_strain", std::isfinite(pr.residual_strain) ? nlohmann::json(pr.residual_strain)
                                                                            : nlohmann::json(nullptr)},
                      {"recovered", pr.recovered}});
  }
  j["probes"] = probes;
  auto energies = [](const std::vector<contact_energy>& es) {
    auto a = nlohmann::json::array();
    for (const auto& e : es) a.push_back({e.id_i, e.id_j, e.normal, e.tangential, e.rolling});
    return a;
  };
  j["energies_before"] = energies(m.energies_before);
  j["energies_after"] = energies(m.energies_after);
  auto stage = [](const stage_cost& c) { return nlohmann::json{c.steps, c.seconds}; };
  const auto& c = m.costs;
  j["costs"] = {{"compress", stage(c.compress)}, {"relax", stage(c.relax)}, {"moves", stage(c.moves)},
                {"holds", stage(c.holds)},       {"probes", stage(c.probes)}};
  // The flocculation stage's record and cost, only where it ran (the files of runs without it are unchanged).
  if (!m.flocculation.empty() || !m.flocculation_end.empty()) {
    auto f = nlohmann::json::array();
    for (const auto& s : m.flocculation)
      f.push_back({s.time, s.step, s.z_mean, s.largest, s.clusters, s.spans, s.extent_z});
    j["flocculation"] = f;
    j["flocculation_end"] = m.flocculation_end;
    j["costs"]["flocculate"] = stage(c.flocculate);
  }
  return j;
}

inline phi_measurement phi_measurement_from(const nlohmann::json& j) {
  phi_measurement m;
  m.phi_target = j.at("phi_target").get<double>();
  m.phi = j.at("phi").get<double>();
  m.gap = j.at("gap").get<double>();
  m.step = j.at("step").get<std::uint64_t>();
  m.relax_steps = j.at("relax_steps").get<std::uint64_t>();
  m.relaxed = j.at("relaxed").get<bool>();
  m.ids = j.at("ids").get<std::vector<std::int64_t>>();
  m.positions = j.at("positions").get<std::vector<double>>();
  m.contact_numbers = j.at("contact_numbers").get<std::vector<int>>();
  m.contact_numbers_free = j.at("contact_numbers_free").get<std::vector<int>>();
  for (const auto& p : j.at("loading")) m.loading.push_back(stress_point_from(p));
  for (const auto& pj : j.at("probes")) {
    probe pr;
    pr.from_strain = pj.at("from_strain").get<double>();
    for (const auto& p : pj.at("unloading")) pr.unloading.push_back(stress_point_from(p));
    const auto& r = pj.at("residual_strain");
    pr.residual_strain = r.is_null() ? std::numeric_limits<double>::quiet_NaN() : r.get<double>();
    pr.recovered = pj.at("recovered").get<bool>();
    m.probes.push_back(pr);
  }
  auto energies = [](const nlohmann::json& a) {
    std::vector<contact_energy> es;
    for (const auto& e : a) {
      contact_energy c;
      c.id_i = e.at(0).get<std::int64_t>();
      c.id_j = e.at(1).get<std::int64_t>();
      c.normal = e.at(2).get<double>();
      c.tangential = e.at(3).get<double>();
      c.rolling = e.at(4).get<double>();
      es.push_back(c);
    }
    return es;
  };
  m.energies_before = energies(j.at("energies_before"));
  m.energies_after = energies(j.at("energies_after"));
  const auto& c = j.at("costs");
  auto stage = [&](const char* name, stage_cost& out) {
    out.steps = c.at(name).at(0).get<std::uint64_t>();
    out.seconds = c.at(name).at(1).get<double>();
  };
  stage("compress", m.costs.compress);
  stage("relax", m.costs.relax);
  stage("moves", m.costs.moves);
  stage("holds", m.costs.holds);
  stage("probes", m.costs.probes);
  if (j.contains("flocculation")) {
    for (const auto& e : j.at("flocculation")) {
      flocculation_sample f;
      f.time = e.at(0).get<double>();
      f.step = e.at(1).get<std::uint64_t>();
      f.z_mean = e.at(2).get<double>();
      f.largest = e.at(3).get<double>();
      f.clusters = e.at(4).get<std::uint64_t>();
      f.spans = e.at(5).get<bool>();
      f.extent_z = e.at(6).get<double>();
      m.flocculation.push_back(f);
    }
    m.flocculation_end = j.at("flocculation_end").get<std::string>();
    stage("flocculate", m.costs.flocculate);
  }
  return m;
}

namespace detail {
inline constexpr const char* measurement_format = "gelmech-measurement";
inline constexpr int measurement_format_version = 2;
}  // namespace detail

/// Writes the measurement of target k of the run `id` to path (atomically); returns its checksum (checksum_hex of
/// the measurement's JSON text), which the run's checkpoint records.
inline std::string write_measurement_file(const std::filesystem::path& path, const phi_measurement& m, std::size_t k,
                                          const run_identity& id) {
  const nlohmann::json body = to_json(m);
  const std::string text = body.dump();
  const std::string sum = checksum_hex(text);
  const nlohmann::json head = {{"format", detail::measurement_format},
                               {"format_version", detail::measurement_format_version},
                               {"index", k},
                               {"identity", id.to_json()},
                               {"checksum", sum}};
  io::write_file_atomically(path, [&](std::ostream& os) {
    // The measurement's own text follows the header verbatim, so the checksum covers exactly what was written.
    const std::string h = head.dump();
    os << h.substr(0, h.size() - 1) << ",\"measurement\":" << text << "}";
  });
  return sum;
}

/// Reads the measurement file of target k written by the run `id`; `expected_checksum` is the one its checkpoint
/// recorded. Throws gelmech::runtime_error naming the file and what is wrong (missing, not JSON, another target,
/// another run, a checksum that does not match its contents or the checkpoint's).
inline phi_measurement read_measurement_file(const std::filesystem::path& path, std::size_t k, const run_identity& id,
                                             const std::string& expected_checksum) {
  const std::string where = "gelmech::protocol::read_measurement_file: " + path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw runtime_error(where + " is missing; cannot resume");
  std::ostringstream ss;
  ss << in.rdbuf();
  const auto j = nlohmann::json::parse(ss.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw runtime_error(where + " is not valid JSON (corrupt); cannot resume");
  if (j.value("format", std::string()) != detail::measurement_format ||
      j.value("format_version", 0) != detail::measurement_format_version)
    throw runtime_error(where + " is not a gelmech measurement file of format " +
                        std::to_string(detail::measurement_format_version) + " (rerun the study without --resume)");
  if (!j.contains("index") || !j["index"].is_number_unsigned() || j["index"].get<std::size_t>() != k)
    throw runtime_error(where + " is the measurement of another target (index " +
                        (j.contains("index") ? j["index"].dump() : std::string("missing")) + ", expected " +
                        std::to_string(k) + ")");
  const auto saved = run_identity::from_json(j.value("identity", nlohmann::json{}), path.string());
  if (const auto why = id.mismatch(saved); !why.empty())
    throw runtime_error(where + " belongs to another run: it " + why);
  if (!j.contains("measurement") || !j.contains("checksum") || !j["checksum"].is_string())
    throw runtime_error(where + " has no measurement or no checksum");
  const std::string sum = checksum_hex(j["measurement"].dump());
  if (sum != j["checksum"].get<std::string>())
    throw runtime_error(where + " is corrupt: its checksum does not match its contents");
  if (sum != expected_checksum)
    throw runtime_error(where + " is not the file the checkpoint recorded (checksum " + sum + ", the checkpoint says " +
                        expected_checksum + ")");
  try {
    return phi_measurement_from(j["measurement"]);
  } catch (const nlohmann::json::exception& e) {
    throw runtime_error(where + " has a measurement that does not read back: " + e.what());
  }
}

}  // namespace gelmech::protocol
