// gelmech protocol module: the seed's consolidation experiment. The scene description (JSON, overrides), the
// initial configuration, the protocol driver (flocculation, free-wall relaxation, stepwise compression with
// decompression probes), checkpoints, the evaluation through gelmech::analysis and the results folder.
// Needs gelmech::protocol (gelmech::dem + nlohmann_json + xxHash).
#pragma once

#include "gelmech/protocol/build.hpp"
#include "gelmech/protocol/checkpoint.hpp"
#include "gelmech/protocol/columns.hpp"
#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/evaluate.hpp"
#include "gelmech/protocol/experiment.hpp"
#include "gelmech/protocol/integrity.hpp"
#include "gelmech/protocol/measurement_json.hpp"
#include "gelmech/protocol/report.hpp"
#include "gelmech/protocol/run_output.hpp"
#include "gelmech/protocol/scene.hpp"
#include "gelmech/protocol/trajectory.hpp"
