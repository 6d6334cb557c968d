#pragma once
/// `swarm report A B C ...`: one table comparing finished run folders, a row per folder, made from
/// each metrics.json (docs/run_folder.md) only. The demo (tools/run_demo.sh) prints its results
/// with it. One list of columns serves every format:
///
///   column          text / md           csv and json key         unit
///   run             as given            run                      the folder as named
///   policy          name                policy                   provenance.policy
///   episodes        count               episodes                 finished episodes
///   success         "45.0%"             success_rate             fraction in [0, 1]
///   collision       "10.0%"             collision_rate           fraction
///   timeout         "45.0%"             timeout_rate             fraction
///   time to goal    "12.3s"             mean_time_to_goal_s      s, over successful episodes
///   formation err.  "0.123m"            mean_formation_error_m   m
///   min clearance   "0.456m"            min_separation_m         m (< 0: discs overlapped)
///
/// text: columns padded to their widest cell; md: a GitHub table; csv: a header row then the
/// numbers as metrics.json has them (shortest round-trip form), empty where json has null; json:
/// an array of objects, null where there is no value (no success: time to goal; one body: min
/// clearance). "-" stands for that in text and md.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarm::orchestrator {

enum class TableFormat { kText, kMarkdown, kCsv, kJson };

/// "text" | "md" | "csv" | "json", as --format names them.
inline constexpr const char* kTableFormatNames[] = {"text", "md", "csv", "json"};
std::optional<TableFormat> TableFormatFromName(std::string_view name);

/// One compared run: its label (the folder as the user named it) and its metrics.json object.
struct ComparedRun {
  std::string label;
  nlohmann::json metrics;
};

/// Reads each folder's metrics.json (ReadFinishedRunMetrics, run_summary.hpp). Throws
/// NotAFinishedRun naming the first folder that is not a finished run folder.
std::vector<ComparedRun> ReadComparedRuns(const std::vector<std::filesystem::path>& run_dirs);

/// The table of `runs` in `format`, ending in a newline. Throws nlohmann::json::exception when a
/// metrics object lacks a task metric (ReadComparedRuns has checked that already).
std::string FormatRunComparison(const std::vector<ComparedRun>& runs, TableFormat format);

}  // namespace swarm::orchestrator
