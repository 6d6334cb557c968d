#include "learner/save_checkpoints.hpp"

#include <stdexcept>
#include <string>

#include "idl/files/file_write.hpp"
#include "learner/checkpoint.hpp"

namespace swarm::learner {

void SaveRunCheckpoints(const std::filesystem::path& run_dir, const core::config::RunConfig& config,
                        const Learner& learner) {
  try {
    WriteRunCheckpoints(run_dir, config, learner);
  } catch (const runfiles::WriteError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw runfiles::WriteError(std::string("checkpoint not written: ") + e.what());
  }
}

}  // namespace swarm::learner
