#pragma once
/// Where a run's results come from: the "provenance" object of metrics.json
/// (docs/run_folder.md).

#include <cstdint>
#include <string>
#include <string_view>

#include "core/config/run_config.hpp"

namespace swarm::orchestrator {

struct Provenance {
  std::string scenario;      ///< scenario.name
  std::string policy;        ///< run.policy after the overrides (eval: the checkpoint's)
  std::uint64_t seed{0};     ///< run.seed
  int episodes{0};           ///< run.episodes asked for (metrics.json "episodes": those finished)
  std::string transport;     ///< dds | inproc
  std::string version;       ///< CMake project version (cli/version.hpp)
  std::string git_describe;  ///< `git describe` at configure time; empty: none was captured
  /// FNV-1a 64-bit hash of the bytes of the run folder's config.yaml, 16 lower-case hex digits.
  std::string config_fnv1a64;
};

/// FNV-1a, 64 bit (offset basis 0xcbf29ce484222325, prime 0x100000001b3) of `bytes`, as 16
/// lower-case hex digits.
std::string Fnv1a64Hex(std::string_view bytes);

/// The provenance of a run of `config` (as resolved, overrides applied) whose config.yaml holds
/// `config_yaml`.
Provenance MakeProvenance(const core::config::RunConfig& config, const std::string& transport,
                          std::string_view config_yaml);

}  // namespace swarm::orchestrator
