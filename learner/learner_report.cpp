#include "learner/learner_report.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "idl/files/file_write.hpp"

namespace swarm::learner {

void WriteLearnerReport(const LearnerReport& r, const std::filesystem::path& path) {
  const nlohmann::json j = {{"transitions", r.stats.transitions},
                            {"train_steps", r.stats.train_steps},
                            {"episodes_processed", r.stats.episodes_processed},
                            {"incomplete_episodes", r.stats.incomplete_episodes},
                            {"late_batches", r.stats.late_batches},
                            {"last_loss", r.stats.last_loss},
                            {"final_version", r.final_version},
                            {"models", r.models},
                            {"dropped_samples", r.dropped_samples},
                            {"dropped_by_reason", runfiles::DropCountsToJson(r.dropped_by_reason)},
                            {"checkpoints", r.checkpoints},
                            {"resumed", r.resumed},
                            {"resumed_at_episode", r.resumed_at_episode},
                            {"run_id", r.run_id}};
  runfiles::WriteFileAtomically(path, j.dump(2) + "\n");
}

LearnerReport ReadLearnerReport(const std::filesystem::path& path, std::uint64_t run_id) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    LearnerReport r;
    r.stats.transitions = j.at("transitions").get<std::int64_t>();
    r.stats.train_steps = j.at("train_steps").get<std::int64_t>();
    r.stats.episodes_processed = j.at("episodes_processed").get<std::int64_t>();
    r.stats.incomplete_episodes = j.at("incomplete_episodes").get<std::int64_t>();
    r.stats.late_batches = j.at("late_batches").get<std::int64_t>();
    r.stats.last_loss = j.at("last_loss").get<double>();
    r.final_version = j.at("final_version").get<std::uint32_t>();
    r.models = j.at("models").get<int>();
    r.dropped_samples = j.at("dropped_samples").get<std::uint64_t>();
    if (j.contains("dropped_by_reason")) {
      r.dropped_by_reason = runfiles::DropCountsFromJson(j.at("dropped_by_reason"));
    }
    r.checkpoints = j.at("checkpoints").get<std::uint64_t>();
    r.resumed = j.at("resumed").get<bool>();
    r.resumed_at_episode = j.at("resumed_at_episode").get<std::int64_t>();
    r.run_id = j.value("run_id", std::uint64_t{0});
    if (r.run_id != run_id) {
      throw std::runtime_error(path.string() + " is stale: written by run " +
                               std::to_string(r.run_id) + ", not by this run (" +
                               std::to_string(run_id) + ")");
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

}  // namespace swarm::learner
