#pragma once
/// One problem found by a Validate() function: the field path (YAML key names, e.g.
/// "scenario.formations[0].robots[2].radius_m") and what is wrong with it.

#include <string>
#include <vector>

namespace swarm::core::config {

struct ConfigIssue {
  std::string field;    ///< dotted path with [index] for list elements
  std::string message;  ///< e.g. "must be > 0"
};

/// "FIELD: MESSAGE".
inline std::string ToString(const ConfigIssue& issue) { return issue.field + ": " + issue.message; }

using ConfigIssues = std::vector<ConfigIssue>;

}  // namespace swarm::core::config
