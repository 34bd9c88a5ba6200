// Compiled once per GELMECH_TERM_CASE by tests/dem/CMakeLists.txt: case 0 is a valid force term and must compile;
// case 1 lacks add(), case 2 has an add() of the wrong signature (no Update parameter): each build must fail with
// the message of dem/force_terms.hpp that names the member (the ctest case matches it in the compiler's output).
#include "gelmech/contact/law.hpp"
#include "gelmech/contact/normal/hooke.hpp"
#include "gelmech/dem/system.hpp"

#ifndef GELMECH_TERM_CASE
#define GELMECH_TERM_CASE 0
#endif

namespace gd = gelmech::dem;

/// A uniform field along z.
struct field {
  static constexpr bool present = true;
  double fz = 0.1;
#if GELMECH_TERM_CASE == 0
  template <bool Update>
  void add(const gd::term_view<double>&, std::size_t, double* f, double*) const noexcept {
    f[2] += fz;
  }
#elif GELMECH_TERM_CASE == 2
  void add(const gd::term_view<double>&, std::size_t, double* f, double*) const noexcept { f[2] += fz; }
#endif
};

int main() {
  using law = gelmech::contact::law<gelmech::contact::normal::hooke<double>>;
  gd::particles<double> ps;
  ps.add(1, {0.0, 0.0, 0.0}, 0.5, 1.0, gd::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  gd::settings<double> st;
  st.dt = 0.01;
  gd::system<law, field> s(ps, gd::box<double>{{-5, -5, -5}, {5, 5, 5}, {false, false, false}}, {{1.0}}, st);
  s.run(10);
  return s.state().v[2] > 0 ? 0 : 1;
}
