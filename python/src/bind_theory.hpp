// gelmech.theory: the closed-form micromechanics (Eq. 5-21) in double precision. Parameter sets are classes with
// the C++ structs' fields; functions of a strain, an angle or a volume fraction take a number or any NumPy array
// (broadcast against each other) and return a float or an array of that shape; struct results are dicts.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "gelmech/theory.hpp"

#include "common.hpp"

namespace gelmech_py {

namespace th = gelmech::theory;
using CP = th::contact_params<double>;
using RP = th::rolling_params<double>;
using SP = th::stress_params<double>;
using CS = th::chain_scaling<double>;
using YP = th::yield_params<double>;

// ---- enums as strings --------------------------------------------------------------------------------------------

inline th::band_model band_from(const char* where, const std::string& s) {
  if (s == "exact") return th::band_model::exact;
  if (s == "paper_single_angle") return th::band_model::paper_single_angle;
  throw_invalid_argument(where, "band", s.c_str(), "must be exact or paper_single_angle");
}
inline const char* to_string(th::band_model b) { return b == th::band_model::exact ? "exact" : "paper_single_angle"; }
inline th::slip_law slip_from(const char* where, const std::string& s) {
  if (s == "coulomb") return th::slip_law::coulomb;
  if (s == "seed_eq19") return th::slip_law::seed_eq19;
  throw_invalid_argument(where, "slip", s.c_str(), "must be coulomb or seed_eq19");
}
inline const char* to_string(th::slip_law s) { return s == th::slip_law::coulomb ? "coulomb" : "seed_eq19"; }
inline th::yield_strain_level level_from(const char* where, const std::string& s) {
  if (s == "particle") return th::yield_strain_level::particle;
  if (s == "chain_stiffness") return th::yield_strain_level::chain_stiffness;
  if (s == "chain") return th::yield_strain_level::chain;
  throw_invalid_argument(where, "level", s.c_str(), "must be particle, chain_stiffness or chain");
}
inline const char* to_string(th::yield_strain_level l) {
  switch (l) {
    case th::yield_strain_level::particle: return "particle";
    case th::yield_strain_level::chain_stiffness: return "chain_stiffness";
    case th::yield_strain_level::chain: return "chain";
  }
  return "?";
}

/// f(x) elementwise over an array (a float for a scalar input).
template <class F>
py::object map1(const char* where, const char* name, const py::object& x, F&& f) {
  broadcast b(where, {{name, x}});
  py::array_t<double> out(b.shape);
  double* o = out.mutable_data();
  for (py::ssize_t k = 0; k < b.size; ++k) o[k] = f(b.at(0, k));
  if (b.shape.empty()) return py::float_(o[0]);
  return std::move(out);
}

template <class F>
py::object map2(const char* where, const char* n1, const py::object& x1, const char* n2, const py::object& x2, F&& f) {
  broadcast b(where, {{n1, x1}, {n2, x2}});
  py::array_t<double> out(b.shape);
  double* o = out.mutable_data();
  for (py::ssize_t k = 0; k < b.size; ++k) o[k] = f(b.at(0, k), b.at(1, k));
  if (b.shape.empty()) return py::float_(o[0]);
  return std::move(out);
}

inline std::string fmt(double v) { return gelmech::detail::format_value(v); }

inline std::string repr(const CP& p) {
  return "ContactParams(k_n=" + fmt(p.k_n) + ", k_t=" + fmt(p.k_t) + ", mu=" + fmt(p.mu) + ", F0=" + fmt(p.F0) +
         ", lever=" + fmt(p.lever) + ")";
}

inline py::dict band_dict(const th::sliding_band<double>& b) {
  py::dict d;
  d["sliding"] = b.sliding;
  d["theta_lo"] = b.theta_lo;
  d["theta_hi"] = b.theta_hi;
  d["chi_lo"] = b.chi_lo;
  d["chi_hi"] = b.chi_hi;
  d["width"] = b.width;
  return d;
}

inline py::dict stress_terms_dict(const th::stress_terms<double>& t) {
  py::dict d;
  d["normal"] = t.normal;
  d["tangential_elastic"] = t.tangential_elastic;
  d["tangential_slip"] = t.tangential_slip;
  d["total"] = t.total;
  d["sliding"] = t.sliding;
  return d;
}

inline py::dict quadrature_dict(const th::quadrature_result<double>& r) {
  py::dict d;
  d["value"] = r.value;
  d["error"] = r.error;
  d["l1"] = r.l1;
  d["evaluations"] = r.evaluations;
  d["pieces"] = r.pieces;
  d["converged"] = r.converged;
  return d;
}

inline void bind_theory(py::module_& top) {
  py::module_ m = top.def_submodule("theory", "The seed paper's micromechanical theory (Eq. 5-21; docs/theory.md)");

  // ---- parameter sets ------------------------------------------------------------------------------------------
  py::class_<CP>(m, "ContactParams",
                 "One contact (Eq. 11-13): k_n, k_t [force/length], mu [-], F0 [force], lever L [length] (D/2 for a "
                 "particle, q for a chain). Validated where used.")
      .def(py::init([](double k_n, double k_t, double mu, double F0, double lever) { return CP{k_n, k_t, mu, F0, lever}; }),
           py::arg("k_n"), py::arg("k_t"), py::arg("mu"), py::arg("F0"), py::arg("lever"))
      .def_readwrite("k_n", &CP::k_n)
      .def_readwrite("k_t", &CP::k_t)
      .def_readwrite("mu", &CP::mu)
      .def_readwrite("F0", &CP::F0)
      .def_readwrite("lever", &CP::lever)
      .def("__repr__", [](const CP& p) { return repr(p); });
  m.def("particle_contact", &th::particle_contact<double>, py::arg("k_n"), py::arg("k_t"), py::arg("mu"),
        py::arg("F0"), py::arg("D"), "A particle-level contact: lever D/2 (Eq. 5-15).");

  py::class_<RP>(m, "RollingParams", "Rolling resistance (Eq. 16): mu_r [-], kr_ratio = k_r/(k_t L^2) [-] (Eq. 3: 1).")
      .def(py::init([](double mu_r, double kr_ratio) { return RP{mu_r, kr_ratio}; }), py::arg("mu_r") = 0.5,
           py::arg("kr_ratio") = 1.0)
      .def_readwrite("mu_r", &RP::mu_r)
      .def_readwrite("kr_ratio", &RP::kr_ratio)
      .def("__repr__", [](const RP& r) { return "RollingParams(mu_r=" + fmt(r.mu_r) + ", kr_ratio=" + fmt(r.kr_ratio) + ")"; });

  py::class_<SP>(m, "StressParams",
                 "Inputs of sigma_33 (Eq. 17-20): chain k_n, k_t [force/length], mu, F0 [force], q [length], n_c "
                 "[1/length^3], z_c, alpha, m (1 or 2), mu_r, kr_ratio, band ('exact' or 'paper_single_angle'), slip "
                 "('coulomb' or 'seed_eq19'), criterion (a ContactParams deciding the band, or None).")
      .def(py::init([](double k_n, double k_t, double mu, double F0, double q, double n_c, double z_c, double alpha,
                       int m_, double mu_r, double kr_ratio, const std::string& band, const std::string& slip,
                       std::optional<CP> criterion) {
             constexpr const char* where = "gelmech.theory.StressParams";
             SP p;
             p.k_n = k_n;
             p.k_t = k_t;
             p.mu = mu;
             p.F0 = F0;
             p.q = q;
             p.n_c = n_c;
             p.z_c = z_c;
             p.alpha = alpha;
             p.m = m_;
             p.mu_r = mu_r;
             p.kr_ratio = kr_ratio;
             p.band = band_from(where, band);
             p.slip = slip_from(where, slip);
             p.criterion = criterion;
             return p;
           }),
           py::kw_only(), py::arg("k_n") = SP::unset, py::arg("k_t") = SP::unset, py::arg("mu") = SP::unset,
           py::arg("F0") = SP::unset, py::arg("q") = SP::unset, py::arg("n_c") = SP::unset,
           py::arg("z_c") = SP::unset, py::arg("alpha") = SP::unset, py::arg("m") = 1, py::arg("mu_r") = SP::unset,
           py::arg("kr_ratio") = 1.0, py::arg("band") = "exact", py::arg("slip") = "coulomb",
           py::arg("criterion") = py::none())
      .def_readwrite("k_n", &SP::k_n)
      .def_readwrite("k_t", &SP::k_t)
      .def_readwrite("mu", &SP::mu)
      .def_readwrite("F0", &SP::F0)
      .def_readwrite("q", &SP::q)
      .def_readwrite("n_c", &SP::n_c)
      .def_readwrite("z_c", &SP::z_c)
      .def_readwrite("alpha", &SP::alpha)
      .def_readwrite("m", &SP::m)
      .def_readwrite("mu_r", &SP::mu_r)
      .def_readwrite("kr_ratio", &SP::kr_ratio)
      .def_property(
          "band", [](const SP& p) { return to_string(p.band); },
          [](SP& p, const std::string& s) { p.band = band_from("gelmech.theory.StressParams", s); })
      .def_property(
          "slip", [](const SP& p) { return to_string(p.slip); },
          [](SP& p, const std::string& s) { p.slip = slip_from("gelmech.theory.StressParams", s); })
      .def_readwrite("criterion", &SP::criterion)
      .def("__repr__", [](const SP& p) {
        return "StressParams(k_n=" + fmt(p.k_n) + ", k_t=" + fmt(p.k_t) + ", mu=" + fmt(p.mu) + ", F0=" + fmt(p.F0) +
               ", q=" + fmt(p.q) + ", n_c=" + fmt(p.n_c) + ", z_c=" + fmt(p.z_c) + ", alpha=" + fmt(p.alpha) +
               ", m=" + std::to_string(p.m) + ", mu_r=" + fmt(p.mu_r) + ", kr_ratio=" + fmt(p.kr_ratio) + ", band='" +
               to_string(p.band) + "', slip='" + to_string(p.slip) + "', criterion=" +
               (p.criterion ? repr(*p.criterion) : std::string("None")) + ")";
      });

  py::class_<CS>(m, "ChainScaling",
                 "Kantor-Webman chain scaling: d, d_f, d_1 and the prefactors c_q, c_N, c_kn, c_kt (default 1).")
      .def(py::init([](double d, double d_f, double d_1, double c_q, double c_N, double c_kn, double c_kt) {
             return CS{d, d_f, d_1, c_q, c_N, c_kn, c_kt};
           }),
           py::kw_only(), py::arg("d") = 3.0, py::arg("d_f") = 2.3, py::arg("d_1") = 1.6, py::arg("c_q") = 1.0,
           py::arg("c_N") = 1.0, py::arg("c_kn") = 1.0, py::arg("c_kt") = 1.0)
      .def_readwrite("d", &CS::d)
      .def_readwrite("d_f", &CS::d_f)
      .def_readwrite("d_1", &CS::d_1)
      .def_readwrite("c_q", &CS::c_q)
      .def_readwrite("c_N", &CS::c_N)
      .def_readwrite("c_kn", &CS::c_kn)
      .def_readwrite("c_kt", &CS::c_kt)
      .def("__repr__", [](const CS& s) {
        return "ChainScaling(d=" + fmt(s.d) + ", d_f=" + fmt(s.d_f) + ", d_1=" + fmt(s.d_1) + ", c_q=" + fmt(s.c_q) +
               ", c_N=" + fmt(s.c_N) + ", c_kn=" + fmt(s.c_kn) + ", c_kt=" + fmt(s.c_kt) + ")";
      });

  // YieldParams: flat keywords (mu_r, kr_ratio -> .rolling; d ... c_kt -> .chain), defaults = Table I.
  const YP def{};
  py::class_<YP> yp(m, "YieldParams",
                    "The yield-stress law (Eq. 21). Defaults: the seed's Table I in reduced units D = k_n = 1 (k_t = 1, "
                    "mu = mu_r = 0.5, F0 = 0.005, m = 2), d = 3, d_f = 2.3, d_1 = 1.6, z = 4, alpha = 3.3 phi^(4/3), "
                    "level 'particle'. mu_r, kr_ratio are the .rolling fields and d ... c_kt the .chain fields.");
  yp.def(py::init([](double D, double k_n, double k_t, double mu, double F0, double mu_r, double kr_ratio, int m_,
                     double d, double d_f, double d_1, double c_q, double c_N, double c_kn, double c_kt,
                     double alpha_prefactor, double alpha_exponent, double z, const std::string& level) {
           YP y;
           y.D = D;
           y.k_n = k_n;
           y.k_t = k_t;
           y.mu = mu;
           y.F0 = F0;
           y.rolling = {mu_r, kr_ratio};
           y.m = m_;
           y.chain = {d, d_f, d_1, c_q, c_N, c_kn, c_kt};
           y.alpha_prefactor = alpha_prefactor;
           y.alpha_exponent = alpha_exponent;
           y.z = z;
           y.level = level_from("gelmech.theory.YieldParams", level);
           return y;
         }),
         py::kw_only(), py::arg("D") = def.D, py::arg("k_n") = def.k_n, py::arg("k_t") = def.k_t, py::arg("mu") = def.mu,
         py::arg("F0") = def.F0, py::arg("mu_r") = def.rolling.mu_r, py::arg("kr_ratio") = def.rolling.kr_ratio,
         py::arg("m") = def.m, py::arg("d") = def.chain.d, py::arg("d_f") = def.chain.d_f, py::arg("d_1") = def.chain.d_1,
         py::arg("c_q") = def.chain.c_q, py::arg("c_N") = def.chain.c_N, py::arg("c_kn") = def.chain.c_kn,
         py::arg("c_kt") = def.chain.c_kt, py::arg("alpha_prefactor") = def.alpha_prefactor,
         py::arg("alpha_exponent") = def.alpha_exponent, py::arg("z") = def.z, py::arg("level") = "particle")
      .def_readwrite("D", &YP::D)
      .def_readwrite("k_n", &YP::k_n)
      .def_readwrite("k_t", &YP::k_t)
      .def_readwrite("mu", &YP::mu)
      .def_readwrite("F0", &YP::F0)
      .def_readwrite("rolling", &YP::rolling)
      .def_readwrite("m", &YP::m)
      .def_readwrite("chain", &YP::chain)
      .def_readwrite("alpha_prefactor", &YP::alpha_prefactor)
      .def_readwrite("alpha_exponent", &YP::alpha_exponent)
      .def_readwrite("z", &YP::z)
      .def_property(
          "level", [](const YP& y) { return to_string(y.level); },
          [](YP& y, const std::string& s) { y.level = level_from("gelmech.theory.YieldParams", s); });
#define GELMECH_PY_FLAT(name, member)                                                     \
  yp.def_property(                                                                        \
      #name, [](const YP& y) { return y.member.name; }, [](YP& y, double v) { y.member.name = v; });
  GELMECH_PY_FLAT(mu_r, rolling)
  GELMECH_PY_FLAT(kr_ratio, rolling)
  GELMECH_PY_FLAT(d, chain)
  GELMECH_PY_FLAT(d_f, chain)
  GELMECH_PY_FLAT(d_1, chain)
  GELMECH_PY_FLAT(c_q, chain)
  GELMECH_PY_FLAT(c_N, chain)
  GELMECH_PY_FLAT(c_kn, chain)
  GELMECH_PY_FLAT(c_kt, chain)
#undef GELMECH_PY_FLAT
  yp.def("__repr__", [](const YP& y) {
    return "YieldParams(D=" + fmt(y.D) + ", k_n=" + fmt(y.k_n) + ", k_t=" + fmt(y.k_t) + ", mu=" + fmt(y.mu) +
           ", F0=" + fmt(y.F0) + ", mu_r=" + fmt(y.rolling.mu_r) + ", kr_ratio=" + fmt(y.rolling.kr_ratio) +
           ", m=" + std::to_string(y.m) + ", d=" + fmt(y.chain.d) + ", d_f=" + fmt(y.chain.d_f) + ", d_1=" +
           fmt(y.chain.d_1) + ", c_q=" + fmt(y.chain.c_q) + ", c_N=" + fmt(y.chain.c_N) + ", c_kn=" + fmt(y.chain.c_kn) +
           ", c_kt=" + fmt(y.chain.c_kt) + ", alpha_prefactor=" + fmt(y.alpha_prefactor) + ", alpha_exponent=" +
           fmt(y.alpha_exponent) + ", z=" + fmt(y.z) + ", level='" + to_string(y.level) + "')";
  });

  // ---- critical strain, band, kinematics (Eq. 5-16) --------------------------------------------------------------
  m.def("critical_strain", [](const CP& p) { return th::critical_strain(p); }, py::arg("p"),
        "Eq. (15): e_c of one contact [-].");
  m.def(
      "critical_strain",
      py::vectorize([](double k_n, double k_t, double mu, double F0, double lever) {
        return th::critical_strain(CP{k_n, k_t, mu, F0, lever});
      }),
      py::arg("k_n"), py::arg("k_t"), py::arg("mu"), py::arg("F0"), py::arg("lever"),
      "Eq. (15), vectorised over every parameter (NumPy broadcasting): e_c = 2 mu F0 (mubar + hypot(mubar, 1)) / "
      "(k_t L) [-], lever L = D/2 for particles.");
  m.def("mu_bar", [](const CP& p) { return th::mu_bar(p); }, py::arg("p"), "mubar = mu k_n / k_t (Eq. 13).");
  m.def(
      "sliding_band",
      [](const CP& p, const py::object& e_o, const std::string& model) {
        const th::band_model bm = band_from("gelmech.theory.sliding_band", model);
        broadcast b("gelmech.theory.sliding_band", {{"e_o", e_o}});
        outputs o(b.shape);
        bool* sliding = o.flag("sliding");
        bool* real = o.flag("real");
        double *lo = o.real("theta_lo"), *hi = o.real("theta_hi"), *clo = o.real("chi_lo"), *chi = o.real("chi_hi"),
               *w = o.real("width"), *disc = o.real("discriminant"), *a = o.real("a"), *ex = o.real("excess"),
               *tlo = o.real("tan_lo"), *thi = o.real("tan_hi"), *cot = o.real("cot_hi");
        double ec = 0, mubar = 0;
        for (py::ssize_t k = 0; k < b.size; ++k) {
          const auto s = th::sliding_band_at(p, b.at(0, k), bm);
          sliding[k] = s.sliding;
          real[k] = s.roots.real;
          lo[k] = s.theta_lo;
          hi[k] = s.theta_hi;
          clo[k] = s.chi_lo;
          chi[k] = s.chi_hi;
          w[k] = s.width;
          disc[k] = s.roots.discriminant;
          a[k] = s.roots.a;
          ex[k] = s.roots.excess;
          tlo[k] = s.roots.tan_lo;
          thi[k] = s.roots.tan_hi;
          cot[k] = s.roots.cot_hi;
          ec = s.roots.critical_strain;
          mubar = s.roots.mubar;
        }
        py::dict d = o.dict();
        if (b.size == 0) {
          ec = th::critical_strain(p);
          mubar = th::mu_bar(p);
        }
        d["critical_strain"] = ec;
        d["mubar"] = mubar;
        return d;
      },
      py::arg("p"), py::arg("e_o"), py::arg("model") = "exact",
      "Eq. (13)-(14): the band of sliding contacts theta_lo < theta < theta_hi at strain e_o (array), with the roots "
      "of Eq. (14) (tan_lo, tan_hi, cot_hi, discriminant, a), excess = e_o - e_c, chi = pi/2 - theta. model: 'exact' "
      "or 'paper_single_angle'.");
  m.def(
      "contact_slides",
      [](const CP& p, const py::object& e_o, const py::object& theta) {
        broadcast b("gelmech.theory.contact_slides", {{"e_o", e_o}, {"theta", theta}});
        py::array_t<bool> out(b.shape);
        for (py::ssize_t k = 0; k < b.size; ++k) out.mutable_data()[k] = th::contact_slides(p, b.at(0, k), b.at(1, k));
        if (b.shape.empty()) return py::object(py::bool_(out.data()[0]));
        return py::object(out);
      },
      py::arg("p"), py::arg("e_o"), py::arg("theta"), "Eq. (13) directly: k_t s > mu (k_n delta + F0)?");
  m.def(
      "affine_kinematics",
      [](const py::object& e_o, const py::object& theta, const py::object& lever) {
        broadcast b("gelmech.theory.affine_kinematics", {{"e_o", e_o}, {"theta", theta}, {"lever", lever}});
        outputs o(b.shape);
        double *n = o.real("normal"), *t = o.real("tangential"), *t3 = o.real("tangential_3");
        for (py::ssize_t k = 0; k < b.size; ++k) {
          const auto u = th::affine_kinematics(b.at(0, k), b.at(1, k), b.at(2, k));
          n[k] = u.normal;
          t[k] = u.tangential;
          t3[k] = u.tangential_3;
        }
        return o.dict();
      },
      py::arg("e_o"), py::arg("theta"), py::arg("lever"),
      "Eq. (7)-(8): delta = L e_o cos^2, s = L e_o sin cos, s_3 = -L e_o sin^2 cos [length].");

  m.def("rolling_stiffness", &th::rolling_stiffness<double>, py::arg("p"), py::arg("r"), "k_r = kr_ratio k_t L^2.");
  m.def(
      "rolling_critical_angle",
      [](const CP& p, const RP& r, const py::object& delta) {
        return map1("gelmech.theory.rolling_critical_angle", "delta", delta,
                    [&](double x) { return th::rolling_critical_angle(p, r, x); });
      },
      py::arg("p"), py::arg("r"), py::arg("delta"), "Eq. (16): theta^E = mu_r (k_n delta + F0) L / k_r [rad].");
  m.def("rolling_critical_strain", &th::rolling_critical_strain<double>, py::arg("p"), py::arg("r"),
        "Eq. (15) for the rolling spring (k_t -> kr_ratio k_t, mu -> mu_r).");
  m.def(
      "network_yield_strain",
      [](const CP& p, const RP& r, int m_) {
        const auto y = th::network_yield_strain(p, r, m_);
        py::dict d;
        d["strain"] = y.strain;
        d["sliding_strain"] = y.sliding_strain;
        d["rolling_strain"] = y.rolling_strain;
        d["by_rolling"] = y.by_rolling;
        return d;
      },
      py::arg("p"), py::arg("r"), py::arg("m") = 2, "min(e_c, e_c,r) for m = 2, e_c for m = 1.");

  // ---- angular integrals (Eq. 18, 20) --------------------------------------------------------------------------
#define GELMECH_PY_INTEGRAL(name, what)                                                                   \
  m.def(                                                                                                  \
      #name,                                                                                              \
      [](const py::object& a, const py::object& b) {                                                      \
        return map2("gelmech.theory." #name, "a", a, "b", b, [](double x, double y) { return th::name(x, y); }); \
      },                                                                                                  \
      py::arg("a"), py::arg("b"), what " over [a, b] in [0, pi/2], cancellation-free (arrays broadcast).");
  GELMECH_PY_INTEGRAL(int_sin3cos2, "integral of sin^3 cos^2")
  GELMECH_PY_INTEGRAL(int_cos3sin2, "integral of cos^3 sin^2")
  GELMECH_PY_INTEGRAL(int_sin2cos, "integral of sin^2 cos")
  GELMECH_PY_INTEGRAL(int_cos4sin, "integral of cos^4 sin")
#undef GELMECH_PY_INTEGRAL

  // ---- sigma_33 (Eq. 17-20) ------------------------------------------------------------------------------------
  m.def(
      "sigma33",
      [](const SP& p, const py::object& e_o) {
        return map1("gelmech.theory.sigma33", "e_o", e_o, [&](double e) { return th::sigma33(p, e); });
      },
      py::arg("p"), py::arg("e_o"), "Eq. (17)-(20) in closed form, compressive positive [stress].");
  m.def(
      "sigma33_terms",
      [](const SP& p, const py::object& e_o) {
        broadcast b("gelmech.theory.sigma33_terms", {{"e_o", e_o}});
        outputs o(b.shape);
        double *n = o.real("normal"), *te = o.real("tangential_elastic"), *ts = o.real("tangential_slip"),
               *tot = o.real("total");
        bool* sl = o.flag("sliding");
        for (py::ssize_t k = 0; k < b.size; ++k) {
          const auto t = th::sigma33_terms(p, b.at(0, k));
          n[k] = t.normal;
          te[k] = t.tangential_elastic;
          ts[k] = t.tangential_slip;
          tot[k] = t.total;
          sl[k] = t.sliding;
        }
        return o.dict();
      },
      py::arg("p"), py::arg("e_o"), "sigma_33 split into its normal, elastic tangential and sliding parts.");
  m.def(
      "sigma33_elastic",
      [](const SP& p, const py::object& e_o) {
        return map1("gelmech.theory.sigma33_elastic", "e_o", e_o, [&](double e) { return th::sigma33_elastic(p, e); });
      },
      py::arg("p"), py::arg("e_o"), "K q e_o (k_n/5 + 2 k_el/15): sigma_33 with no contact sliding.");
  m.def("onset_strain", &th::onset_strain<double>, py::arg("p"),
        "The smaller critical strain of the active springs (where sigma_33 leaves the elastic line).");
  m.def(
      "sigma33_quadrature",
      [](const SP& p, double e_o, const std::string& method, std::optional<double> tolerance) {
        constexpr const char* where = "gelmech.theory.sigma33_quadrature";
        const double tol = tolerance ? *tolerance : 1e-10;
        if (method == "gauss_kronrod") {
          th::gauss_kronrod_integrator<double, 15> g;
          g.tolerance = tol;
          return quadrature_dict(th::sigma33_quadrature(p, e_o, g));
        }
        if (method == "tanh_sinh") return quadrature_dict(th::sigma33_quadrature(p, e_o, th::tanh_sinh_integrator<double>(tol)));
#if defined(GELMECH_HAVE_GSL)
        if (method == "gsl_qag") {
          th::gsl_qag_integrator g;
          g.tolerance = tol;
          return quadrature_dict(th::sigma33_quadrature(p, e_o, g));
        }
        if (method == "gsl_qags") {
          th::gsl_qags_integrator g;
          g.tolerance = tol;
          return quadrature_dict(th::sigma33_quadrature(p, e_o, g));
        }
        throw_invalid_argument(where, "method", method.c_str(), "must be gauss_kronrod, tanh_sinh, gsl_qag or gsl_qags");
#else
        throw_invalid_argument(where, "method", method.c_str(),
                               "must be gauss_kronrod or tanh_sinh (this module was built without GSL)");
#endif
      },
      py::arg("p"), py::arg("e_o"), py::arg("method") = "gauss_kronrod", py::arg("tolerance") = py::none(),
      "Eq. (17) integrated numerically from its definition (no closed form), split at the band edges: dict of "
      "value, error, l1, evaluations, pieces, converged. tolerance: relative (default 1e-10).");

  // ---- chain scaling -------------------------------------------------------------------------------------------
  m.def("correlation_exponent", &th::correlation_exponent<double>, py::arg("s"), "nu = 1/(d - d_f).");
  m.def(
      "chain_length",
      [](const CS& s, const py::object& phi, double D) {
        return map1("gelmech.theory.chain_length", "phi", phi, [&](double x) { return th::chain_length(s, x, D); });
      },
      py::arg("s"), py::arg("phi"), py::arg("D") = 1.0, "q = c_q D phi^(-1/(d - d_f)) [length].");
  m.def(
      "chain_particle_number",
      [](const CS& s, const py::object& phi) {
        return map1("gelmech.theory.chain_particle_number", "phi", phi,
                    [&](double x) { return th::chain_particle_number(s, x); });
      },
      py::arg("s"), py::arg("phi"), "N_c = c_N (q/D)^d_1.");
  m.def(
      "chain_number_density",
      [](const CS& s, const py::object& phi, double D) {
        return map1("gelmech.theory.chain_number_density", "phi", phi,
                    [&](double x) { return th::chain_number_density(s, x, D); });
      },
      py::arg("s"), py::arg("phi"), py::arg("D") = 1.0, "n_c from n_c N_c = phi/(pi D^3/6) [1/length^3].");
  m.def(
      "chain_normal_stiffness",
      [](const CS& s, const py::object& phi, double k_n) {
        return map1("gelmech.theory.chain_normal_stiffness", "phi", phi,
                    [&](double x) { return th::chain_normal_stiffness(s, x, k_n); });
      },
      py::arg("s"), py::arg("phi"), py::arg("k_n") = 1.0, "k_n,c = c_kn k_n phi^(d_1/(d - d_f)).");
  m.def(
      "chain_tangential_stiffness",
      [](const CS& s, const py::object& phi, double k_t) {
        return map1("gelmech.theory.chain_tangential_stiffness", "phi", phi,
                    [&](double x) { return th::chain_tangential_stiffness(s, x, k_t); });
      },
      py::arg("s"), py::arg("phi"), py::arg("k_t") = 1.0, "k_t,c = c_kt k_t phi^((2 + d_1)/(d - d_f)).");

  // ---- yield stress (Eq. 21) -----------------------------------------------------------------------------------
  m.def(
      "load_bearing_fraction",
      [](const YP& y, const py::object& phi) {
        return map1("gelmech.theory.load_bearing_fraction", "phi", phi,
                    [&](double x) { return th::load_bearing_fraction(y, x); });
      },
      py::arg("y"), py::arg("phi"), "alpha(phi) = alpha_0 phi^a.");
  m.def(
      "yield_strain",
      [](const YP& y, const py::object& phi) {
        broadcast b("gelmech.theory.yield_strain", {{"phi", phi}});
        outputs o(b.shape);
        double *s = o.real("strain"), *ss = o.real("sliding_strain"), *rs = o.real("rolling_strain");
        bool* br = o.flag("by_rolling");
        for (py::ssize_t k = 0; k < b.size; ++k) {
          const auto on = th::yield_strain(y, b.at(0, k));
          s[k] = on.strain;
          ss[k] = on.sliding_strain;
          rs[k] = on.rolling_strain;
          br[k] = on.by_rolling;
        }
        return o.dict();
      },
      py::arg("y"), py::arg("phi"), "e_y of Eq. (21) at the level y.level: dict strain, sliding_strain, rolling_strain, by_rolling.");
  m.def(
      "yield_stress",
      [](const YP& y, const py::object& phi) {
        return map1("gelmech.theory.yield_stress", "phi", phi, [&](double x) { return th::yield_stress(y, x); });
      },
      py::arg("y"), py::arg("phi"), "Eq. (21): P_Y(phi) [stress], vectorised over phi.");
  m.def(
      "yield_stress_exponent",
      [](const YP& y, const py::object& phi) {
        return map1("gelmech.theory.yield_stress_exponent", "phi", phi,
                    [&](double x) { return th::yield_stress_exponent(y, x); });
      },
      py::arg("y"), py::arg("phi"), "d ln P_Y / d ln phi, analytic.");
  m.def("chain_stress_params", &th::chain_stress_params<double>, py::arg("y"), py::arg("phi"),
        "The chain-level StressParams at phi (self-consistent: the chains' own band).");
  m.def("seed_stress_params", &th::seed_stress_params<double>, py::arg("y"), py::arg("phi"),
        "The seed's mixed reading: chain forces, band from yield_contact (docs/theory.md, Levels).");
  m.def("yield_contact", &th::yield_contact<double>, py::arg("y"), py::arg("phi"),
        "The contact whose critical strain is the yield strain at y.level.");

  // ---- fits ----------------------------------------------------------------------------------------------------
  m.def(
      "fit_power_law",
      [](const py::object& x, const py::object& y) {
        constexpr const char* where = "gelmech.theory.fit_power_law";
        const auto f = th::fit_power_law(to_vector(where, "x", x), to_vector(where, "y", y));
        py::dict d;
        d["prefactor"] = f.prefactor;
        d["exponent"] = f.exponent;
        d["log_prefactor"] = f.log_prefactor;
        d["se_log_prefactor"] = f.se_log_prefactor;
        d["se_exponent"] = f.se_exponent;
        d["cov_log_prefactor_exponent"] = f.cov_log_prefactor_exponent;
        d["r_squared"] = f.r_squared;
        d["residual_std"] = f.residual_std;
        d["n"] = f.n;
        return d;
      },
      py::arg("x"), py::arg("y"), "y = A x^b by least squares on (ln x, ln y), with standard errors.");
  m.def(
      "fit_yield_stress",
      [](const py::object& phi, const py::object& P_Y, const YP& start, const std::vector<std::string>& free,
         const py::object& sigma_log, int max_iterations, std::optional<double> step_tolerance) {
        constexpr const char* where = "gelmech.theory.fit_yield_stress";
        unsigned flags = 0;
        for (const auto& f : free) {
          if (f == "alpha_prefactor") flags |= th::fit_alpha_prefactor;
          else if (f == "alpha_exponent") flags |= th::fit_alpha_exponent;
          else if (f == "d_1") flags |= th::fit_d_1;
          else if (f == "d_f") flags |= th::fit_d_f;
          else
            throw_invalid_argument(where, "free", f.c_str(), "must name alpha_prefactor, alpha_exponent, d_1 or d_f");
        }
        th::yield_fit_options<double> opt;
        if (!sigma_log.is_none()) opt.sigma_log = to_vector(where, "sigma_log", sigma_log);
        opt.max_iterations = max_iterations;
        if (step_tolerance) opt.step_tolerance = *step_tolerance;
        const auto r = th::fit_yield_stress(to_vector(where, "phi", phi), to_vector(where, "P_Y", P_Y), start, flags, opt);
        py::dict d;
        d["params"] = r.params;
        d["names"] = r.names;
        py::dict values, errors;
        for (std::size_t j = 0; j < r.names.size(); ++j) {
          values[py::str(r.names[j])] = r.values[Eigen::Index(j)];
          errors[py::str(r.names[j])] = r.std_errors[Eigen::Index(j)];
        }
        d["values"] = values;
        d["std_errors"] = errors;
        const auto k = static_cast<py::ssize_t>(r.names.size());
        py::array_t<double> cov({k, k});
        for (py::ssize_t i = 0; i < k; ++i)
          for (py::ssize_t j = 0; j < k; ++j) cov.mutable_at(i, j) = r.covariance(i, j);
        d["covariance"] = cov;
        d["ssr"] = r.ssr;
        d["residual_std"] = r.residual_std;
        d["dof"] = r.dof;
        d["iterations"] = r.iterations;
        d["converged"] = r.converged;
        return d;
      },
      py::arg("phi"), py::arg("P_Y"), py::arg("start") = YP{},
      py::arg("free") = std::vector<std::string>{"alpha_prefactor", "d_1"}, py::arg("sigma_log") = py::none(),
      py::arg("max_iterations") = 200, py::arg("step_tolerance") = py::none(),
      "Levenberg-Marquardt fit of Eq. (21) in log space over the free parameters (any of alpha_prefactor, "
      "alpha_exponent, d_1, d_f): dict of params (YieldParams), values, std_errors, covariance, ssr, dof, converged.");
  m.def(
      "yield_at",
      [](const YP& y, double phi) {
        const auto p = th::yield_at(y, phi);
        py::dict d;
        d["phi"] = p.phi;
        d["strain"] = p.strain;
        d["stress"] = p.stress;
        d["exponent"] = p.exponent;
        d["by_rolling"] = p.by_rolling;
        return d;
      },
      py::arg("y"), py::arg("phi"), "Everything Eq. (21) says at one phi.");
}

}  // namespace gelmech_py
