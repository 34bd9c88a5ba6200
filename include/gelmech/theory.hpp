// gelmech theory: the closed-form micromechanics of the seed paper's THEORY section (Eq. 5-21) - affine contact
// kinematics, onset of sliding and rolling, Kantor-Webman chain scaling, the orientation-averaged stress (closed
// form and quadrature), the yield-stress law and its fits. See docs/theory.md for the equations as implemented.
#pragma once

#include "gelmech/theory/angular_integrals.hpp"
#include "gelmech/theory/chain_scaling.hpp"
#include "gelmech/theory/contact.hpp"
#include "gelmech/theory/critical_strain.hpp"
#include "gelmech/theory/kinematics.hpp"
#include "gelmech/theory/power_law_fit.hpp"
#include "gelmech/theory/quadrature.hpp"
#include "gelmech/theory/rolling.hpp"
#include "gelmech/theory/sliding_band.hpp"
#include "gelmech/theory/stress.hpp"
#include "gelmech/theory/yield_fit.hpp"
#include "gelmech/theory/yield_stress.hpp"

#if defined(GELMECH_HAVE_GSL)
#include "gelmech/theory/gsl_quadrature.hpp"
#endif
