#pragma once

#include <string>

#include "tp/config/pipeline_config.hpp"

namespace tp::bench {

// Every setting of a loaded pipeline config that decides a run, one `key=value` line each,
// doubles printed exactly; file positions, the config's own path and plugin directories (which
// differ between machines) are left out, so that shards run elsewhere hash the same.
std::string canonicalText(const PipelineConfig& config);
std::string canonicalText(const ParamValues& values, const std::string& prefix);

// 64-bit FNV-1a as 16 hex digits: an identity for configs, not a cryptographic digest.
std::string fnv1aHex(const std::string& text);

}  // namespace tp::bench
