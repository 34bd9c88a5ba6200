// gelmech analysis: the measurements of the seed paper's consolidation experiment as pure functions - modulus,
// offset yield, residual strain and decompression yield, gelation onset (stress-strain curves; seed, SIMULATION
// PROCEDURE and RESULTS AND DISCUSSION, Mechanical Properties); contact-number distribution, correlation
// length by box counting, fractal dimension, clusters and their percolation (structure); load-bearing fraction;
// named power-law fits; per-contact energies of a DEM system. See docs/analysis.md for the definitions and the choices where the seed is silent.
#pragma once

#include "gelmech/analysis/clusters.hpp"
#include "gelmech/analysis/contact_energies.hpp"
#include "gelmech/analysis/contact_number_distribution.hpp"
#include "gelmech/analysis/correlation_length.hpp"
#include "gelmech/analysis/decompression_yield.hpp"
#include "gelmech/analysis/elastic_modulus.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/analysis/fractal_dimension.hpp"
#include "gelmech/analysis/gelation.hpp"
#include "gelmech/analysis/linear_fit.hpp"
#include "gelmech/analysis/load_bearing.hpp"
#include "gelmech/analysis/loading_curve.hpp"
#include "gelmech/analysis/offset_yield.hpp"
#include "gelmech/analysis/power_laws.hpp"
#include "gelmech/analysis/region.hpp"
#include "gelmech/analysis/residual_strain.hpp"
#include "gelmech/analysis/volume_profile.hpp"
