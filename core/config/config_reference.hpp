#pragma once
/// The run config reference (docs/config.md), generated from the schema (core/config/
/// run_schema.hpp): one Markdown table per section with every key's type, unit, range, default
/// and meaning. `swarm config-reference` prints it; a test fails when docs/config.md differs.

#include <string>

namespace swarm::core::config {

/// The whole reference as Markdown text (ends with a newline).
std::string ConfigReferenceMarkdown();

}  // namespace swarm::core::config
