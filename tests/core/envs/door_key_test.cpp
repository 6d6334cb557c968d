// MiniGrid DoorKey: hand-worked episodes on fixed layouts (rewards, blocked moves, key and door
// rules, truncation), the layout generator (deterministic, in MiniGrid's ranges, always solvable
// by breadth-first search) and the state / observation encodings.
#include "core/envs/door_key.hpp"

#include <gtest/gtest.h>

#include <array>
#include <deque>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace swarm::core::envs {
namespace {

// 5x5: wall at x = 2 with the door at (2, 1); key at (1, 3); the agent at (1, 2) facing down.
DoorKeyState FiveByFiveLayout() {
  DoorKeyState s;
  s.wall_x = 2;
  s.door_y = 1;
  s.door = DoorState::kLocked;
  s.key_x = 1;
  s.key_y = 3;
  s.agent_x = 1;
  s.agent_y = 2;
  s.agent_dir = 1;
  return s;
}

DoorKey At(const DoorKeyState& s, int size = 5) {
  DoorKey env(size);
  env.SetState(s);
  return env;
}

// The state without its step count (the search key).
std::array<int, 9> Key(const DoorKeyState& s) {
  return {s.wall_x,  s.door_y,  static_cast<int>(s.door), s.carrying ? 1 : 0, s.key_x,
          s.key_y,   s.agent_x, s.agent_y,                 s.agent_dir};
}

// Fewest steps from `start` to the goal (breadth-first over every action but drop, which never
// shortens a solution), or -1 if the goal cannot be reached.
int ShortestSolution(const DoorKeyState& start, int size) {
  std::map<std::array<int, 9>, int> depth;
  std::deque<DoorKeyState> queue{start};
  depth[Key(start)] = 0;
  DoorKey env(size);
  while (!queue.empty()) {
    const DoorKeyState s = queue.front();
    queue.pop_front();
    const int d = depth[Key(s)];
    for (int a : {kTurnLeft, kTurnRight, kForward, kPickup, kToggle}) {
      DoorKeyState from = s;
      from.step_count = 0;
      env.SetState(from);
      if (env.Step(a).terminated) return d + 1;
      const DoorKeyState next = env.State();
      if (depth.emplace(Key(next), d + 1).second) queue.push_back(next);
    }
  }
  return -1;
}

TEST(DoorKeyTest, TheOptimalEpisodeOnAFixedLayoutEarnsTheExactReward) {
  DoorKey env = At(FiveByFiveLayout());
  const std::vector<int> actions = {kPickup,  kTurnRight, kTurnRight, kForward,
                                    kTurnRight, kToggle,  kForward,   kForward,
                                    kTurnRight, kForward, kForward};
  for (std::size_t k = 0; k + 1 < actions.size(); ++k) {
    const EnvStep s = env.Step(actions[k]);
    ASSERT_EQ(s.reward, 0.0) << k;
    ASSERT_FALSE(s.terminated) << k;
    ASSERT_FALSE(s.truncated) << k;
  }
  EXPECT_TRUE(env.State().carrying);
  EXPECT_EQ(env.State().door, DoorState::kOpen);
  const EnvStep last = env.Step(actions.back());
  EXPECT_TRUE(last.terminated);
  EXPECT_FALSE(last.truncated);
  // 11 steps of max_steps = 10 * 5^2 = 250.
  EXPECT_EQ(last.reward, 1.0 - 0.9 * (11.0 / 250.0));
  EXPECT_DOUBLE_EQ(last.reward, 0.9604);
  EXPECT_EQ(env.State().agent_x, 3);
  EXPECT_EQ(env.State().agent_y, 3);
  // No shorter solution exists.
  EXPECT_EQ(ShortestSolution(FiveByFiveLayout(), 5), 11);
}

TEST(DoorKeyTest, TurnsWrapAndWallsBlockForwardMoves) {
  DoorKeyState s = FiveByFiveLayout();
  s.agent_dir = 2;  // facing the border at x = 0
  DoorKey env = At(s);
  EXPECT_EQ(env.Step(kForward).reward, 0.0);
  EXPECT_EQ(env.State().agent_x, 1);
  EXPECT_EQ(env.State().agent_y, 2);
  env.Step(kTurnRight);
  EXPECT_EQ(env.State().agent_dir, 3);
  env.Step(kTurnRight);
  EXPECT_EQ(env.State().agent_dir, 0);  // facing the splitting wall at (2, 2)
  env.Step(kForward);
  EXPECT_EQ(env.State().agent_x, 1);
  env.Step(kTurnLeft);
  EXPECT_EQ(env.State().agent_dir, 3);
  env.Step(kDone);
  EXPECT_EQ(env.State().agent_dir, 3);
  EXPECT_EQ(env.State().step_count, 6);
}

TEST(DoorKeyTest, TheLockedDoorNeedsTheKeyAndTheKeyIsPickedUpOnce) {
  DoorKeyState s = FiveByFiveLayout();
  s.agent_y = 1;
  s.agent_dir = 0;  // facing the locked door at (2, 1), key not carried
  DoorKey env = At(s);
  env.Step(kToggle);
  EXPECT_EQ(env.State().door, DoorState::kLocked);
  env.Step(kForward);
  EXPECT_EQ(env.State().agent_x, 1);
  env.Step(kPickup);  // the door cannot be picked up
  EXPECT_FALSE(env.State().carrying);

  s.agent_y = 2;
  s.agent_dir = 1;  // facing the key
  env.SetState(s);
  env.Step(kPickup);
  EXPECT_TRUE(env.State().carrying);
  EXPECT_EQ(env.State().key_x, -1);
  EXPECT_EQ(env.CellAt(1, 3), DoorKey::Cell::kEmpty);
  const DoorKeyState carried = env.State();
  env.Step(kPickup);  // nothing left to pick up
  DoorKeyState expected = carried;
  expected.step_count += 1;
  EXPECT_EQ(env.State(), expected);
  env.Step(kForward);  // the key's cell is empty now
  EXPECT_EQ(env.State().agent_y, 3);
}

TEST(DoorKeyTest, UnlockingKeepsTheKeyAndAnUnlockedDoorTogglesOpenAndClosed) {
  DoorKeyState s = FiveByFiveLayout();
  s.carrying = true;
  s.key_x = -1;
  s.key_y = -1;
  s.agent_y = 1;
  s.agent_dir = 0;
  DoorKey env = At(s);
  env.Step(kToggle);
  EXPECT_EQ(env.State().door, DoorState::kOpen);
  EXPECT_TRUE(env.State().carrying);
  env.Step(kToggle);
  EXPECT_EQ(env.State().door, DoorState::kClosed);
  env.Step(kForward);  // a closed door blocks
  EXPECT_EQ(env.State().agent_x, 1);
  env.Step(kToggle);
  EXPECT_EQ(env.State().door, DoorState::kOpen);
  env.Step(kForward);  // into the doorway
  EXPECT_EQ(env.State().agent_x, 2);
  EXPECT_EQ(env.State().agent_y, 1);
}

TEST(DoorKeyTest, TheKeyIsDroppedOnlyOnAnEmptyCell) {
  DoorKeyState s = FiveByFiveLayout();
  s.carrying = true;
  s.key_x = -1;
  s.key_y = -1;
  s.agent_dir = 0;  // facing the wall
  DoorKey env = At(s);
  env.Step(kDrop);
  EXPECT_TRUE(env.State().carrying);
  env.Step(kTurnRight);  // facing (1, 3), empty
  env.Step(kDrop);
  EXPECT_FALSE(env.State().carrying);
  EXPECT_EQ(env.CellAt(1, 3), DoorKey::Cell::kKey);
  env.Step(kDrop);  // nothing carried
  EXPECT_EQ(env.CellAt(1, 3), DoorKey::Cell::kKey);
  env.Step(kForward);  // the key blocks
  EXPECT_EQ(env.State().agent_y, 2);

  // Next to the goal with the key: the goal is not an empty cell.
  DoorKeyState g = s;
  g.door = DoorState::kOpen;
  g.agent_x = 3;
  g.agent_y = 2;
  g.agent_dir = 1;
  env.SetState(g);
  env.Step(kDrop);
  EXPECT_TRUE(env.State().carrying);
}

TEST(DoorKeyTest, TruncatesAtMaxStepsAndTheGoalRewardCountsTheStep) {
  DoorKeyState s = FiveByFiveLayout();
  s.step_count = 248;
  DoorKey env = At(s);
  EXPECT_FALSE(env.Step(kDone).truncated);
  EXPECT_TRUE(env.Step(kDone).truncated);

  DoorKeyState g = s;
  g.door = DoorState::kOpen;
  g.carrying = true;
  g.key_x = -1;
  g.key_y = -1;
  g.agent_x = 3;
  g.agent_y = 2;
  g.agent_dir = 1;
  g.step_count = 99;
  env.SetState(g);
  const EnvStep last = env.Step(kForward);
  EXPECT_TRUE(last.terminated);
  EXPECT_EQ(last.reward, 1.0 - 0.9 * (100.0 / 250.0));

  DoorKey big(8);
  g.step_count = 639;
  big.SetState(g);
  const EnvStep late = big.Step(kDone);
  EXPECT_TRUE(late.truncated);
  EXPECT_EQ(late.reward, 0.0);
  EXPECT_EQ(big.MaxSteps(), 640);
}

TEST(DoorKeyTest, LayoutsAreDeterministicPerSeedInMiniGridsRangesAndAlwaysSolvable) {
  for (int size : {5, 6, 8, 16}) {
    const int seeds = size == 16 ? 20 : 200;
    std::set<int> walls, doors, dirs;
    std::set<std::array<int, 9>> layouts;
    for (int seed = 0; seed < seeds; ++seed) {
      DoorKey env(size);
      math::Rng rng(static_cast<std::uint64_t>(seed));
      env.Reset(rng);
      const DoorKeyState s = env.State();
      DoorKey again(size);
      math::Rng rng2(static_cast<std::uint64_t>(seed));
      again.Reset(rng2);
      ASSERT_EQ(again.State(), s) << size << " " << seed;

      ASSERT_GE(s.wall_x, 2);
      ASSERT_LE(s.wall_x, size - 3);
      ASSERT_GE(s.door_y, 1);
      ASSERT_LE(s.door_y, size - 3);
      ASSERT_EQ(s.door, DoorState::kLocked);
      ASSERT_FALSE(s.carrying);
      ASSERT_LT(s.agent_x, s.wall_x);
      ASSERT_LT(s.key_x, s.wall_x);
      ASSERT_EQ(env.CellAt(s.agent_x, s.agent_y), DoorKey::Cell::kEmpty);
      ASSERT_FALSE(s.agent_x == s.key_x && s.agent_y == s.key_y);
      ASSERT_EQ(s.step_count, 0);
      DoorKey check(size);
      ASSERT_NO_THROW(check.SetState(s));  // a valid state

      const int shortest = ShortestSolution(s, size);
      ASSERT_GT(shortest, 0) << size << " " << seed;
      ASSERT_LT(shortest, env.MaxSteps());
      walls.insert(s.wall_x);
      doors.insert(s.door_y);
      dirs.insert(s.agent_dir);
      layouts.insert(Key(s));
    }
    if (size != 16) {
      EXPECT_EQ(static_cast<int>(walls.size()), size - 4) << size;  // every column drawn
      EXPECT_EQ(static_cast<int>(doors.size()), size - 3) << size;
      EXPECT_EQ(dirs.size(), 4u);
    }
    EXPECT_GE(layouts.size(), 20u) << size;
  }
}

TEST(DoorKeyTest, TheObservationEncodesThePoseTheKeyTheDoorAndTheGoal) {
  DoorKey env(8);
  DoorKeyState s;
  s.wall_x = 4;
  s.door_y = 2;
  s.key_x = 1;
  s.key_y = 5;
  s.agent_x = 2;
  s.agent_y = 3;
  s.agent_dir = 2;
  env.SetState(s);
  const float l = 7.0f;
  Eigen::VectorXf expected(15);
  expected << 2 / l, 3 / l, 0, 0, 1, 0, 0, 0, 1, -1 / l, 2 / l, 2 / l, -1 / l, 4 / l, 3 / l;
  EXPECT_EQ(env.Observation(), expected);
  s.carrying = true;
  s.key_x = -1;
  s.key_y = -1;
  s.door = DoorState::kOpen;
  env.SetState(s);
  const Eigen::VectorXf obs = env.Observation();
  EXPECT_EQ(obs(6), 1.0f);
  EXPECT_EQ(obs(7), 1.0f);
  EXPECT_EQ(obs(8), 0.0f);
  EXPECT_EQ(obs(9), 0.0f);
  EXPECT_EQ(obs(10), 0.0f);
}

TEST(DoorKeyTest, TheStateVectorRoundTripsAndBadStatesAreRejected) {
  DoorKey env(6);
  math::Rng rng(7);
  env.Reset(rng);
  env.Step(kTurnLeft);
  const Eigen::VectorXd v = env.StateVector();
  EXPECT_EQ(v(9), 1.0);  // step_count
  DoorKey copy(6);
  copy.SetStateVector(v);
  EXPECT_EQ(copy.State(), env.State());
  EXPECT_EQ(copy.Step(kForward).observation, env.Step(kForward).observation);

  const DoorKeyState good = FiveByFiveLayout();
  DoorKey five(5);
  const auto rejects = [&](auto edit) {
    DoorKeyState s = good;
    edit(s);
    EXPECT_THROW(five.SetState(s), std::invalid_argument);
  };
  rejects([](DoorKeyState& s) { s.wall_x = 3; });               // N-3 = 2
  rejects([](DoorKeyState& s) { s.door_y = 4; });               // the border
  rejects([](DoorKeyState& s) { s.agent_x = 2; });              // in the wall
  rejects([](DoorKeyState& s) {  // in the locked door
    s.agent_x = 2;
    s.agent_y = 1;
  });
  rejects([](DoorKeyState& s) { s.key_y = 2; });  // under the agent
  rejects([](DoorKeyState& s) {                   // on the goal
    s.key_x = 3;
    s.key_y = 3;
  });
  rejects([](DoorKeyState& s) { s.carrying = true; });          // carried and on the floor
  rejects([](DoorKeyState& s) { s.agent_dir = 4; });
  rejects([](DoorKeyState& s) { s.step_count = -1; });
  EXPECT_EQ(five.State(), DoorKeyState{});  // nothing half-set
  Eigen::VectorXd half = five.StateVector();
  half(6) = 1.5;
  EXPECT_THROW(five.SetStateVector(half), std::invalid_argument);
  EXPECT_THROW(five.SetStateVector(Eigen::VectorXd::Zero(4)), std::invalid_argument);
  EXPECT_THROW(five.Step(7), std::invalid_argument);
  EXPECT_THROW(five.Step(-1), std::invalid_argument);
  EXPECT_THROW(DoorKey(4), std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::envs
