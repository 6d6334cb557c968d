// The learner's episode assembly (sync), version numbering and checkpoint round trip.
#include "learner/learner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/formation/learning_setup.hpp"
#include "core/formation/observation.hpp"
#include "learner/checkpoint.hpp"
#include "learner/checkpoint_average.hpp"

namespace swarm::learner {
namespace {

namespace cf = core::formation;
namespace fs = std::filesystem;

core::config::RunConfig SmallRun() {
  core::config::RunConfig c;
  core::config::FormationConfig f;
  f.goal_m = {2.0, 0.0};
  for (double y : {-0.3, 0.3}) f.robots.push_back({{0.0, y}, 0.1});
  c.scenario.formations.push_back(f);
  c.run.policy = core::config::PolicyKind::kBnlIds;
  c.learning.hidden_sizes = {16, 16};
  c.learning.batch_size = 8;
  c.learning.learning_starts = 1;
  c.learning.replay_capacity = 500;
  c.learning.refit_samples = 200;
  c.learning.publish_every_episodes = 2;
  c.learning.observation_bodies = 1;
  return c;
}

int ObsDim(const core::config::RunConfig& c) {
  return cf::ObservationSize(cf::MakeObservationConfig(c.learning));
}

cf::ExperienceBatch Batch(const core::config::RunConfig& c, int robot, int episode, int sequence,
                          bool last, int transitions) {
  cf::ExperienceBatch b;
  b.robot_id = robot;
  b.episode = episode;
  b.sequence = sequence;
  b.last_of_episode = last;
  for (int i = 0; i < transitions; ++i) {
    core::learning::Transition t;
    t.obs = Eigen::VectorXf::Constant(ObsDim(c), 0.1f * static_cast<float>(i + robot));
    t.next_obs = Eigen::VectorXf::Constant(ObsDim(c), 0.1f * static_cast<float>(i + robot + 1));
    t.action = i % 15;
    t.reward = -0.01;
    b.transitions.push_back(t);
  }
  return b;
}

// The format version a checkpoint file was written in (the u32 after the 8-byte magic).
int FileFormat(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string bytes(12, '\0');
  in.read(bytes.data(), 12);
  return static_cast<int>(static_cast<unsigned char>(bytes[8]));
}

TEST(LearnerTest, ProcessesEpisodesInOrderOnlyWhenEveryRobotIsComplete) {
  const core::config::RunConfig c = SmallRun();
  Learner learner(c);
  bool published = false;
  // Episode 1 complete before episode 0: nothing may happen yet.
  learner.Receive(Batch(c, 0, 1, 0, true, 3));
  learner.Receive(Batch(c, 1, 1, 0, true, 3));
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 0);
  EXPECT_TRUE(learner.Stalled());
  // Episode 0: robot 1 sends two batches out of order, robot 0 one.
  learner.Receive(Batch(c, 1, 0, 1, true, 2));
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 0);
  learner.Receive(Batch(c, 0, 0, 0, true, 4));
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 0);  // robot 1's batch 0 missing
  learner.Receive(Batch(c, 1, 0, 0, false, 5));
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 2);  // episodes 0 and 1
  EXPECT_TRUE(published);  // publish_every_episodes = 2
  EXPECT_EQ(learner.NextEpisode(), 2);
  EXPECT_EQ(learner.Stats().transitions, 4 + 5 + 2 + 3 + 3);
  EXPECT_EQ(learner.Model(0).version, 1u);
  EXPECT_EQ(learner.RequiredVersion(2), 1u);
  EXPECT_EQ(learner.RequiredVersion(3), 1u);
  // A late batch of a processed episode is counted and dropped.
  learner.Receive(Batch(c, 0, 1, 1, true, 1));
  EXPECT_EQ(learner.Stats().late_batches, 1);
  EXPECT_THROW(learner.Receive(Batch(c, 7, 2, 0, true, 1)), std::invalid_argument);
}

// Receive checks a batch before it queues it (issue 21): the ReplayBuffer::Add that used to
// throw at the episode's processing, outside the code that drops and counts, is never reached
// with a bad transition, and the learner is unchanged by the refused batch.
TEST(LearnerTest, ReceiveRefusesABadBatchBeforeQueueingIt) {
  const core::config::RunConfig c = SmallRun();
  Learner learner(c);
  cf::ExperienceBatch short_obs = Batch(c, 0, 0, 0, true, 3);
  short_obs.transitions[1].obs = Eigen::VectorXf::Zero(3);
  EXPECT_THROW(learner.Receive(short_obs), std::invalid_argument);
  cf::ExperienceBatch bad_action = Batch(c, 0, 0, 0, true, 3);
  bad_action.transitions[2].action = 999;
  EXPECT_THROW(learner.Receive(bad_action), std::invalid_argument);
  EXPECT_THROW(learner.Receive(Batch(c, 7, 0, 0, true, 3)), std::invalid_argument);
  // The good batches of episode 0 still complete it, as if nothing else had come.
  bool published = false;
  learner.Receive(Batch(c, 0, 0, 0, true, 3));
  learner.Receive(Batch(c, 1, 0, 0, true, 3));
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 1);
  EXPECT_EQ(learner.Stats().transitions, 6);
  EXPECT_EQ(learner.Stats().incomplete_episodes, 0);
}

// The counterfactuals of vetoed actions (learning.veto_counterfactuals) reach the replay buffer
// as they were sent, one-step and terminal, after the robot's n-step transitions of the episode
// whatever the batches' grouping, and add no train steps (the robots took no step for them); a
// malformed one is refused like a transition.
TEST(LearnerTest, StoresCounterfactualsAsTheyAreWithoutTrainBudget) {
  core::config::RunConfig c = SmallRun();
  c.learning.n_step = 3;
  auto run = [&](int counterfactuals) {
    Learner learner(c);
    for (int robot = 0; robot < 2; ++robot) {
      cf::ExperienceBatch b = Batch(c, robot, 0, 0, true, 4);
      for (int k = 0; k < counterfactuals; ++k) {
        core::learning::Transition t;
        t.obs = Eigen::VectorXf::Constant(ObsDim(c), 7.0f + static_cast<float>(k));
        t.next_obs = t.obs;
        t.action = 3 + k;
        t.reward = -2.0;
        t.terminal = true;
        b.counterfactuals.push_back(t);
      }
      learner.Receive(b);
    }
    bool published = false;
    EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 1);
    return learner;
  };
  const Learner without = run(0);
  const Learner with = run(2);
  const core::learning::ReplayBuffer& replay = with.Learning(0).Replay();
  EXPECT_EQ(replay.TotalAdded(), without.Learning(0).Replay().TotalAdded() + 4);
  EXPECT_EQ(with.Stats().train_steps, without.Stats().train_steps);
  EXPECT_EQ(with.Stats().transitions, without.Stats().transitions);
  // Robot 1's batch was ingested last: its two counterfactuals are the newest entries.
  for (int age = 0; age < 2; ++age) {
    const int slot = replay.SlotOfAge(age);
    EXPECT_EQ(replay.Action(slot), 4 - age);
    EXPECT_EQ(replay.Obs(slot)[0], 8.0f - static_cast<float>(age));
    EXPECT_EQ(replay.Reward(slot), -2.0);
    EXPECT_TRUE(replay.Terminal(slot));
    EXPECT_EQ(replay.Steps(slot), 1);
  }
  // The same experience grouped into two batches per robot (as a DDS agent may send it, tick by
  // tick) stores the same replay: a counterfactual waits for its robot's episode to end.
  Learner regrouped(c);
  for (int robot = 0; robot < 2; ++robot) {
    cf::ExperienceBatch all = Batch(c, robot, 0, 0, true, 4);
    cf::ExperienceBatch first = all;
    cf::ExperienceBatch second = all;
    first.last_of_episode = false;
    first.transitions.resize(1);
    second.sequence = 1;
    second.transitions.erase(second.transitions.begin());
    for (int k = 0; k < 2; ++k) {
      core::learning::Transition t;
      t.obs = Eigen::VectorXf::Constant(ObsDim(c), 7.0f + static_cast<float>(k));
      t.next_obs = t.obs;
      t.action = 3 + k;
      t.reward = -2.0;
      t.terminal = true;
      (k == 0 ? first : second).counterfactuals.push_back(t);
    }
    regrouped.Receive(second);
    regrouped.Receive(first);
  }
  bool published = false;
  ASSERT_EQ(regrouped.ProcessCompleteEpisodes(&published), 1);
  const core::learning::ReplayBuffer& again = regrouped.Learning(0).Replay();
  ASSERT_EQ(again.TotalAdded(), replay.TotalAdded());
  for (int age = 0; age < replay.Size(); ++age) {
    const int a = replay.SlotOfAge(age);
    const int b = again.SlotOfAge(age);
    EXPECT_EQ(again.Obs(b), replay.Obs(a)) << "age " << age;
    EXPECT_EQ(again.Action(b), replay.Action(a)) << "age " << age;
    EXPECT_EQ(again.Reward(b), replay.Reward(a)) << "age " << age;
  }

  Learner learner(c);
  cf::ExperienceBatch bad = Batch(c, 0, 0, 0, true, 2);
  bad.counterfactuals.push_back(bad.transitions[0]);
  bad.counterfactuals[0].action = 999;
  EXPECT_THROW(learner.Receive(bad), std::invalid_argument);
}

TEST(LearnerTest, ARestartedAgentsStreamCompletesTheEpisode) {
  const core::config::RunConfig c = SmallRun();
  Learner learner(c);
  bool published = false;
  learner.Receive(Batch(c, 0, 0, 0, true, 3));
  learner.Receive(Batch(c, 1, 0, 0, false, 4));  // robot 1's agent crashes after batch 0
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 0);
  cf::ExperienceBatch restarted = Batch(c, 1, 0, 0, true, 2);  // its successor numbers from 0
  restarted.source = 4242;
  learner.Receive(restarted);
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 1);
  EXPECT_EQ(learner.Stats().transitions, 3 + 4 + 2);
  EXPECT_EQ(learner.Stats().incomplete_episodes, 0);
}

TEST(LearnerTest, ForcesAStalledEpisodeAndSkipsLostOnes) {
  const core::config::RunConfig c = SmallRun();
  Learner learner(c);
  bool published = false;
  learner.Receive(Batch(c, 0, 0, 0, true, 3));  // robot 1 never completes episode 0
  learner.Receive(Batch(c, 0, 1, 0, true, 3));
  learner.Receive(Batch(c, 1, 1, 0, true, 3));
  EXPECT_TRUE(learner.ForceOldestEpisode(&published));
  EXPECT_EQ(learner.Stats().incomplete_episodes, 1);
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 1);
  EXPECT_EQ(learner.NextEpisode(), 2);
  // A restarted learner that hears of episode 9 first treats 2..8 as lost, and the versions
  // still follow the episode numbers.
  learner.SkipTo(9, &published);
  EXPECT_EQ(learner.NextEpisode(), 9);
  EXPECT_EQ(learner.Model(0).version, learner.RequiredVersion(9));
}

TEST(LearnerTest, SameBatchesInAnyOrderGiveTheSameModels) {
  const core::config::RunConfig c = SmallRun();
  Learner a(c);
  Learner b(c);
  bool published = false;
  for (int e = 0; e < 4; ++e) {
    a.Receive(Batch(c, 0, e, 0, true, 6));
    a.Receive(Batch(c, 1, e, 0, true, 6));
  }
  for (int e = 3; e >= 0; --e) {
    b.Receive(Batch(c, 1, e, 0, true, 6));
    b.Receive(Batch(c, 0, e, 0, true, 6));
  }
  a.ProcessCompleteEpisodes(&published);
  b.ProcessCompleteEpisodes(&published);
  EXPECT_EQ(a.Model(0).version, 2u);
  EXPECT_EQ(a.Model(0).network.values, b.Model(0).network.values);
  EXPECT_EQ(a.Stats().train_steps, b.Stats().train_steps);
  EXPECT_GT(a.Stats().train_steps, 0);
}

TEST(LearnerTest, PerRobotSharingKeepsOneModelPerRobot) {
  core::config::RunConfig c = SmallRun();
  c.learning.sharing = core::config::ModelSharing::kPerRobot;
  Learner learner(c);
  EXPECT_EQ(learner.NumModels(), 2);
  EXPECT_EQ(learner.ModelOf(1), 1);
  bool published = false;
  learner.Receive(Batch(c, 0, 0, 0, true, 5));
  learner.Receive(Batch(c, 1, 0, 0, true, 2));
  learner.ProcessCompleteEpisodes(&published);
  EXPECT_EQ(learner.Learning(0).Replay().Size(), 5);
  EXPECT_EQ(learner.Learning(1).Replay().Size(), 2);
}

// A checkpoint holds everything: a learner restored from one continues exactly like the
// original.
TEST(LearnerTest, CheckpointRoundTripContinuesIdentically) {
  const core::config::RunConfig c = SmallRun();
  Learner original(c);
  bool published = false;
  for (int e = 0; e < 2; ++e) {
    original.Receive(Batch(c, 0, e, 0, true, 7));
    original.Receive(Batch(c, 1, e, 0, true, 7));
  }
  original.ProcessCompleteEpisodes(&published);
  const fs::path dir = fs::temp_directory_path() / "bnl_learner_ckpt_test";
  fs::remove_all(dir);
  WriteRunCheckpoints(dir, c, original);
  const TrainingCheckpoint t = ReadTrainingCheckpoint(TrainingCheckpointPath(dir));
  CheckResumable(t.header, c, TrainingCheckpointPath(dir));
  Learner restored(c);
  restored.Restore(t.models, t.progress);
  for (Learner* l : {&original, &restored}) {
    l->Receive(Batch(c, 0, 2, 0, true, 7));
    l->Receive(Batch(c, 1, 2, 0, true, 7));
    l->Receive(Batch(c, 0, 3, 0, true, 7));
    l->Receive(Batch(c, 1, 3, 0, true, 7));
    l->ProcessCompleteEpisodes(&published);
  }
  EXPECT_EQ(original.Model(0).network.values, restored.Model(0).network.values);
  EXPECT_EQ(original.Model(0).posteriors[3].phi_y, restored.Model(0).posteriors[3].phi_y);
  // The policy checkpoint holds the same models as the learner published.
  const PolicyCheckpoint p = ReadPolicyCheckpoint(PolicyCheckpointPath(dir));
  EXPECT_EQ(p.header.policy, "bnl-ids");
  ASSERT_EQ(p.models.size(), 1u);
  EXPECT_EQ(p.models[0].version, 1u);
  fs::remove_all(dir);
}

// A learner restarted inside an episode joins it: the robots' first batches went to its
// predecessor, so each robot's last batch completes the episode; the next one needs every batch.
TEST(LearnerTest, AnEpisodeJoinedInProgressCompletesWithEachRobotsLastBatch) {
  const core::config::RunConfig c = SmallRun();
  Learner learner(c);
  bool published = false;
  learner.JoinAt(3, /*in_progress=*/true, &published);
  EXPECT_EQ(learner.NextEpisode(), 3);  // episodes 0-2 are lost
  EXPECT_TRUE(published);
  EXPECT_EQ(learner.Model(0).version, 1u);  // published after episode 1 (every 2 episodes)
  learner.Receive(Batch(c, 0, 3, 2, true, 3));  // robot 0's batches 0 and 1 went elsewhere
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 0);
  learner.Receive(Batch(c, 1, 3, 1, true, 3));
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 1);
  EXPECT_EQ(learner.Stats().incomplete_episodes, 4);  // 0-2 empty, 3 with gaps
  // Episode 4 is played after the join: a gap there is a gap.
  learner.Receive(Batch(c, 0, 4, 1, true, 3));
  learner.Receive(Batch(c, 1, 4, 0, true, 3));
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 0);
  learner.Receive(Batch(c, 0, 4, 0, false, 3));
  EXPECT_EQ(learner.ProcessCompleteEpisodes(&published), 1);
  // Joined between two episodes, nothing is relaxed.
  Learner between(c);
  between.JoinAt(2, /*in_progress=*/false, &published);
  between.Receive(Batch(c, 0, 2, 1, true, 3));
  between.Receive(Batch(c, 1, 2, 0, true, 3));
  EXPECT_EQ(between.ProcessCompleteEpisodes(&published), 0);
}

// The n-step windows of each robot since the last publication (what its agent absorbed into the
// model it holds) are kept per robot, emptied by a publication, and a checkpoint carries them.
TEST(LearnerTest, TheAgentsUpdatesSinceThePublicationAreCheckpointed) {
  const core::config::RunConfig c = SmallRun();  // publishes every 2 episodes, n-step 3
  Learner learner(c);
  bool published = false;
  learner.Receive(Batch(c, 0, 0, 0, true, 5));
  learner.Receive(Batch(c, 1, 0, 0, true, 4));
  learner.ProcessCompleteEpisodes(&published);
  EXPECT_FALSE(published);
  const std::vector<ActorUpdates>& updates = learner.ActorUpdatesSincePublication();
  ASSERT_EQ(updates.size(), 2u);
  // One n-step window starts at every transition of an episode (flushed at its end).
  ASSERT_EQ(updates[0].transitions.size(), 5u);
  EXPECT_EQ(updates[1].transitions.size(), 4u);
  EXPECT_EQ(updates[0].transitions[0].steps, 3);
  EXPECT_EQ(updates[0].transitions[4].steps, 1);
  const fs::path dir = fs::temp_directory_path() / "bnl_learner_actors_test";
  fs::remove_all(dir);
  WriteRunCheckpoints(dir, c, learner);
  const TrainingCheckpoint t = ReadTrainingCheckpoint(TrainingCheckpointPath(dir));
  ASSERT_EQ(t.actors.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    ASSERT_EQ(t.actors[r].transitions.size(), updates[r].transitions.size());
    for (std::size_t i = 0; i < updates[r].transitions.size(); ++i) {
      const core::learning::Transition& a = t.actors[r].transitions[i];
      const core::learning::Transition& b = updates[r].transitions[i];
      EXPECT_EQ(a.obs, b.obs);
      EXPECT_EQ(a.next_obs, b.next_obs);
      EXPECT_EQ(a.action, b.action);
      EXPECT_EQ(a.reward, b.reward);
      EXPECT_EQ(a.terminal, b.terminal);
      EXPECT_EQ(a.steps, b.steps);
    }
  }
  Learner restored(c);
  restored.Restore(t.models, t.progress, t.actors);
  EXPECT_EQ(restored.ActorUpdatesSincePublication()[0].transitions.size(), 5u);
  EXPECT_THROW(restored.Restore(t.models, t.progress, {t.actors[0]}), std::invalid_argument);
  learner.Receive(Batch(c, 0, 1, 0, true, 2));
  learner.Receive(Batch(c, 1, 1, 0, true, 2));
  learner.ProcessCompleteEpisodes(&published);
  EXPECT_TRUE(published);
  EXPECT_TRUE(learner.ActorUpdatesSincePublication()[0].transitions.empty());
  fs::remove_all(dir);
}

TEST(CheckpointTest, RejectsCorruptTruncatedForeignAndMismatched) {
  const core::config::RunConfig c = SmallRun();
  Learner learner(c);
  const fs::path dir = fs::temp_directory_path() / "bnl_ckpt_reject_test";
  fs::remove_all(dir);
  WriteRunCheckpoints(dir, c, learner);
  const fs::path good = PolicyCheckpointPath(dir);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(dir / name, std::ios::binary) << content;
    return dir / name;
  };
  std::string flipped = bytes;
  flipped[bytes.size() - 10] ^= 0x01;
  EXPECT_THROW(ReadPolicyCheckpoint(write("flip", flipped)), CheckpointError);
  EXPECT_THROW(ReadPolicyCheckpoint(write("trunc", bytes.substr(0, bytes.size() - 1))),
               CheckpointError);
  EXPECT_THROW(ReadPolicyCheckpoint(write("short", bytes.substr(0, 12))), CheckpointError);
  EXPECT_THROW(ReadPolicyCheckpoint(write("foreign", std::string(100, 'x'))), CheckpointError);
  EXPECT_THROW(ReadPolicyCheckpoint(dir / "missing"), CheckpointError);
  std::string newer = bytes;
  newer[8] = 99;  // format version
  try {
    ReadPolicyCheckpoint(write("newer", newer));
    ADD_FAILURE() << "a newer format was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("format 99"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadTrainingCheckpoint(good), CheckpointError);  // a policy cannot resume
  // Mismatches with the run: policy kind, action set, observation, model count.
  const PolicyCheckpoint p = ReadPolicyCheckpoint(good);
  core::config::RunConfig other = c;
  other.run.policy = core::config::PolicyKind::kDqn;
  EXPECT_THROW(CheckCompatible(p.header, other, good), CheckpointError);
  other = c;
  other.scenario.actions.heading_deltas_rad[0] = -0.5;
  EXPECT_THROW(CheckCompatible(p.header, other, good), CheckpointError);
  other = c;
  other.learning.observation_bodies = 2;
  EXPECT_THROW(CheckCompatible(p.header, other, good), CheckpointError);
  other = c;
  other.learning.sharing = core::config::ModelSharing::kPerRobot;
  EXPECT_THROW(CheckCompatible(p.header, other, good), CheckpointError);
  EXPECT_NO_THROW(CheckCompatible(p.header, c, good));
  fs::remove_all(dir);
}

TEST(CheckpointTest, RecordsTheThreatGateAndEvaluationAdoptsIt) {
  const core::config::RunConfig plain = SmallRun();
  core::config::RunConfig gated = plain;
  gated.learning.threat_gate = {true, 2.0, 0.25, 1.0, true};
  const fs::path dir = fs::temp_directory_path() / "bnl_ckpt_gate_test";
  fs::remove_all(dir);
  // Without the gate: read back as no gate (every checkpoint is written in this build's format).
  WriteRunCheckpoints(dir / "plain", plain, Learner(plain));
  EXPECT_EQ(FileFormat(PolicyCheckpointPath(dir / "plain")), static_cast<int>(kCheckpointFormat));
  const PolicyCheckpoint p = ReadPolicyCheckpoint(PolicyCheckpointPath(dir / "plain"));
  EXPECT_FALSE(p.header.threat_gate.enabled);
  // With it: both checkpoints carry the gate.
  WriteRunCheckpoints(dir / "gated", gated, Learner(gated));
  EXPECT_EQ(FileFormat(PolicyCheckpointPath(dir / "gated")), static_cast<int>(kCheckpointFormat));
  const PolicyCheckpoint g = ReadPolicyCheckpoint(PolicyCheckpointPath(dir / "gated"));
  EXPECT_TRUE(g.header.threat_gate == gated.learning.threat_gate);
  EXPECT_TRUE(ReadTrainingCheckpoint(TrainingCheckpointPath(dir / "gated")).header.threat_gate ==
              gated.learning.threat_gate);
  // Evaluation: a config without a gate takes the checkpoint's (on or off).
  core::config::RunConfig eval = plain;
  AdoptTrainedFilters(g.header, &eval, "g");
  EXPECT_TRUE(eval.learning.threat_gate == gated.learning.threat_gate);
  eval = plain;
  AdoptTrainedFilters(p.header, &eval, "p");
  EXPECT_FALSE(eval.learning.threat_gate.enabled);
  // A gate the config asks for is kept on an ungated checkpoint, refused against another gate.
  eval = gated;
  AdoptTrainedFilters(p.header, &eval, "p");
  EXPECT_TRUE(eval.learning.threat_gate == gated.learning.threat_gate);
  eval.learning.threat_gate.margin_m = 0.3;
  EXPECT_THROW(AdoptTrainedFilters(g.header, &eval, "g"), CheckpointError);
  fs::remove_all(dir);
}

TEST(CheckpointTest, RecordsTheSafetyShieldAndEvaluationAdoptsIt) {
  const core::config::RunConfig plain = SmallRun();
  core::config::RunConfig shielded = plain;
  shielded.learning.safety_shield = {true, 1.25, 0.07};
  core::config::RunConfig both = shielded;
  both.learning.threat_gate = {true, 2.0, 0.25, 1.0, true};
  const fs::path dir = fs::temp_directory_path() / "bnl_ckpt_shield_test";
  fs::remove_all(dir);
  // The shield alone, and with the gate: both kinds read back with what was written.
  for (const core::config::RunConfig* c : {&shielded, &both}) {
    const fs::path run = dir / (c == &both ? "both" : "shielded");
    WriteRunCheckpoints(run, *c, Learner(*c));
    EXPECT_EQ(FileFormat(PolicyCheckpointPath(run)), static_cast<int>(kCheckpointFormat));
    for (const CheckpointHeader& h : {ReadPolicyCheckpoint(PolicyCheckpointPath(run)).header,
                                      ReadTrainingCheckpoint(TrainingCheckpointPath(run)).header}) {
      EXPECT_TRUE(h.safety_shield == c->learning.safety_shield);
      EXPECT_TRUE(h.threat_gate == c->learning.threat_gate);
    }
  }
  // Without it the header reads as no shield.
  WriteRunCheckpoints(dir / "plain", plain, Learner(plain));
  const PolicyCheckpoint p = ReadPolicyCheckpoint(PolicyCheckpointPath(dir / "plain"));
  EXPECT_FALSE(p.header.safety_shield.enabled);
  // Evaluation adopts the checkpoint's shield, keeps one the config asks for on an unshielded
  // checkpoint, and refuses a different one, naming both.
  const PolicyCheckpoint s = ReadPolicyCheckpoint(PolicyCheckpointPath(dir / "shielded"));
  core::config::RunConfig eval = plain;
  AdoptTrainedFilters(s.header, &eval, "s");
  EXPECT_TRUE(eval.learning.safety_shield == shielded.learning.safety_shield);
  eval = shielded;
  AdoptTrainedFilters(p.header, &eval, "p");
  EXPECT_TRUE(eval.learning.safety_shield == shielded.learning.safety_shield);
  eval.learning.safety_shield.horizon_s = 2.0;
  try {
    AdoptTrainedFilters(s.header, &eval, "s.ckpt");
    ADD_FAILURE() << "a different shield was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("horizon 1.25 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("learning.safety_shield gives"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

TEST(CheckpointAverageTest, AveragesTheWeightsAndRefitsThePosteriorsOnTheRunsReplay) {
  const core::config::RunConfig c = SmallRun();
  Learner learner(c);
  const fs::path dir = fs::temp_directory_path() / "bnl_ckpt_average_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Versions 1 and 2 are published after episodes 1 and 3; a copy of the policy checkpoint is
  // kept after each, as a run's checkpoints would be.
  std::vector<fs::path> files;
  bool published = false;
  for (int e = 0; e < 4; ++e) {
    learner.Receive(Batch(c, 0, e, 0, true, 7));
    learner.Receive(Batch(c, 1, e, 0, true, 7));
    learner.ProcessCompleteEpisodes(&published);
    if (e % 2 == 1) {
      WriteRunCheckpoints(dir / "run", c, learner);
      files.push_back(dir / ("part" + std::to_string(e) + ".ckpt"));
      fs::copy_file(PolicyCheckpointPath(dir / "run"), files.back());
    }
  }
  const TrainingCheckpoint run = ReadTrainingCheckpoint(TrainingCheckpointPath(dir / "run"));
  const std::vector<PolicyCheckpoint> parts = {ReadPolicyCheckpoint(files[0]),
                                               ReadPolicyCheckpoint(files[1])};
  ASSERT_EQ(parts[1].models[0].version, 2u);
  const PolicyCheckpoint mean = AverageCheckpoints(c, run, parts, files);
  EXPECT_TRUE(mean.header == run.header);
  ASSERT_EQ(mean.models.size(), 1u);
  const core::learning::QPolicySnapshot& m = mean.models[0];
  EXPECT_EQ(m.version, 3u);  // one after the run's last
  const std::vector<float>& a = parts[0].models[0].network.values;
  const std::vector<float>& b = parts[1].models[0].network.values;
  ASSERT_EQ(m.network.values.size(), a.size());
  for (std::size_t i : {std::size_t{0}, a.size() / 2, a.size() - 1}) {
    EXPECT_EQ(m.network.values[i], static_cast<float>((double{a[i]} + double{b[i]}) / 2.0));
  }
  // The posteriors are refit on the averaged network's features: not the last part's.
  EXPECT_NE(m.posteriors[3].phi_y, parts[1].models[0].posteriors[3].phi_y);
  // The average of the one checkpoint the run has just published is that checkpoint again: its
  // network, and the posteriors that publication refit on the same replay.
  const PolicyCheckpoint same = AverageCheckpoints(c, run, {parts[1]}, {files[1]});
  EXPECT_EQ(same.models[0].network.values, b);
  for (std::size_t k = 0; k < parts[1].models[0].posteriors.size(); ++k) {
    EXPECT_EQ(same.models[0].posteriors[k].phi_y, parts[1].models[0].posteriors[k].phi_y);
    EXPECT_EQ(same.models[0].posteriors[k].precision_cholesky,
              parts[1].models[0].posteriors[k].precision_cholesky);
  }
  // Refusals: nothing to average, a part of another run, a config the run does not fit.
  EXPECT_THROW(AverageCheckpoints(c, run, {}, {}), CheckpointError);
  PolicyCheckpoint foreign = parts[0];
  foreign.header.seed = 99;
  EXPECT_THROW(AverageCheckpoints(c, run, {foreign}, {"foreign.ckpt"}), CheckpointError);
  core::config::RunConfig other = c;
  other.learning.observation_bodies = 2;
  EXPECT_THROW(AverageCheckpoints(other, run, parts, files), CheckpointError);
  fs::remove_all(dir);
}

TEST(CheckpointTest, Crc32OfAKnownString) {
  const std::string s = "123456789";  // the standard CRC-32 check value
  EXPECT_EQ(Crc32(reinterpret_cast<const unsigned char*>(s.data()), s.size()), 0xCBF43926u);
}

}  // namespace
}  // namespace swarm::learner
