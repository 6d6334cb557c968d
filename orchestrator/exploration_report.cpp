#include "orchestrator/exploration_report.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/learning/exploration_log.hpp"
#include "idl/files/file_write.hpp"
#include "orchestrator/report.hpp"
#include "world_sim/csv_rows.hpp"
#include "world_sim/run_recorder.hpp"

namespace swarm::orchestrator {
namespace {

namespace fs = std::filesystem;
namespace learning = core::learning;

// An empty cell is NaN (decisions.csv leaves what the rule does not compute empty).
double Cell(const std::string& text, const fs::path& path, int line) {
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size()) return v;
  } catch (const std::exception&) {
  }
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": '" + text +
                           "' is not a number");
}

void WriteRow(std::ostringstream& out, int from, int to, std::int64_t decisions,
              const learning::ExplorationInterval& e) {
  out << from << "," << to << "," << decisions << "," << e.non_greedy_share;
  for (const learning::Percentiles* p : {&e.zeta2, &e.rho2, &e.noise_variance, &e.ratio}) {
    for (double v : p->p) out << "," << v;
  }
  out << "\n";
}

}  // namespace

bool WriteExplorationReport(const fs::path& exe_dir, const fs::path& run_dir,
                            int interval_episodes) {
  if (interval_episodes < 1) {
    throw std::invalid_argument("WriteExplorationReport: interval_episodes must be >= 1");
  }
  const fs::path decisions = run_dir / "decisions.csv";
  if (!fs::exists(decisions)) return false;
  const fs::path path = run_dir / "exploration.csv";
  std::ostringstream out;
  out.precision(6);
  out << "episode_from,episode_to,decisions,non_greedy_share";
  for (const char* q : {"zeta2", "rho2", "noise_variance", "ratio"}) {
    out << "," << q << "_p10," << q << "_p50," << q << "_p90";
  }
  out << "\n";
  learning::ExplorationLog log;
  int from = -1;
  int last = -1;
  std::int64_t count = 0;
  world_sim::ForEachCsvRow(
      decisions, world_sim::kDecisionsHeader, [&](const std::vector<std::string>& c, int line) {
        if (c.size() != world_sim::kDecisionsFields) {
          throw std::runtime_error(decisions.string() + ":" + std::to_string(line) +
                                   ": expected " +
                                   std::to_string(world_sim::kDecisionsFields) + " fields");
        }
        const int episode = static_cast<int>(Cell(c[0], decisions, line));
        if (from < 0) from = episode - episode % interval_episodes;
        if (episode >= from + interval_episodes) {
          WriteRow(out, from, last, count, log.Close(last));
          from = episode - episode % interval_episodes;
          count = 0;
        }
        last = episode;
        if (c[5].empty()) return true;  // no learned decision (no model yet, an arrived robot)
        const double zeta = Cell(c[4], decisions, line);
        log.Decision({c[5] == "1", zeta * zeta, Cell(c[6], decisions, line),
                      Cell(c[7], decisions, line), Cell(c[8], decisions, line)});
        ++count;
        return true;
      });
  if (from >= 0) WriteRow(out, from, last, count, log.Close(last));
  runfiles::WriteFileAtomically(path, out.str());
  RunPlotScript(exe_dir, run_dir, "plot_exploration.py", {path.string()});
  return true;
}

}  // namespace swarm::orchestrator
