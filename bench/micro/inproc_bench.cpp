// End-to-end benchmark of the in-process runner (orchestrator/inproc_runner.hpp): world, Eq. 13
// consensus agents, collisions and the recorder on configs/scenarios/scale_<N>.yaml, policy
// consensus, seed 1, 10 episodes per iteration (consensus ends each at its first collision).
// Argument 0: robots (16, 64, 256); argument 1: 1 = write the run folder's CSV files into a
// temporary folder, 0 = metrics only. Counter robot_steps_per_s: formation robots x ticks per
// second of the benchmark thread's CPU time (the machine is shared: wall time is noisier).

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "idl/files/config_loader.hpp"
#include "orchestrator/inproc_runner.hpp"

namespace swarm::orchestrator {
namespace {

constexpr int kEpisodes = 10;

core::config::RunConfig ScaleConfig(int robots) {
  const std::string file = std::string(BNL_SOURCE_DIR) + "/configs/scenarios/scale_" +
                           std::to_string(robots) + ".yaml";
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  // Read without Validate: RunInproc validates (without the DDS participant limit).
  core::config::RunConfig config = runfiles::ReadRunConfig(text.str(), file);
  config.run.policy = core::config::PolicyKind::kConsensus;
  config.run.episodes = kEpisodes;
  config.run.seed = 1;
  return config;
}

void BM_InprocRun(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  const bool write_files = state.range(1) != 0;
  const core::config::RunConfig config = ScaleConfig(robots);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("bnl-inproc-bench-" + std::to_string(::getpid()));
  std::optional<std::filesystem::path> out;
  if (write_files) out = dir;
  std::int64_t ticks = 0;
  std::int64_t episodes = 0;
  for (auto _ : state) {
    const InprocResult r = RunInproc(config, out);
    ticks += r.metrics.ticks;
    episodes += r.metrics.episodes;
  }
  std::filesystem::remove_all(dir);
  state.counters["robot_steps_per_s"] =
      benchmark::Counter(static_cast<double>(ticks) * robots, benchmark::Counter::kIsRate);
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  state.counters["ticks_per_episode"] =
      static_cast<double>(ticks) / static_cast<double>(std::max<std::int64_t>(episodes, 1));
}
BENCHMARK(BM_InprocRun)
    ->ArgsProduct({{16, 64, 256}, {0, 1}})
    ->ArgNames({"robots", "files"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace swarm::orchestrator
