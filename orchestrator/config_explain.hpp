#pragma once
/// `swarm validate CONFIG --explain`: the resolved config with the defaulted fields marked, and a
/// one-line summary of what the config describes.

#include <string>

#include "core/config/run_config.hpp"

namespace swarm::orchestrator {

/// "3 robots in 1 formation (complete graph), 4 obstacles (opposite), 0 static boxes;
/// 20 episodes of policy consensus, seed 1".
std::string ConfigSummaryLine(const core::config::RunConfig& config);

/// The resolved `config` (read from the YAML text `source_yaml`) as YAML, "# default" after each
/// field the text leaves out, followed by "# summary: " and ConfigSummaryLine.
std::string ExplainConfig(const core::config::RunConfig& config, const std::string& source_yaml);

}  // namespace swarm::orchestrator
