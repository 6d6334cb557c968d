#include "orchestrator/experiment_record.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "idl/files/config_loader.hpp"
#include "idl/files/file_write.hpp"

namespace swarm::orchestrator {

namespace fs = std::filesystem;

void WriteExperimentRecord(const fs::path& run_dir, const ExperimentRecord& record) {
  const nlohmann::ordered_json j = {{"config", record.config}, {"episodes", record.episodes}};
  runfiles::WriteFileAtomically(run_dir / kExperimentRecordName, j.dump(2) + "\n");
}

std::optional<ExperimentRecord> ReadExperimentRecord(const fs::path& run_dir) {
  const fs::path path = run_dir / kExperimentRecordName;
  if (!fs::exists(path)) return std::nullopt;
  std::ifstream in(path);
  if (!in) throw runfiles::ConfigError(path.string(), "", "cannot read the file");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    ExperimentRecord r{j.at("config").get<std::string>(), j.at("episodes").get<int>()};
    if (r.episodes <= 0) throw runfiles::ConfigError(path.string(), "episodes", "must be > 0");
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw runfiles::ConfigError(path.string(), "", std::string("malformed: ") + e.what());
  }
}

}  // namespace swarm::orchestrator
