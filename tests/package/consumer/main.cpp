// Downstream use of gelmech by #include: the umbrella header compiles and a checked setter throws.
#include <gelmech/gelmech.hpp>

#include <cstdio>

int main() {
  try {
    gelmech::require_positive("consumer", "k_n", -1.0);
  } catch (const gelmech::invalid_argument& e) {
    std::printf("gelmech %s: %s\n", gelmech::version_string, e.what());
    return 0;
  }
  return 1;
}
