#pragma once
/// The inputs of `bnl-bench rollout`, parsed and checked at the boundary: the --state list and
/// the action file. Every problem is a UsageError (exit status 2) whose one-line message names
/// the option or the file and line.

#include <string>
#include <string_view>
#include <vector>

namespace swarm::bench {

/// "v1,v2,..." as finite doubles, exactly `fields.size()` of them (the env's state fields, named
/// in the message when the count is wrong). Throws UsageError.
std::vector<double> ParseStateList(std::string_view text, const std::vector<std::string>& fields,
                                   std::string_view env);

/// The action column of a CSV action file: a header line `index,action`, then one row
/// `k,action` per step with k = 0, 1, 2, ... (a final newline and CRLF line ends are fine, blank
/// lines are not). Returns the action fields as text, trimmed of spaces, in file order; row k
/// is line k + 2 of the file. Throws UsageError: unreadable, empty, bad header, no rows, a row
/// without exactly two fields or with the wrong index.
std::vector<std::string> ReadActionColumn(const std::string& path);

/// Action `text` of row `row` as an integer in [0, num_actions). Throws UsageError naming the
/// file and line.
int ParseDiscreteAction(std::string_view text, int num_actions, const std::string& path, int row);

/// Action `text` of row `row` as a finite double, inside the env's action box or not: as in
/// Gymnasium, the env clips it for the dynamics and its reward sees what the env's Step says
/// (core/envs/*.hpp: MountainCarContinuous charges the raw value, Pendulum the clipped torque).
/// Throws UsageError naming the file and line.
double ParseContinuousAction(std::string_view text, const std::string& path, int row);

}  // namespace swarm::bench
