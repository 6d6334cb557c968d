#include "learner/checkpoint.hpp"

#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "core/learning/q_learner_state_fields.hpp"
#include "core/learning/q_policy_snapshot_fields.hpp"
#include "learner/checkpoint_codec.hpp"
#include "learner/checkpoint_legacy.hpp"
#include "learner/learner_progress_fields.hpp"

namespace swarm::learner {

namespace fs = std::filesystem;
namespace learning = core::learning;

static_assert(std::endian::native == std::endian::little,
              "checkpoints are written in the host byte order, which must be little-endian");

namespace {

constexpr char kMagic[8] = {'B', 'N', 'L', 'S', 'W', 'C', 'K', 'P'};
constexpr std::size_t kPreamble = 8 + 4 + 4 + 8 + 4;
constexpr int kMaxModels = 100000;

// The body of each kind after the header: one declaration for the writer and the reader.
// `format`: the file's (formats before 5 hold no agents' updates).
template <core::math::StateOf<PolicyCheckpoint> S, typename V>
void VisitBody(S& c, V& v, std::uint32_t /*format*/) {
  v.StructList(c.models, core::math::StateField{"models"});
}

template <core::math::StateOf<TrainingCheckpoint> S, typename V>
void VisitBody(S& c, V& v, std::uint32_t format) {
  v.StructList(c.models, core::math::StateField{"models"});
  v.Struct(c.progress, core::math::StateField{"progress"});
  if (format >= 5) v.StructList(c.actors, core::math::StateField{"actors"});
}

template <typename Checkpoint>
void WriteCheckpoint(const fs::path& path, CheckpointKind kind, const Checkpoint& c) {
  ByteWriter payload;
  VisitFields(c.header, payload);
  VisitHeaderExtensions(c.header, payload);
  VisitBody(c, payload, kCheckpointFormat);
  const std::string& body = payload.Bytes();
  ByteWriter preamble;
  for (char ch : kMagic) preamble.Put(ch);
  preamble.Put(kCheckpointFormat);
  preamble.Put(static_cast<std::uint32_t>(kind));
  preamble.Put(std::uint64_t{body.size()});
  preamble.Put(Crc32(reinterpret_cast<const unsigned char*>(body.data()), body.size()));
  runfiles::WriteFileAtomically(path, {preamble.Bytes(), body});
}

struct Container {
  std::uint32_t format;
  CheckpointKind kind;
  std::string payload;
};

// Reads and checks the container.
Container ReadContainer(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw CheckpointError(file + ": no such checkpoint file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(file + ": cannot open: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CheckpointError(file + ": cannot read: " + std::strerror(errno));
  const std::string bytes = text.str();
  if (bytes.size() < kPreamble || std::memcmp(bytes.data(), kMagic, 8) != 0) {
    throw CheckpointError(file + ": not a bnl-swarm checkpoint (bad magic)");
  }
  ByteReader r(bytes, file);
  for (int i = 0; i < 8; ++i) {
    char magic = 0;
    r.Get(magic);
  }
  std::uint32_t format = 0;
  std::uint32_t kind = 0;
  std::uint64_t size = 0;
  std::uint32_t crc = 0;
  r.Get(format);
  if (format < 1 || format > kCheckpointFormat) {
    throw CheckpointError(file + ": checkpoint format " + std::to_string(format) +
                          ", this build reads formats 1 to " + std::to_string(kCheckpointFormat));
  }
  r.Get(kind);
  if (kind != static_cast<std::uint32_t>(CheckpointKind::kPolicy) &&
      kind != static_cast<std::uint32_t>(CheckpointKind::kTraining)) {
    throw CheckpointError(file + ": unknown checkpoint kind " + std::to_string(kind));
  }
  r.Get(size);
  r.Get(crc);
  if (size != bytes.size() - kPreamble) {
    throw CheckpointError(file + ": truncated (payload of " +
                          std::to_string(bytes.size() - kPreamble) + " bytes, header says " +
                          std::to_string(size) + ")");
  }
  std::string payload = bytes.substr(kPreamble);
  if (Crc32(reinterpret_cast<const unsigned char*>(payload.data()), payload.size()) != crc) {
    throw CheckpointError(file + ": corrupt (checksum mismatch)");
  }
  return {format, static_cast<CheckpointKind>(kind), std::move(payload)};
}

// A model that could not be used: inconsistent sizes, non-finite values, a posterior that does
// not load (a positive, finite Cholesky diagonal), or made for another observation size.
void CheckModel(const learning::QPolicySnapshot& s, int obs_dim, std::size_t m,
                const ByteReader& r) {
  try {
    learning::Validate(s);
    for (const core::math::BayesLinRegState& p : s.posteriors) {
      core::math::BayesLinReg(s.prior).SetState(p);
    }
  } catch (const std::invalid_argument& e) {
    r.Fail("model " + std::to_string(m) + " is inconsistent: " + e.what());
  }
  if (s.ObsDim() != obs_dim) {
    r.Fail("model " + std::to_string(m) + " takes " + std::to_string(s.ObsDim()) +
           " inputs, the header says observations of " + std::to_string(obs_dim));
  }
}

// Reads a payload of either kind: the header of its format, the body, then the checks.
template <typename Checkpoint>
Checkpoint ReadPayload(const Container& c, const fs::path& path) {
  ByteReader r(c.payload, path.string());
  Checkpoint out;
  if (c.format >= 4) {  // formats 5 and 6 start with format 4's header
    VisitFields(out.header, r);
    if (c.format >= 6) VisitHeaderExtensions(out.header, r);
  } else {
    out.header = ReadLegacyHeader(r, c.format);
  }
  if (out.header.models < 1 || out.header.models > kMaxModels) {
    r.Fail("corrupt header (model count " + std::to_string(out.header.models) + ")");
  }
  VisitBody(out, r, c.format);
  if (!r.AtEnd()) r.Fail("corrupt (trailing bytes)");
  if (out.models.size() != static_cast<std::size_t>(out.header.models)) {
    r.Fail("holds " + std::to_string(out.models.size()) + " models, its header says " +
           std::to_string(out.header.models));
  }
  for (std::size_t m = 0; m < out.models.size(); ++m) {
    if constexpr (std::is_same_v<Checkpoint, PolicyCheckpoint>) {
      CheckModel(out.models[m], out.header.obs_dim, m, r);
    } else {
      CheckModel(out.models[m].latest, out.header.obs_dim, m, r);
    }
  }
  return out;
}

}  // namespace

fs::path TrainingCheckpointPath(const fs::path& run_dir) {
  return run_dir / "checkpoints" / "learner.ckpt";
}

fs::path PolicyCheckpointPath(const fs::path& run_dir) {
  return run_dir / "checkpoints" / "policy.ckpt";
}

void WriteRunCheckpoints(const fs::path& run_dir, const core::config::RunConfig& config,
                         const Learner& learner) {
  const CheckpointHeader header = MakeHeader(config, learner.Stats().episodes_processed);
  PolicyCheckpoint policy{header, {}};
  for (int m = 0; m < learner.NumModels(); ++m) policy.models.push_back(learner.Model(m));
  WriteTrainingCheckpoint(TrainingCheckpointPath(run_dir),
                          {header, learner.ModelStates(), learner.Progress(),
                           learner.ActorUpdatesSincePublication()});
  WritePolicyCheckpoint(PolicyCheckpointPath(run_dir), policy);
}

std::uint32_t Crc32(const unsigned char* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

namespace {

std::string Describe(const core::config::ThreatGateConfig& g) {
  std::ostringstream out;
  out << "the threat gate at horizon " << g.horizon_s << " s, margin " << g.margin_m
      << " m, hold " << g.hold_s << " s" << (g.moving_only ? ", moving bodies only" : "");
  return out.str();
}

std::string Describe(const core::config::EpistemicGateConfig& g) {
  std::ostringstream out;
  out << "the epistemic gate at zeta " << g.zeta_threshold << " handing over to "
      << core::config::EpistemicFallbackName(g.fallback);
  return out.str();
}

std::string Describe(const core::config::SafetyShieldConfig& g) { return DescribeShield(g); }

// One filter of AdoptTrainedFilters: `run` (the config's) adopts `trained` (the checkpoint's).
template <typename Filter>
void Adopt(const Filter& trained, Filter* run, const std::string& field, const fs::path& file) {
  if (!run->enabled) {
    *run = trained;
    return;
  }
  if (trained.enabled && !(trained == *run)) {
    throw CheckpointError(file.string() + ": was trained with " + Describe(trained) +
                          "; the run's " + field + " gives " + Describe(*run));
  }
}

}  // namespace

std::string DescribeShield(const core::config::SafetyShieldConfig& shield) {
  std::ostringstream out;
  out << "the safety shield at horizon " << shield.horizon_s << " s, margin " << shield.margin_m
      << " m";
  return out.str();
}

void AdoptTrainedFilters(const CheckpointHeader& h, core::config::RunConfig* c,
                         const fs::path& file) {
  Adopt(h.threat_gate, &c->learning.threat_gate, "learning.threat_gate", file);
  Adopt(h.safety_shield, &c->learning.safety_shield, "learning.safety_shield", file);
  if (h.epistemic_gate) {
    Adopt(*h.epistemic_gate, &c->learning.epistemic_gate, "learning.epistemic_gate", file);
  }
}

// The served models' network is part of the policy, like its filters: every agent checks each
// model it receives against the run's shape (idl/run_shape.hpp), so an evaluation takes the
// checkpoint's hidden sizes and C51 support, whatever the config's learning section says.
void AdoptTrainedNetwork(const PolicyCheckpoint& ckpt, core::config::RunConfig* config) {
  if (ckpt.models.empty()) return;
  const learning::QPolicySnapshot& model = ckpt.models.front();
  const std::vector<int>& sizes = model.network.layer_sizes;
  if (sizes.size() >= 3) config->learning.hidden_sizes.assign(sizes.begin() + 1, sizes.end() - 1);
  config->learning.atoms = model.support.atoms;
  config->learning.v_min = model.support.v_min;
  config->learning.v_max = model.support.v_max;
}

void AdoptEvalCheckpoint(const PolicyCheckpoint& ckpt, const fs::path& file,
                         core::config::RunConfig* config) {
  CheckCompatible(ckpt.header, *config, file);
  AdoptTrainedFilters(ckpt.header, config, file);
  AdoptTrainedNetwork(ckpt, config);
}

void WritePolicyCheckpoint(const fs::path& path, const PolicyCheckpoint& c) {
  WriteCheckpoint(path, CheckpointKind::kPolicy, c);
}

void WriteTrainingCheckpoint(const fs::path& path, const TrainingCheckpoint& c) {
  WriteCheckpoint(path, CheckpointKind::kTraining, c);
}

PolicyCheckpoint ReadPolicyCheckpoint(const fs::path& path) {
  const Container c = ReadContainer(path);
  if (c.kind == CheckpointKind::kTraining) {
    const TrainingCheckpoint t = ReadPayload<TrainingCheckpoint>(c, path);
    PolicyCheckpoint p{t.header, {}};
    for (const learning::QLearnerState& m : t.models) p.models.push_back(m.latest);
    return p;
  }
  return ReadPayload<PolicyCheckpoint>(c, path);
}

TrainingCheckpoint ReadTrainingCheckpoint(const fs::path& path) {
  const Container c = ReadContainer(path);
  if (c.kind != CheckpointKind::kTraining) {
    throw CheckpointError(path.string() + ": a policy checkpoint cannot resume training");
  }
  return ReadPayload<TrainingCheckpoint>(c, path);
}

}  // namespace swarm::learner
