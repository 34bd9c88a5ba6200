// The critical time step of a contact law for velocity Verlet: the highest eigenfrequency of a linearised pair in
// contact (12 degrees of freedom: translation and rotation of both spheres; springs k_n on the normal overlap, k_t
// on the slip of the contact points, k_r on the relative rolling rotation), with the damping of each mode.
// Verlet is stable for omega dt < 2 (sqrt(1 + zeta^2) - zeta) = 2 / (zeta + sqrt(1 + zeta^2)) (no cancellation).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "gelmech/contact/law.hpp"
#include "gelmech/contact/type_table.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact {

/// One kind of sphere: radius [D], mass [m] and material type (the row of a type_table; 0 with one material);
/// solid spheres, moment of inertia 0.4 m R^2.
template <class Real>
struct sphere_species {
  Real radius;
  Real mass;
  int type = 0;
};

/// Result of the critical-time-step analysis.
template <class Real>
struct time_step_limit {
  Real dt_critical;      ///< Verlet stability limit of the stiffest damped pair mode [t]
  Real omega_max;        ///< its angular frequency [1/t]
  Real zeta;             ///< its damping ratio
  std::string mode;      ///< "normal", "tangential" or "rolling": the spring holding most of that mode's energy
  Real dt_recommended;   ///< dt_critical * safety (default safety 0.25: ~25 steps per period)
};

namespace detail {

/// Spring and dashpot matrices of a linearised pair with n along z. Degrees of freedom:
/// [x_i(3), theta_i(3), x_j(3), theta_j(3)].
template <class Real>
struct pair_matrices {
  Eigen::Matrix<Real, 12, 12> Kn, Kt, Kr, C, M;
};

template <class Law>
pair_matrices<typename Law::real> linearised_pair(const typename Law::coeffs& c, const sphere_species<typename Law::real>& a,
                                                  const sphere_species<typename Law::real>& b,
                                                  typename Law::real overlap) {
  using Real = typename Law::real;
  using Row = Eigen::Matrix<Real, 1, 12>;
  pair_matrices<Real> pm;
  pm.Kn.setZero();
  pm.Kt.setZero();
  pm.Kr.setZero();
  pm.C.setZero();
  pm.M.setZero();
  const Real m_eff = a.mass * b.mass / (a.mass + b.mass);
  for (int k = 0; k < 3; ++k) {
    pm.M(k, k) = a.mass;
    pm.M(3 + k, 3 + k) = Real(0.4) * a.mass * a.radius * a.radius;
    pm.M(6 + k, 6 + k) = b.mass;
    pm.M(9 + k, 9 + k) = Real(0.4) * b.mass * b.radius * b.radius;
  }
  // Normal overlap rate: -(v_i - v_j).n with n = z.
  Row gn = Row::Zero();
  gn(2) = -1;
  gn(8) = 1;
  pm.Kn = Law::normal_stiffness(c, overlap, a.radius * b.radius / (a.radius + b.radius)) * gn.transpose() * gn;
  const damping_rates<Real> gamma = Law::damping(c);
  const Real k_t = Law::tangential_stiffness(c);
  pm.C = gamma.normal * m_eff * gn.transpose() * gn;
  // Slip of the contact points (i minus j) along x and y: v_rel - (R_i w_i + R_j w_j) x n.
  for (int t = 0; t < 2; ++t) {
    Row gt = Row::Zero();
    gt(t) = 1;
    gt(6 + t) = -1;
    // ((R_i w_i + R_j w_j) x z)_x = (R_i w_i + R_j w_j)_y ; _y = -(...)_x
    const int w = (t == 0) ? 1 : 0;
    const Real sgn = (t == 0) ? Real(-1) : Real(1);
    gt(3 + w) = sgn * a.radius;
    gt(9 + w) = sgn * b.radius;
    if constexpr (Law::tangential_type::present) pm.Kt += k_t * gt.transpose() * gt;
    pm.C += gamma.tangential * m_eff * gt.transpose() * gt;
    if constexpr (Law::rolling_type::present) {
      // Relative rolling rotation (theta_i - theta_j) about x and y.
      Row gr = Row::Zero();
      gr(3 + t) = 1;
      gr(9 + t) = -1;
      pair_state<Real> s{};
      s.radius_i = a.radius;
      s.radius_j = b.radius;
      s.m_eff = m_eff;
      s.r_eff = a.radius * b.radius / (a.radius + b.radius);
      const Real k_r = Law::rolling_stiffness(c, s);
      pm.Kr += k_r * gr.transpose() * gr;
    }
  }
  return pm;
}

}  // namespace detail

namespace detail {

/// Refuses, as `name` = overlap of `where`, an overlap at which some species' contact with its own kind has a
/// normal stiffness that is not > 0 (the time step analysis linearises the law there). The callers name their own
/// parameter: critical_time_step's `overlap`, dem::system's settings key `time_step_overlap`.
template <class Law, class CoeffsOf>
void require_stiff_at(const CoeffsOf& coeffs_of, const std::vector<sphere_species<typename Law::real>>& species,
                      typename Law::real overlap, const char* where, const char* name, const char* advice) {
  using Real = typename Law::real;
  for (const auto& sp : species) {
    const Real k_n = Law::normal_stiffness(coeffs_of(sp, sp), overlap, sp.radius / 2);  // R_eff of two such spheres
    if (!(k_n > Real(0)))
      throw_invalid_argument(where, name, overlap,
                             ("gives the normal stiffness " + std::to_string(double(k_n)) + ", which must be > 0: " +
                              advice)
                                 .c_str());
  }
}

/// critical_time_step over every pair of species, the coefficients of species a and b from coeffs_of(a, b).
template <class Law, class CoeffsOf>
time_step_limit<typename Law::real> critical_time_step(const CoeffsOf& coeffs_of,
                                                       const std::vector<sphere_species<typename Law::real>>& species,
                                                       typename Law::real safety, typename Law::real overlap) {
  using Real = typename Law::real;
  constexpr const char* where = "gelmech::contact::critical_time_step";
  if (species.empty()) throw invalid_argument(std::string(where) + ": species is empty");
  require_positive(where, "safety", safety);
  require_nonnegative(where, "overlap", overlap);
  for (const auto& sp : species) {
    require_positive(where, "radius", sp.radius);
    require_positive(where, "mass", sp.mass);
  }
  require_stiff_at<Law>(coeffs_of, species, overlap, where, "overlap", "give the largest overlap the scene reaches");
  // Eigen's generalized solver works in double or long double; float pairs are analysed in double.
  using Work = std::conditional_t<std::is_same_v<Real, float>, double, Real>;
  time_step_limit<Real> best{std::numeric_limits<Real>::infinity(), 0, 0, "none", 0};
  for (std::size_t a = 0; a < species.size(); ++a) {
    for (std::size_t b = a; b < species.size(); ++b) {
      const auto pm = linearised_pair<Law>(coeffs_of(species[a], species[b]), species[a], species[b], overlap);
      const Eigen::Matrix<Work, 12, 12> K = (pm.Kn + pm.Kt + pm.Kr).template cast<Work>();
      const Eigen::Matrix<Work, 12, 12> M = pm.M.template cast<Work>();
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix<Work, 12, 12>> es(K, M);
      const Work scale = es.eigenvalues().cwiseAbs().maxCoeff();
      for (int k = 0; k < 12; ++k) {
        const Work w2 = es.eigenvalues()(k);
        if (!(w2 > scale * Work(1e-10))) continue;  // rigid-body modes
        const auto phi = es.eigenvectors().col(k);  // M-normalised
        const Work w = std::sqrt(w2);
        const Work zeta = phi.dot(pm.C.template cast<Work>() * phi) / (2 * w);
        const Work dt = 2 / (w * (zeta + std::sqrt(1 + zeta * zeta)));
        if (dt < Work(best.dt_critical)) {
          const Work en = phi.dot(pm.Kn.template cast<Work>() * phi);
          const Work et = phi.dot(pm.Kt.template cast<Work>() * phi);
          const Work er = phi.dot(pm.Kr.template cast<Work>() * phi);
          best.dt_critical = Real(dt);
          best.omega_max = Real(w);
          best.zeta = Real(zeta);
          best.mode = en >= et && en >= er ? "normal" : (et >= er ? "tangential" : "rolling");
        }
      }
    }
  }
  best.dt_recommended = best.dt_critical * safety;
  return best;
}

}  // namespace detail

/// Critical time step of `Law` (coefficients c) for contacts between the given species (all pairs are checked;
/// the lightest pair decides), with the springs linearised at `overlap` [D] (the law's normal_stiffness there:
/// any overlap for a Hookean law; for a stiffening one such as Hertz, the largest overlap the scene reaches).
/// Throws gelmech::invalid_argument for an empty set, non-positive radius/mass/safety, a negative overlap, or a
/// normal stiffness that is not > 0 at that overlap. The species' types are ignored (one material).
template <class Law>
time_step_limit<typename Law::real> critical_time_step(const typename Law::coeffs& c,
                                                       const std::vector<sphere_species<typename Law::real>>& species,
                                                       typename Law::real safety = typename Law::real(0.25),
                                                       typename Law::real overlap = typename Law::real(0)) {
  using S = sphere_species<typename Law::real>;
  return detail::critical_time_step<Law>([&](const S&, const S&) -> const typename Law::coeffs& { return c; },
                                         species, safety, overlap);
}

/// The same for several materials: the pair of species a and b has the coefficients table(a.type, b.type). Throws
/// gelmech::invalid_argument also for a species type outside the table or an incomplete table.
template <class Law>
time_step_limit<typename Law::real> critical_time_step(const type_table<Law>& table,
                                                       const std::vector<sphere_species<typename Law::real>>& species,
                                                       typename Law::real safety = typename Law::real(0.25),
                                                       typename Law::real overlap = typename Law::real(0)) {
  constexpr const char* where = "gelmech::contact::critical_time_step";
  table.require_complete(where);
  for (const auto& sp : species)
    if (sp.type < 0 || sp.type >= table.types())
      throw_invalid_argument(where, "species type", sp.type,
                             ("must lie in [0, " + std::to_string(table.types() - 1) + "]").c_str());
  using S = sphere_species<typename Law::real>;
  return detail::critical_time_step<Law>(
      [&](const S& a, const S& b) -> const typename Law::coeffs& { return table(a.type, b.type); }, species, safety,
      overlap);
}

}  // namespace gelmech::contact
