// A named per-particle value (stress, displacement, cluster id, ...) added to a dump or a VTK file beside the
// standard columns, and the checks the particle writers share: array sizes against N, names usable as a LAMMPS
// dump label and as a VTK array name.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gelmech/core/error.hpp"

namespace gelmech::io {

/// One extra column: `values[i]` belongs to particle i (the particles' current order, as state() holds it).
struct particle_column {
  std::string name;            ///< no blanks, quotes or markup characters: a dump label and a VTK array name
  std::vector<double> values;  ///< N values
};

namespace detail {

inline std::string size_requirement(std::size_t n) { return "must equal the number of particles N = " + std::to_string(n); }

/// All arrays of a particles<Real> have the sizes that N = size() implies.
template <class Particles>
void check_particles(const char* where, const Particles& p) {
  const std::size_t n = p.size();
  auto need = [&](const char* name, std::size_t have, std::size_t want) {
    if (have != want)
      throw_invalid_argument(where, name, have, ("must equal " + std::to_string(want) + " (N = " + std::to_string(n) + ")").c_str());
  };
  need("particles.x.size()", p.x.size(), 3 * n);
  need("particles.v.size()", p.v.size(), 3 * n);
  need("particles.radius.size()", p.radius.size(), n);
  need("particles.group.size()", p.group.size(), n);
}

/// The optional per-particle coordination (empty = not written) has N entries.
inline void check_coordination(const char* where, const std::vector<int>& z, std::size_t n) {
  if (!z.empty() && z.size() != n) throw_invalid_argument(where, "coordination.size()", z.size(), size_requirement(n).c_str());
}

/// Extra columns: N values each, names non-empty, free of blanks and markup, distinct from each other and from
/// the writer's own columns (`reserved`).
inline void check_columns(const char* where, const std::vector<particle_column>& extra, std::size_t n,
                          const std::vector<std::string>& reserved) {
  for (std::size_t c = 0; c < extra.size(); ++c) {
    const std::string& name = extra[c].name;
    const std::string label = "extra[" + std::to_string(c) + "]";
    if (name.empty() || name.find_first_of(" \t\r\n\"'<>&,") != std::string::npos)
      throw invalid_argument(std::string(where) + ": " + label + ".name = '" + name +
                             "' must be non-empty without blanks, quotes, commas or <>&");
    for (const auto& r : reserved)
      if (r == name)
        throw invalid_argument(std::string(where) + ": " + label + ".name = '" + name + "' is a standard column");
    for (std::size_t d = 0; d < c; ++d)
      if (extra[d].name == name)
        throw invalid_argument(std::string(where) + ": " + label + ".name = '" + name + "' repeats extra[" +
                               std::to_string(d) + "]");
    if (extra[c].values.size() != n)
      throw_invalid_argument(where, (label + ".values.size() ('" + name + "')").c_str(), extra[c].values.size(),
                             size_requirement(n).c_str());
  }
}

}  // namespace detail

}  // namespace gelmech::io
