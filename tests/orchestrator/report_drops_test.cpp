// learner_stats.json keeps the dropped samples by reason, and metrics.json shows them beside
// the total for the learner and for the DDS run (docs/run_folder.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "learner/learner_report.hpp"
#include "orchestrator/report.hpp"

namespace swarm::orchestrator {
namespace {

using runfiles::DropReason;

TEST(ReportTest, DropsByReasonRoundTripIntoMetricsJson) {
  learner::LearnerReport r;
  r.dropped_by_reason[DropReason::kShape] = 2;
  r.dropped_by_reason[DropReason::kRange] = 2;
  r.dropped_by_reason[DropReason::kForeign] = 1;
  r.dropped_samples = r.dropped_by_reason.Total();
  r.run_id = 77;
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("bnl_learner_report_" + std::to_string(::getpid()) + ".json");
  learner::WriteLearnerReport(r, path);
  const learner::LearnerReport back = learner::ReadLearnerReport(path, 77);
  std::filesystem::remove(path);
  EXPECT_EQ(back.dropped_samples, 5u);
  EXPECT_EQ(back.dropped_by_reason, r.dropped_by_reason);

  RunReport report;
  report.learner = back;
  report.dds = DdsFigures{};
  report.dds->dropped_by_reason[DropReason::kNotPositiveDefinite] = 8;
  report.dds->dropped_samples = 8;
  const nlohmann::json m = MetricsJson(report);
  EXPECT_EQ(m["learner"]["dropped_samples"], 5);
  EXPECT_EQ(m["learner"]["dropped_by_reason"]["shape"], 2);
  EXPECT_EQ(m["learner"]["dropped_by_reason"]["prior"], 0);
  EXPECT_EQ(m["dds"]["dropped_by_reason"]["not_positive_definite"], 8);
}

}  // namespace
}  // namespace swarm::orchestrator
