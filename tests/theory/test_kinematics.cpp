// theory: affine kinematics of a contact point, Eq. (5)-(8). The Cartesian u_i = L e_ij n_j (Eigen matrix
// product) is decomposed independently into its normal and tangential parts and compared with delta, s, s_3.
#include <doctest/doctest.h>

#include <cmath>

#include "gelmech/theory/kinematics.hpp"
#include "support.hpp"

using namespace gelmech::theory;
using theory_test::message_of;

TEST_CASE_TEMPLATE("theory::kinematics: u = L e n splits into delta (Eq. 7) and s (Eq. 8)", T, float, double,
                   long double) {
  const T eps = std::numeric_limits<T>::epsilon();
  for (T lever : {T(0.5), T(7.25)}) {
    for (T e_o : {T(0), T(0.0125), T(0.3)}) {
      for (int i = 0; i <= 16; ++i) {
        const T theta = T(i) * detail::half_pi<T>() / T(16);
        for (T varphi : {T(0), T(1.1), T(4.0)}) {
          const vec3<T> n = contact_normal(theta, varphi);
          const vec3<T> u = affine_displacement_vector(e_o, theta, varphi, lever);
          const affine_displacement<T> d = affine_kinematics(e_o, theta, lever);
          const T un = u.dot(n);
          const vec3<T> ut = u - un * n;
          const vec3<T> e_theta(std::cos(varphi) * std::cos(theta), std::sin(varphi) * std::cos(theta), -std::sin(theta));
          // |u| <= L e_o: each side is a handful of roundings of numbers of that size, so 8 eps L e_o bounds it.
          const T tol = T(8) * eps * lever * e_o;
          CHECK(std::abs(n.norm() - T(1)) <= T(4) * eps);
          CHECK(std::abs(-un - d.normal) <= tol);                // delta = -u.n (approach)
          CHECK(std::abs(ut.dot(e_theta) - d.tangential) <= tol);  // s along e_theta
          CHECK(std::abs(ut(2) - d.tangential_3) <= tol);          // s_3 (Eq. 19)
          CHECK(std::abs(ut.norm() - std::abs(d.tangential)) <= tol);
          CHECK(d.normal >= T(0));
        }
      }
    }
  }
}

TEST_CASE_TEMPLATE("theory::kinematics: the lever is a parameter (D/2 for particles, q for chains)", T, float, double,
                   long double) {
  const affine_displacement<T> p = affine_kinematics(T(0.02), T(0.7), T(0.5));
  const affine_displacement<T> c = affine_kinematics(T(0.02), T(0.7), T(20));
  // the same strain on a lever 40 times longer: each component scales by 40 (a few roundings either side: 4 ulps)
  CHECK(theory_test::ulps(c.normal, 40.0L * p.normal) <= 4);
  CHECK(theory_test::ulps(c.tangential, 40.0L * p.tangential) <= 4);
}

TEST_CASE("theory::kinematics: invalid input names function, parameter and value") {
  CHECK(message_of([] { affine_kinematics(-0.1, 0.3, 0.5); }) ==
        "gelmech::theory::affine_kinematics: e_o = -0.1 must be finite and >= 0");
  CHECK(message_of([] { affine_kinematics(0.1, 0.3, 0.0); }) ==
        "gelmech::theory::affine_kinematics: lever = 0 must be finite and > 0");
  CHECK(message_of([] { affine_kinematics(0.1, std::nan(""), 0.5); }).find("theta = nan must lie in [0, 1.57") !=
        std::string::npos);
  CHECK(message_of([] { affine_kinematics(0.1, 3.0, 0.5); }) ==
        "gelmech::theory::affine_kinematics: theta = 3 must lie in [0, 1.5707963267948968]");
  CHECK(message_of([] { affine_displacement_vector(0.1, 0.3, 0.2, -1.0); }) ==
        "gelmech::theory::affine_displacement_vector: lever = -1 must be finite and > 0");
}
