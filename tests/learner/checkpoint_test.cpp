// Checkpoint files: old formats (the shipped model included) load bit for bit, a resume with an
// edited training setting is refused naming it, reader errors name the file and the field, and
// a failed write leaves the old checkpoint as it was.
#include "learner/checkpoint.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/learning/q_learner_state_fields.hpp"
#include "core/learning/q_policy_snapshot_fields.hpp"
#include "idl/files/config_loader.hpp"
#include "learner/checkpoint_codec.hpp"
#include "learner/learner_progress_fields.hpp"

namespace swarm::learner {
namespace {

namespace fs = std::filesystem;
using core::math::StateField;

const fs::path kData = fs::path(BNL_SOURCE_DIR) / "tests" / "learner" / "data";
const fs::path kShipped = fs::path(BNL_SOURCE_DIR) / "models" / "bnl_ids_formation.ckpt";
// The policy shipped before session 30, format 3 (tests/learner/data/README.md).
const fs::path kFormat3Policy = kData / "format3_policy.ckpt";

std::string ReadBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bnl_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The body of a checkpoint (what follows its header) as this build encodes it.
std::string Body(const PolicyCheckpoint& c) {
  ByteWriter w;
  w.StructList(c.models, StateField{"models"});
  return w.Bytes();
}

std::string Body(const TrainingCheckpoint& c) {
  ByteWriter w;
  w.StructList(c.models, StateField{"models"});
  w.Struct(c.progress, StateField{"progress"});
  return w.Bytes();
}

// What format 5 adds after the body of a training checkpoint: the agents' updates.
std::string Actors(const PolicyCheckpoint&) { return ""; }

std::string Actors(const TrainingCheckpoint& c) {
  ByteWriter w;
  w.StructList(c.actors, StateField{"actors"});
  return w.Bytes();
}

// The payload of a checkpoint file (after the 28-byte preamble).
std::string Payload(const fs::path& file) { return ReadBytes(file).substr(28); }

int FileFormat(const fs::path& file) {
  return static_cast<unsigned char>(ReadBytes(file)[8]);
}

// A format-1-3 checkpoint reads with the models its file holds, byte for byte (the file's body
// is exactly this build's encoding of them), and rewritten in this build's format they read back
// the same.
template <typename Checkpoint>
void ExpectLoadsBitForBit(const fs::path& file, const Checkpoint& c, const fs::path& dir) {
  EXPECT_TRUE(Payload(file).ends_with(Body(c))) << file;
  const fs::path rewritten = dir / file.filename();
  if constexpr (std::is_same_v<Checkpoint, PolicyCheckpoint>) {
    WritePolicyCheckpoint(rewritten, c);
    EXPECT_EQ(Body(ReadPolicyCheckpoint(rewritten)), Body(c));
  } else {
    WriteTrainingCheckpoint(rewritten, c);
    EXPECT_EQ(Body(ReadTrainingCheckpoint(rewritten)), Body(c));
  }
  EXPECT_EQ(FileFormat(rewritten), static_cast<int>(kCheckpointFormat));
  EXPECT_TRUE(Payload(rewritten).ends_with(Body(c) + Actors(c)));
}

// The shipped policy (models/README.md: the current format, 81 inputs, 20 actions x 51 atoms,
// trained without a shield; the shield at horizon 1 s and margin 0 m and the epistemic gate
// (the lookahead fallback) recorded by calibrate-gate) loads bit for bit, so it acts as it was
// measured.
TEST(CheckpointFormats, TheShippedPolicyLoadsBitForBit) {
  const fs::path dir = FreshDir("ckpt_shipped");
  ASSERT_EQ(FileFormat(kShipped), static_cast<int>(kCheckpointFormat));
  const PolicyCheckpoint p = ReadPolicyCheckpoint(kShipped);
  EXPECT_EQ(p.header.policy, "bnl-ids");
  EXPECT_EQ(p.header.obs_dim, 81);
  EXPECT_EQ(p.header.episodes, 6000);
  EXPECT_TRUE(p.header.safety_shield.enabled);
  EXPECT_EQ(p.header.safety_shield.horizon_s, 1.0);
  EXPECT_EQ(p.header.safety_shield.margin_m, 0.0);
  EXPECT_FALSE(p.header.threat_gate.enabled);
  ASSERT_TRUE(p.header.epistemic_gate.has_value());
  EXPECT_TRUE(p.header.epistemic_gate->enabled);
  EXPECT_EQ(p.header.epistemic_gate->fallback, core::config::EpistemicFallback::kLookahead);
  EXPECT_GT(p.header.epistemic_gate->zeta_threshold, 0.0);
  ASSERT_EQ(p.models.size(), 1u);
  EXPECT_EQ(p.models[0].version, 1201u);
  EXPECT_EQ(p.models[0].num_actions, 20);
  EXPECT_EQ(p.models[0].support.atoms, 51);
  EXPECT_EQ(p.models[0].support.v_min, -6.0);
  EXPECT_EQ(p.models[0].posteriors.size(), 20u);
  ExpectLoadsBitForBit(kShipped, p, dir);
  fs::remove_all(dir);
}

// The policy shipped before session 30 (format 3: the shield, no gate) still loads bit for bit.
TEST(CheckpointFormats, TheFormat3PolicyLoadsBitForBit) {
  const fs::path dir = FreshDir("ckpt_format3");
  ASSERT_EQ(FileFormat(kFormat3Policy), 3);
  const PolicyCheckpoint p = ReadPolicyCheckpoint(kFormat3Policy);
  EXPECT_EQ(p.header.policy, "bnl-ids");
  EXPECT_EQ(p.header.obs_dim, 81);
  EXPECT_EQ(p.header.episodes, 6000);
  EXPECT_TRUE(p.header.safety_shield.enabled);
  EXPECT_FALSE(p.header.threat_gate.enabled);
  EXPECT_FALSE(p.header.training.has_value());  // format 3 does not record them
  ASSERT_EQ(p.models.size(), 1u);
  EXPECT_EQ(p.models[0].version, 1201u);
  EXPECT_EQ(p.models[0].posteriors.size(), 20u);
  ExpectLoadsBitForBit(kFormat3Policy, p, dir);
  fs::remove_all(dir);
}

// The epistemic gate is stored from format 6 on: it reads back as written; the format-3 policy
// has none (its evaluation runs without a gate and says so); an evaluation adopts it.
TEST(CheckpointFormats, TheEpistemicGateIsStoredFromFormat6AndOldFormatsHaveNone) {
  const fs::path dir = FreshDir("ckpt_gate");
  PolicyCheckpoint p = ReadPolicyCheckpoint(kFormat3Policy);
  EXPECT_FALSE(p.header.epistemic_gate.has_value());
  const core::config::EpistemicGateConfig gate{
      .enabled = true,
      .zeta_threshold = 0.0375,
      .fallback = core::config::EpistemicFallback::kConservative};
  p.header.epistemic_gate = gate;
  const fs::path file = dir / "gated.ckpt";
  WritePolicyCheckpoint(file, p);
  EXPECT_EQ(FileFormat(file), 6);
  const PolicyCheckpoint back = ReadPolicyCheckpoint(file);
  ASSERT_TRUE(back.header.epistemic_gate.has_value());
  EXPECT_EQ(*back.header.epistemic_gate, gate);
  EXPECT_EQ(Body(back), Body(p));
  core::config::RunConfig run;
  AdoptTrainedFilters(back.header, &run, file);
  EXPECT_EQ(run.learning.epistemic_gate, gate);
  core::config::RunConfig other;
  other.learning.epistemic_gate = {.enabled = true, .zeta_threshold = 0.5};
  EXPECT_THROW(AdoptTrainedFilters(back.header, &other, file), CheckpointError);
  fs::remove_all(dir);
}

// Fixtures written by the build before format 4 (tests/learner/data/README.md): format 1 (no
// gate, no shield), format 2 (the gate), format 3 (gate and shield), both kinds.
TEST(CheckpointFormats, OldFormatsLoadBitForBit) {
  const fs::path dir = FreshDir("ckpt_legacy");
  struct Case {
    std::string file;
    int format;
    bool gate;
    bool shield;
  };
  for (const Case& k : {Case{"format1_policy.ckpt", 1, false, false},
                        Case{"format1_learner.ckpt", 1, false, false},
                        Case{"format2_policy.ckpt", 2, true, false},
                        Case{"format3_learner.ckpt", 3, true, true}}) {
    SCOPED_TRACE(k.file);
    const fs::path file = kData / k.file;
    ASSERT_EQ(FileFormat(file), k.format);
    const PolicyCheckpoint p = ReadPolicyCheckpoint(file);
    EXPECT_EQ(p.header.policy, "bnl-ids");
    EXPECT_EQ(p.header.scenario, "formation_opposite");
    EXPECT_EQ(p.header.episodes, 2);
    EXPECT_EQ(p.header.observation_bodies, 1);
    EXPECT_EQ(p.header.threat_gate.enabled, k.gate);
    EXPECT_EQ(p.header.safety_shield.enabled, k.shield);
    if (k.gate) {
      EXPECT_EQ(p.header.threat_gate.margin_m, 0.25);
    }
    if (k.shield) {
      EXPECT_EQ(p.header.safety_shield.horizon_s, 1.25);
    }
    ASSERT_EQ(p.models.size(), 1u);
    EXPECT_EQ(p.models[0].support.atoms, 11);
    EXPECT_EQ(p.models[0].version, 2u);
    if (k.file.ends_with("learner.ckpt")) {
      const TrainingCheckpoint t = ReadTrainingCheckpoint(file);
      EXPECT_EQ(t.progress.next_episode, 2);
      EXPECT_EQ(t.progress.stats.episodes_processed, 2);
      EXPECT_GT(t.progress.stats.transitions, 0);
      EXPECT_GT(t.progress.stats.train_steps, 0);
      EXPECT_EQ(t.models[0].replay.capacity, 100);
      ExpectLoadsBitForBit(file, t, dir);
    } else {
      ExpectLoadsBitForBit(file, p, dir);
    }
  }
  fs::remove_all(dir);
}

// What format 1-3 does not record cannot be checked: such a training checkpoint evaluates, but
// a resume is refused with what to do instead.
TEST(CheckpointFormats, AnOldTrainingCheckpointEvaluatesButDoesNotResume) {
  const core::config::RunConfig config = runfiles::LoadRunConfig(kData / "plain.yaml");
  const fs::path file = kData / "format1_learner.ckpt";
  const TrainingCheckpoint t = ReadTrainingCheckpoint(file);
  EXPECT_NO_THROW(CheckCompatible(t.header, config, file));
  try {
    CheckResumable(t.header, config, file);
    ADD_FAILURE() << "an old training checkpoint was resumed";
  } catch (const CheckpointError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("format 1, 2 or 3"), std::string::npos) << what;
    EXPECT_NE(what.find("n_step"), std::string::npos) << what;
    EXPECT_NE(what.find("with the build that wrote it"), std::string::npos) << what;
  }
}

core::config::RunConfig SmallRun() {
  core::config::RunConfig c;
  core::config::FormationConfig f;
  f.goal_m = {2.0, 0.0};
  for (double y : {-0.3, 0.3}) f.robots.push_back({{0.0, y}, 0.1});
  c.scenario.formations.push_back(f);
  c.run.policy = core::config::PolicyKind::kBnlIds;
  c.learning.hidden_sizes = {16, 16};
  c.learning.atoms = 11;
  c.learning.replay_capacity = 50;
  c.learning.observation_bodies = 1;
  return c;
}

// Every training setting a resume must keep: edited in the config, the resume is refused with
// the key, the checkpoint's value and the config's; evaluation does not mind (the models carry
// their own support, network and posteriors).
TEST(CheckpointCompatibility, AResumeWithAnEditedTrainingSettingIsRefusedNamingIt) {
  const core::config::RunConfig c = SmallRun();
  const fs::path dir = FreshDir("ckpt_resume");
  WriteRunCheckpoints(dir, c, Learner(c));
  const fs::path file = TrainingCheckpointPath(dir);
  const CheckpointHeader h = ReadTrainingCheckpoint(file).header;
  EXPECT_NO_THROW(CheckResumable(h, c, file));
  struct Edit {
    std::string expect;  // the message's "key = old; ... gives new"
    std::function<void(core::config::LearningConfig&)> apply;
  };
  const std::vector<Edit> edits = {
      {"learning.atoms = 11; the run's config gives 21", [](auto& l) { l.atoms = 21; }},
      {"learning.v_min = -2; the run's config gives -3", [](auto& l) { l.v_min = -3.0; }},
      {"learning.v_max = 2; the run's config gives 2.5", [](auto& l) { l.v_max = 2.5; }},
      {"learning.discount = 0.99; the run's config gives 0.9", [](auto& l) { l.discount = 0.9; }},
      {"learning.n_step = 3; the run's config gives 1", [](auto& l) { l.n_step = 1; }},
      {"learning.prior_lambda = 1; the run's config gives 0.5",
       [](auto& l) { l.prior_lambda = 0.5; }},
      {"learning.prior_a0 = 6; the run's config gives 7", [](auto& l) { l.prior_a0 = 7.0; }},
      {"learning.prior_b0 = 6; the run's config gives 5", [](auto& l) { l.prior_b0 = 5.0; }},
      {"learning.hidden_sizes = [16, 16]; the run's config gives [16, 32]",
       [](auto& l) { l.hidden_sizes = {16, 32}; }},
      {"learning.replay_capacity = 50; the run's config gives 60",
       [](auto& l) { l.replay_capacity = 60; }},
      {"learning.observation_bodies = 1; the run's config gives 2",
       [](auto& l) { l.observation_bodies = 2; }},
  };
  for (const Edit& edit : edits) {
    core::config::RunConfig edited = c;
    edit.apply(edited.learning);
    try {
      CheckResumable(h, edited, file);
      ADD_FAILURE() << "resumed with " << edit.expect;
    } catch (const CheckpointError& e) {
      EXPECT_EQ(std::string(e.what()).find(file.string() + ": was trained with " + edit.expect),
                0u)
          << e.what();
    }
    if (edit.expect.starts_with("learning.observation")) {
      EXPECT_THROW(CheckCompatible(h, edited, file), CheckpointError);
    } else {
      EXPECT_NO_THROW(CheckCompatible(h, edited, file)) << edit.expect;
    }
  }
  // Settings a resume may change (the learning rate schedule, the shield) are not refused.
  core::config::RunConfig later = c;
  later.learning.lr_end = 1e-6;
  later.learning.safety_shield = {true, 1.0, 0.0};
  EXPECT_NO_THROW(CheckResumable(h, later, file));
  fs::remove_all(dir);
}

// A format-4 training checkpoint (format 6 without the header extensions and the agents' updates
// after the progress) still
// reads and resumes; its agents start from the published models, as they did before format 5.
TEST(CheckpointFormats, AFormat4TrainingCheckpointResumesWithoutTheAgentsUpdates) {
  const core::config::RunConfig c = SmallRun();
  const fs::path dir = FreshDir("ckpt_format4");
  WriteRunCheckpoints(dir, c, Learner(c));
  const fs::path file = TrainingCheckpointPath(dir);
  const TrainingCheckpoint t5 = ReadTrainingCheckpoint(file);
  ASSERT_EQ(t5.actors.size(), 2u);  // one (empty) list per robot
  const std::string bytes = ReadBytes(file);
  std::string payload = bytes.substr(28);
  ASSERT_TRUE(payload.ends_with(Actors(t5)));
  payload.resize(payload.size() - Actors(t5).size());
  // Format 6's header extensions (after format 4's header) go too.
  ByteWriter head;
  VisitFields(t5.header, head);
  ByteWriter extensions;
  VisitHeaderExtensions(t5.header, extensions);
  ASSERT_EQ(payload.substr(head.Bytes().size(), extensions.Bytes().size()), extensions.Bytes());
  payload.erase(head.Bytes().size(), extensions.Bytes().size());
  std::string old = bytes.substr(0, 8);
  const std::uint32_t format = 4;
  const std::uint32_t kind = 2;
  const std::uint64_t size = payload.size();
  const std::uint32_t crc =
      Crc32(reinterpret_cast<const unsigned char*>(payload.data()), payload.size());
  old.append(reinterpret_cast<const char*>(&format), 4);
  old.append(reinterpret_cast<const char*>(&kind), 4);
  old.append(reinterpret_cast<const char*>(&size), 8);
  old.append(reinterpret_cast<const char*>(&crc), 4);
  WriteBytes(file, old + payload);
  const TrainingCheckpoint t4 = ReadTrainingCheckpoint(file);
  EXPECT_TRUE(t4.actors.empty());
  EXPECT_EQ(Body(t4), Body(t5));
  EXPECT_NO_THROW(CheckResumable(t4.header, c, file));
  Learner restored(c);
  EXPECT_NO_THROW(restored.Restore(t4.models, t4.progress, t4.actors));
  EXPECT_EQ(restored.ActorUpdatesSincePublication().size(), 2u);
  fs::remove_all(dir);
}

// A payload whose checksum is right but whose bytes end inside a field: the message names the
// file and the field being read.
TEST(CheckpointFormats, AReaderErrorNamesTheFileAndTheField) {
  const core::config::RunConfig c = SmallRun();
  const fs::path dir = FreshDir("ckpt_reader");
  WriteRunCheckpoints(dir, c, Learner(c));
  const std::string bytes = ReadBytes(PolicyCheckpointPath(dir));
  std::string payload = bytes.substr(28, bytes.size() - 28 - 4);
  std::string cut = bytes.substr(0, 16);
  const std::uint64_t size = payload.size();
  const std::uint32_t crc =
      Crc32(reinterpret_cast<const unsigned char*>(payload.data()), payload.size());
  cut.append(reinterpret_cast<const char*>(&size), 8);
  cut.append(reinterpret_cast<const char*>(&crc), 4);
  const fs::path file = dir / "cut.ckpt";
  WriteBytes(file, cut + payload);
  try {
    ReadPolicyCheckpoint(file);
    ADD_FAILURE() << "a cut checkpoint was read";
  } catch (const CheckpointError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ": models[0].posteriors[19].count: ends early");
  }
  fs::remove_all(dir);
}

// The file size limit makes write() fail with EFBIG part way, as a full disk fails it with
// ENOSPC: the error names the file and strerror, and the previous checkpoint stays intact.
TEST(CheckpointWrites, AFailedWriteLeavesTheOldCheckpointIntact) {
  const core::config::RunConfig c = SmallRun();
  const fs::path dir = FreshDir("ckpt_write");
  Learner learner(c);
  WriteRunCheckpoints(dir, c, learner);
  const fs::path file = TrainingCheckpointPath(dir);
  const std::string before = ReadBytes(file);
  ASSERT_GT(before.size(), 4096u);

  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    WriteTrainingCheckpoint(file, {MakeHeader(c, 7), learner.ModelStates(), learner.Progress(),
                                   learner.ActorUpdatesSincePublication()});
  } catch (const runfiles::WriteError& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);

  EXPECT_NE(message.find("cannot write " + file.string() + ": " + std::strerror(EFBIG)),
            std::string::npos)
      << message;
  EXPECT_EQ(ReadBytes(file), before);
  EXPECT_FALSE(fs::exists(file.string() + ".tmp"));
  EXPECT_EQ(ReadTrainingCheckpoint(file).header.episodes, 0);

  // A folder that cannot be made (a file is in the way): the error names the file and why.
  WriteBytes(dir / "blocker", "x");
  try {
    WritePolicyCheckpoint(dir / "blocker" / "policy.ckpt", ReadPolicyCheckpoint(file));
    ADD_FAILURE() << "wrote below a file";
  } catch (const runfiles::WriteError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "blocker" / "policy.ckpt").string()),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOTDIR)), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarm::learner
