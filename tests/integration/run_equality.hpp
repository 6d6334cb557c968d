#pragma once
/// Test helper: what "a DDS run plays its in-process twin byte for byte" means, checked with
/// GoogleTest expectations on two run folders.

#include <string>

namespace swarm::integration {

/// episodes.csv and trajectories.csv exist in `a`, are not empty and equal `b`'s; decisions.csv
/// (only a learned policy's run has one) exists in both or neither and is equal. `what` names
/// the comparison in failure messages.
void ExpectSameResults(const std::string& a, const std::string& b, const std::string& what);

}  // namespace swarm::integration
