// The progress view carries exactly the held robots: those the step held and those the world
// flags as not answering, each once, ascending.
#include "world_sim/progress_view.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace swarm::world_sim {
namespace {

core::formation::WorldSnapshot Robots(const std::vector<bool>& held) {
  core::formation::WorldSnapshot s;
  for (std::size_t i = 0; i < held.size(); ++i) {
    core::formation::RobotStatus r;
    r.id = static_cast<int>(i);
    r.held = held[i];
    s.robots.push_back(r);
  }
  return s;
}

TEST(ProgressView, CarriesTheRobotsTheStepHeldAndTheUnresponsiveOnesOnce) {
  const core::formation::WorldSnapshot s = Robots({false, true, false, true, false, false});
  std::vector<int> out{42};  // a reused buffer is cleared first
  ProgressViewRobots(s, {}, &out);
  EXPECT_EQ(out, (std::vector<int>{1, 3}));
  const std::vector<int> unresponsive{0, 3, 5};  // 3 is both
  ProgressViewRobots(s, unresponsive, &out);
  EXPECT_EQ(out, (std::vector<int>{0, 1, 3, 5}));
  ProgressViewRobots(Robots({false, false}), {}, &out);
  EXPECT_TRUE(out.empty());
  // An id the snapshot does not have is nobody's.
  const std::vector<int> outside{7};
  ProgressViewRobots(Robots({false, true}), outside, &out);
  EXPECT_EQ(out, (std::vector<int>{1}));
}

}  // namespace
}  // namespace swarm::world_sim
