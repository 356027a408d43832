#pragma once

#include "log_heatmap_figure.hpp"
#include "tp/config/pipeline_config.hpp"

namespace tp::cli {

// The paper's Fig. 2: the soil cost C_soil = min(1, z/R) of the config's vehicle over the Bekker
// moduli k_c and k_phi (log axes, n = 1), with the sinkage model of the config's soil_bekker term
// (bekker without one) and the soils of its table marked at their own n. Cells where z/R reaches
// the vehicle's sinkage_limit are hatched.
hosts::LogHeatMap soilSurface(const PipelineConfig& config);

}  // namespace tp::cli
