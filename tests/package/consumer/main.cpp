// Downstream use of gelmech by #include: the umbrella header compiles, a checked setter throws, and the
// critical strain of Table I (Eq. 15: 4 mu F0 (mubar + sqrt(mubar^2 + 1)) / (k_t D) = 0.01618...) is computed.
#include <gelmech/gelmech.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const double e_c = gelmech::theory::critical_strain(gelmech::theory::particle_contact(1.0, 1.0, 0.5, 0.005, 1.0));
  if (std::abs(e_c - 0.01 * (0.5 + std::sqrt(1.25))) > 1e-15) return 2;
  try {
    gelmech::require_positive("consumer", "k_n", -1.0);
  } catch (const gelmech::invalid_argument& e) {
    std::printf("gelmech %s: e_c = %.12f; %s\n", gelmech::version_string, e_c, e.what());
    return 0;
  }
  return 1;
}
