// Compiler attributes used across gelmech.
#pragma once

#if defined(__has_cpp_attribute)
#if __has_cpp_attribute(no_unique_address)
#define GELMECH_NO_UNIQUE_ADDRESS [[no_unique_address]]
#endif
#endif
#ifndef GELMECH_NO_UNIQUE_ADDRESS
#define GELMECH_NO_UNIQUE_ADDRESS
#endif

// Forces inlining into the kernel's hot loops: GCC otherwise keeps e.g. the tangential contact piece (and with it
// the composed law) or the thermostat update as calls, and passes their operands through memory.
#if defined(__GNUC__) || defined(__clang__)
#define GELMECH_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define GELMECH_ALWAYS_INLINE inline
#endif
