#include "bench/bnl_bench/exploration_csv.hpp"

#include <fstream>
#include <stdexcept>

namespace swarm::bench {

void WriteExplorationCsv(const std::vector<SeedExploration>& runs,
                         const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "seed,step,distinct_states_per_episode,non_greedy_share";
  for (const char* q : {"zeta2", "rho2", "noise_variance", "ratio"}) {
    out << "," << q << "_p10," << q << "_p50," << q << "_p90";
  }
  out << "\n";
  out.precision(6);
  for (const SeedExploration& r : runs) {
    for (const core::learning::ExplorationInterval& e : r.intervals) {
      out << r.seed << "," << e.step << "," << e.distinct_states_per_episode << ","
          << e.non_greedy_share;
      for (const core::learning::Percentiles* p : {&e.zeta2, &e.rho2, &e.noise_variance, &e.ratio}) {
        for (double v : p->p) out << "," << v;
      }
      out << "\n";
    }
  }
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace swarm::bench
