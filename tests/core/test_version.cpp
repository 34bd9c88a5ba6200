// core: the header's version string matches project(VERSION) in CMakeLists.txt.
#include <doctest/doctest.h>

#include <string>

#include "gelmech/core.hpp"

TEST_CASE("core::version: header matches the CMake project version") {
  CHECK(std::string(gelmech::version_string) == GELMECH_PROJECT_VERSION);
  CHECK(std::to_string(gelmech::version_major) + "." + std::to_string(gelmech::version_minor) + "." +
            std::to_string(gelmech::version_patch) ==
        GELMECH_PROJECT_VERSION);
}
