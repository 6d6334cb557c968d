#include "orchestrator/gate_calibration.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "idl/files/config_loader.hpp"
#include "world_sim/csv_rows.hpp"
#include "world_sim/run_recorder.hpp"

namespace swarm::orchestrator {

namespace fs = std::filesystem;

std::vector<double> ReadDecisionZetas(const fs::path& run_dir) {
  const fs::path path = run_dir / "decisions.csv";
  std::vector<double> zetas;
  world_sim::ForEachCsvRow(
      path, world_sim::kDecisionsHeader, [&](const std::vector<std::string>& c, int line) {
        const std::string where = path.string() + ":" + std::to_string(line);
        if (c.size() != world_sim::kDecisionsFields) {
          throw std::runtime_error(where + ": expected " +
                                   std::to_string(world_sim::kDecisionsFields) + " fields");
        }
        const std::string& cell = c[4];
        if (cell.empty()) return true;
        double zeta = 0.0;
        const char* end = cell.data() + cell.size();
        const std::from_chars_result r = std::from_chars(cell.data(), end, zeta);
        if (r.ec != std::errc() || r.ptr != end || !std::isfinite(zeta) || zeta < 0.0) {
          throw std::runtime_error(where + ": zeta '" + cell + "' is not a number >= 0");
        }
        zetas.push_back(zeta);
        return true;
      });
  return zetas;
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("Quantile: no values");
  if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("Quantile: q must be in [0, 1]");
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

learner::PolicyCheckpoint CalibrateGate(const learner::PolicyCheckpoint& checkpoint,
                                        const std::vector<fs::path>& runs, double q,
                                        core::config::EpistemicFallback fallback,
                                        std::size_t* decisions) {
  std::vector<double> zetas;
  for (const fs::path& run : runs) {
    const std::vector<double> z = ReadDecisionZetas(run);
    zetas.insert(zetas.end(), z.begin(), z.end());
  }
  if (zetas.empty()) {
    throw std::invalid_argument(
        "calibrate-gate: the runs hold no learned decision with a zeta (evaluations of a model "
        "with posteriors, BNL-IDS or BNL-TS, are needed)");
  }
  *decisions = zetas.size();
  learner::PolicyCheckpoint out = checkpoint;
  out.header.epistemic_gate = core::config::EpistemicGateConfig{
      .enabled = true, .zeta_threshold = Quantile(std::move(zetas), q), .fallback = fallback};
  return out;
}

core::config::SafetyShieldConfig ShieldOfRuns(const std::vector<fs::path>& runs) {
  if (runs.empty()) throw std::invalid_argument("calibrate-gate --shield: no runs");
  std::optional<core::config::SafetyShieldConfig> first;
  for (const fs::path& run : runs) {
    const core::config::SafetyShieldConfig shield =
        runfiles::LoadRunConfig(run / "config.yaml").learning.safety_shield;
    if (!shield.enabled) {
      throw std::invalid_argument("calibrate-gate --shield: " + run.string() +
                                  " was evaluated without the safety shield");
    }
    if (first && !(shield == *first)) {
      throw std::invalid_argument("calibrate-gate --shield: " + run.string() +
                                  " was evaluated with another safety shield than " +
                                  runs.front().string());
    }
    first = shield;
  }
  return *first;
}

learner::PolicyCheckpoint WithShield(const learner::PolicyCheckpoint& checkpoint,
                                     const core::config::SafetyShieldConfig& shield) {
  const core::config::SafetyShieldConfig& trained = checkpoint.header.safety_shield;
  if (trained.enabled && !(trained == shield)) {
    throw std::invalid_argument("calibrate-gate --shield: the checkpoint was trained with " +
                                learner::DescribeShield(trained) + "; the runs played with " +
                                learner::DescribeShield(shield));
  }
  learner::PolicyCheckpoint out = checkpoint;
  out.header.safety_shield = shield;
  return out;
}

}  // namespace swarm::orchestrator
