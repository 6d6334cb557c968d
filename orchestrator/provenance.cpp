#include "orchestrator/provenance.hpp"

#include <cstdio>

#include "cli/version.hpp"

namespace swarm::orchestrator {

std::string Fnv1a64Hex(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

Provenance MakeProvenance(const core::config::RunConfig& config, const std::string& transport,
                          std::string_view config_yaml) {
  Provenance p;
  p.scenario = config.scenario.name;
  p.policy = std::string(core::config::PolicyKindName(config.run.policy));
  p.seed = config.run.seed;
  p.episodes = config.run.episodes;
  p.transport = transport;
  p.version = cli::kProjectVersion;
  p.git_describe = cli::kGitDescribe;
  p.config_fnv1a64 = Fnv1a64Hex(config_yaml);
  return p;
}

}  // namespace swarm::orchestrator
