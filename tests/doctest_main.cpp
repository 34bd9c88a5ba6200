// The one doctest main shared by every gelmech test executable.
//
// ctest runs test cases in parallel processes. OpenMP threads that spin at barriers (libgomp's default) slow
// each other down 10-50x when two such processes share two cores, so unless the caller chose otherwise each
// test process runs with one thread and passive waiting (the thread-count test asks for two threads itself).
// libgomp reads these variables when it is loaded, so they are set and the process re-executes itself once.
// (ctest's ENVIRONMENT property cannot be passed through doctest_discover_tests, which splits the list.)
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>

#if defined(__linux__)
#include <unistd.h>
#endif

int main(int argc, char** argv) {
#if defined(__linux__)
  if (std::getenv("OMP_WAIT_POLICY") == nullptr) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    if (std::getenv("OMP_NUM_THREADS") == nullptr) setenv("OMP_NUM_THREADS", "1", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: then run as we are
  }
#endif
  doctest::Context context(argc, argv);
  return context.run();
}
