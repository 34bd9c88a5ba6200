// gelmech's version, kept in step with project(VERSION) in CMakeLists.txt (a test checks it).
#pragma once

#define GELMECH_VERSION_MAJOR 0
#define GELMECH_VERSION_MINOR 1
#define GELMECH_VERSION_PATCH 0

namespace gelmech {
inline constexpr int version_major = GELMECH_VERSION_MAJOR;
inline constexpr int version_minor = GELMECH_VERSION_MINOR;
inline constexpr int version_patch = GELMECH_VERSION_PATCH;
inline constexpr const char* version_string = "0.1.0";
}  // namespace gelmech
