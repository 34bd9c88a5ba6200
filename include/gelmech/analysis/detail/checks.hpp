// Internals of gelmech::analysis: its argument checks are gelmech::numerics' (numerics/detail/checks.hpp).
// Not for users: names here may change without notice.
#pragma once

#include "gelmech/numerics/detail/checks.hpp"

namespace gelmech::analysis::detail {
using namespace ::gelmech::numerics::detail;  // NOLINT(google-build-using-namespace): one set of checks
}  // namespace gelmech::analysis::detail
