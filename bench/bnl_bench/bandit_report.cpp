#include "bench/bnl_bench/bandit_report.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace swarm::bench {

MeanStd Summarise(const std::vector<double>& values) {
  MeanStd s;
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  if (values.size() < 2) return s;
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / static_cast<double>(values.size() - 1));
  return s;
}

nlohmann::json MakeSummary(const std::vector<BanditRun>& runs, const char* algo, int steps,
                           const nlohmann::json& settings) {
  std::vector<double> pseudo, realised, wall;
  nlohmann::json per_seed = nlohmann::json::array();
  int collapsed = 0;
  for (const BanditRun& r : runs) {
    pseudo.push_back(r.cumulative_pseudo_regret.back());
    realised.push_back(r.cumulative_realised_regret.back());
    wall.push_back(r.wall_seconds);
    collapsed += r.collapsed ? 1 : 0;
    per_seed.push_back({{"seed", r.seed},
                        {"final_pseudo_regret", pseudo.back()},
                        {"final_realised_regret", realised.back()},
                        {"wall_seconds", r.wall_seconds},
                        {"eat_rate_last_quarter", r.eat_rate_last_quarter},
                        {"dead_units", r.diagnostics.dead_units},
                        {"feature_units", r.diagnostics.feature_units},
                        {"nonfinite_steps", r.diagnostics.nonfinite_steps},
                        {"collapsed", r.collapsed}});
  }
  const MeanStd p = Summarise(pseudo);
  const MeanStd q = Summarise(realised);
  const MeanStd w = Summarise(wall);
  return {{"algo", algo},
          {"env", "mushroom"},
          {"steps", steps},
          {"seeds", runs.size()},
          {"final_mean", p.mean},
          {"final_std", p.std},
          {"final_realised_mean", q.mean},
          {"final_realised_std", q.std},
          {"wall_seconds_mean", w.mean},
          {"wall_seconds_std", w.std},
          {"collapsed_runs", collapsed},
          {"collapse_rule",
           "eat rate in the last quarter < 0.1, or more than half the feature units dead on all "
           "stored contexts"},
          {"std_kind", "sample standard deviation over seeds (n - 1)"},
          {"config", settings},
          {"per_seed", per_seed}};
}

void WriteRegretCsv(const std::vector<BanditRun>& runs, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "step,mean,std,realised_mean,realised_std\n";
  out.precision(10);
  const std::size_t steps = runs.front().cumulative_pseudo_regret.size();
  std::vector<double> p(runs.size()), q(runs.size());
  for (std::size_t t = 0; t < steps; ++t) {
    for (std::size_t k = 0; k < runs.size(); ++k) {
      p[k] = runs[k].cumulative_pseudo_regret[t];
      q[k] = runs[k].cumulative_realised_regret[t];
    }
    const MeanStd a = Summarise(p);
    const MeanStd b = Summarise(q);
    out << t + 1 << ',' << a.mean << ',' << a.std << ',' << b.mean << ',' << b.std << '\n';
  }
  if (!out) throw std::runtime_error("error while writing " + path.string());
}

void WriteRegretPerSeedCsv(const std::vector<BanditRun>& runs, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "step";
  for (const BanditRun& r : runs) out << ",seed_" << r.seed << ",realised_seed_" << r.seed;
  out << '\n';
  out.precision(10);
  const std::size_t steps = runs.front().cumulative_pseudo_regret.size();
  for (std::size_t t = 0; t < steps; ++t) {
    out << t + 1;
    for (const BanditRun& r : runs) {
      out << ',' << r.cumulative_pseudo_regret[t] << ',' << r.cumulative_realised_regret[t];
    }
    out << '\n';
  }
  if (!out) throw std::runtime_error("error while writing " + path.string());
}

void WriteJson(const nlohmann::json& json, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << json.dump(2) << '\n';
  if (!out) throw std::runtime_error("error while writing " + path.string());
}

}  // namespace swarm::bench
