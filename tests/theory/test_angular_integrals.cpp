// theory: the angular integrals of Eq. (18) and (20) (corrected). References: mpmath quadrature (reference.txt)
// and Boost Gauss-Kronrod in long double over the whole range of angles; the seed's printed Eq. (20) is shown wrong.
#include <doctest/doctest.h>

#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <functional>
#include <random>

#include "gelmech/theory/angular_integrals.hpp"
#include "support.hpp"

using namespace gelmech::theory;
using theory_test::message_of;
using theory_test::parse;
using theory_test::parse_ref;
using theory_test::ulps;

namespace {
template <class T>
T angle_token(const std::string& s) {
  return s == "halfpi" ? detail::half_pi<T>() : parse<T>(s);
}

// The four closed forms, their integrands, and the integrands in the complement x = pi/2 - theta (for references
// near pi/2, where theta itself cannot resolve the distance to pi/2).
template <class T>
struct integral_kind {
  const char* name;
  T (*closed)(T, T);
  long double (*integrand)(long double);
  long double (*complement)(long double);
};
template <class T>
std::vector<integral_kind<T>> kinds() {
  using std::cos;
  using std::pow;
  using std::sin;
  return {{"sin3cos2", &int_sin3cos2<T>, [](long double t) { return pow(sin(t), 3) * pow(cos(t), 2); },
           [](long double x) { return pow(cos(x), 3) * pow(sin(x), 2); }},
          {"cos3sin2", &int_cos3sin2<T>, [](long double t) { return pow(cos(t), 3) * pow(sin(t), 2); },
           [](long double x) { return pow(sin(x), 3) * pow(cos(x), 2); }},
          {"sin2cos", &int_sin2cos<T>, [](long double t) { return pow(sin(t), 2) * cos(t); },
           [](long double x) { return pow(cos(x), 2) * sin(x); }},
          {"cos4sin", &int_cos4sin<T>, [](long double t) { return pow(cos(t), 4) * sin(t); },
           [](long double x) { return pow(sin(x), 4) * cos(x); }}};
}

/// pi/2 - theta in 50 digits, then rounded to long double (an independent complement).
long double complement_of(long double theta) {
  using mp50 = boost::multiprecision::cpp_bin_float_50;
  return static_cast<long double>(boost::math::constants::half_pi<mp50>() - mp50(theta));
}

// 30-point Gauss-Legendre in long double (Boost, non-adaptive): exact to rounding for these entire integrands on
// any sub-interval of [0, pi/2] (the rule's error term ~ (pi/4)^60 / 60! |f^(60)| is far below 1e-19), and
// relative even for tiny intervals. pi/2 as an upper limit stands for the true pi/2; its rounding in long double
// (2.5e-20) is invisible because every integrand vanishes at pi/2 at least linearly.
long double gl_reference(long double (*f)(long double), long double a, long double b) {
  if (!(b > a)) return 0;
  return boost::math::quadrature::gauss<long double, 30>::integrate(f, a, b);
}

/// int_a^b f for the kind k, with a, b in T's values (b = half_pi<T>() meaning pi/2): in theta near 0 and in the
/// complement near pi/2.
template <class T>
long double reference(const integral_kind<T>& k, T a, T b) {
  const bool b_right = (b == detail::half_pi<T>());
  if (a == b) return 0;
  if ((long double)a + (long double)b < 1.5707963267948966192L && !b_right) return gl_reference(k.integrand, a, b);
  const long double xa = complement_of(a), xb = b_right ? 0.0L : complement_of(b);
  return gl_reference(k.complement, xb, xa);
}
}  // namespace

// Bound: one-sided forms have <= 12 roundings of positive terms (1 - c = s^2/(1 + c) carries 3, its square 7, the
// Horner polynomial 6, the products 3) -> 16 ulps; the Gauss form adds the node construction -> 24 ulps. Interior
// intervals from two numbers a, b also carry sin((a+b)/2) sin((b-a)/2) (4 ulps) and, near pi/2, the complement.
constexpr long double integral_tol = 24;

TEST_CASE_TEMPLATE("theory::angular_integrals: closed forms against mpmath quadrature", T, float, double, long double) {
  long double worst = 0;
  for (const auto& r : theory_test::reference_rows<T>("integ")) {
    const T a = angle_token<T>(r.f[0]), b = angle_token<T>(r.f[1]);
    const auto ks = kinds<T>();
    for (std::size_t k = 0; k < ks.size(); ++k) {
      const long double err = ulps(ks[k].closed(a, b), parse_ref(r.f[2 + k]));
      CHECK_MESSAGE(err <= integral_tol, std::string(ks[k].name) << " over [" << double(a) << ", " << r.f[1] << "]: " << double(err) << " ulps");
      worst = std::max(worst, err);
    }
  }
  MESSAGE(theory_test::type_name<T>() << ": worst angular-integral error " << double(worst) << " ulps");
}

TEST_CASE_TEMPLATE("theory::angular_integrals: closed forms against quadrature over the whole range of angles", T,
                   float, double, long double) {
  // the reference's own rounding (30 nodes, a few ulps of long double) matters only for long double: +8 there
  const long double tol = integral_tol + (std::is_same_v<T, long double> ? 8 : 0);
  const T hp = detail::half_pi<T>();
  long double worst = 0;
  for (const auto& k : kinds<T>()) {
    for (int i = 0; i <= 64; ++i) {
      // theta from 0 to pi/2, denser (geometrically) near both ends: 1e-6 ... pi/4 ... pi/2 - 1e-6
      const T theta = i == 0 ? T(0) : i == 64 ? hp
                      : i < 32 ? T(std::pow(10.0L, -6.0L + 6.0L * (i - 1) / 31.0L) * 0.78539816339744830962L)
                               : hp - T(std::pow(10.0L, -6.0L + 6.0L * (63 - i) / 31.0L) * 0.78539816339744830962L);
      const long double e1 = ulps(k.closed(T(0), theta), reference(k, T(0), theta));
      const long double e2 = ulps(k.closed(theta, hp), reference(k, theta, hp));
      CHECK_MESSAGE(e1 <= tol, std::string(k.name) << " [0, " << double(theta) << "]: " << double(e1));
      CHECK_MESSAGE(e2 <= tol, std::string(k.name) << " [" << double(theta) << ", pi/2]: " << double(e2));
      worst = std::max({worst, e1, e2});
    }
    std::mt19937_64 rng(20);
    std::uniform_real_distribution<double> u(0, 1), w(-9, 0);
    for (int i = 0; i < 200; ++i) {  // interior intervals of every width down to 1e-9 rad
      const T a = T(u(rng) * double(hp) * 0.999);
      const T b = std::min(hp, T(a + T(std::pow(10.0, w(rng)))));
      if (!(b > a)) continue;
      const long double err = ulps(k.closed(a, b), reference(k, a, b));
      CHECK_MESSAGE(err <= tol + 8, std::string(k.name) << " [" << double(a) << ", " << double(b) << "]: " << double(err));  // +8: sin((b-a)/2) of the rounded difference
      worst = std::max(worst, err);
    }
  }
  MESSAGE(theory_test::type_name<T>() << ": worst error vs quadrature " << double(worst) << " ulps");
}

TEST_CASE_TEMPLATE("theory::angular_integrals: Eq. (18) and the full-range values", T, float, double, long double) {
  const T hp = detail::half_pi<T>();
  CHECK(ulps(int_cos4sin(T(0), hp), 0.2L) <= 1);                 // Eq. (18): 1/5
  CHECK(ulps(int_sin3cos2(T(0), hp), 2.0L / 15) <= 2);           // 2/15
  CHECK(ulps(int_cos3sin2(T(0), hp), 2.0L / 15) <= 2);
  CHECK(ulps(int_sin2cos(T(0), hp), 1.0L / 3) <= 1);
  CHECK(int_sin3cos2(T(0.4), T(0.4)) == T(0));
  // additivity over a split point (three independently evaluated pieces): 3 x 24 ulps of the total
  for (T c : {T(1e-7), T(0.3), T(1.2), hp - T(1e-6)})
    for (const auto& k : kinds<T>())
      CHECK(ulps(T(k.closed(T(0), c) + k.closed(c, hp)), (long double)k.closed(T(0), hp)) <= 72);
}

// The seed prints int_0^theta_r sin^3 cos^2 = 2/15 - (cos^3 - cos^5) and int_theta_r^pi/2 cos^3 sin^2 = cos^3 - cos^5.
// Both are wrong except at theta_r = pi/2 (and the first also fails at theta_r = 0, where it gives 2/15, not 0).
TEST_CASE("theory::angular_integrals: the printed Eq. (20) disagrees with quadrature, the corrected one agrees") {
  for (double th : {0.0, 0.3, 0.7, 1.1, 1.4}) {
    const double c = std::cos(th), s = std::sin(th);
    const long double q1 = reference(kinds<double>()[0], 0.0, th);
    const long double q2 = reference(kinds<double>()[1], th, detail::half_pi<double>());
    const double printed1 = 2.0 / 15 - (c * c * c - c * c * c * c * c);
    const double printed2 = c * c * c - c * c * c * c * c;
    CHECK(std::fabs(printed1 - double(q1)) > 1e-3);
    CHECK(std::fabs(printed2 - double(q2)) > 1e-3);
    const double corrected1 = 2.0 / 15 - c * c * c / 3 + c * c * c * c * c / 5;
    const double corrected2 = 2.0 / 15 - s * s * s / 3 + s * s * s * s * s / 5;
    CHECK(std::fabs(corrected1 - double(q1)) < 1e-15);
    CHECK(std::fabs(corrected2 - double(q2)) < 1e-15);
  }
}

TEST_CASE("theory::angular_integrals: invalid intervals are rejected") {
  CHECK(message_of([] { int_sin3cos2(0.5, 0.4); }) == "gelmech::theory::int_sin3cos2: b = 0.4 must lie in [0.5, 1.5707963267948966]");
  CHECK(message_of([] { int_cos3sin2(-0.1, 0.4); }) == "gelmech::theory::int_cos3sin2: a = -0.1 must lie in [0, 1.5707963267948966]");
  CHECK(message_of([] { int_sin2cos(0.1, 2.0); }).find("b = 2 must lie in") != std::string::npos);
  CHECK(message_of([] { int_cos4sin(std::nan(""), 1.0); }).find("a = nan") != std::string::npos);
}
