#include "learner/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/formation/learning_setup.hpp"
#include "core/formation/observation.hpp"

namespace swarm::learner {

namespace fs = std::filesystem;
namespace learning = core::learning;
namespace math = core::math;

static_assert(std::endian::native == std::endian::little,
              "checkpoints are written in the host byte order, which must be little-endian");

namespace {

constexpr char kMagic[8] = {'B', 'N', 'L', 'S', 'W', 'C', 'K', 'P'};
constexpr std::size_t kPreamble = 8 + 4 + 4 + 8 + 4;

// Appends plain values, strings, vectors and matrices to a byte string.
class Writer {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void PutString(const std::string& s) {
    Put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  template <typename T>
  void PutVector(const std::vector<T>& v) {
    Put<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  template <typename Derived>
  void PutMatrix(const Eigen::PlainObjectBase<Derived>& m) {
    Put<std::int64_t>(m.rows());
    Put<std::int64_t>(m.cols());
    bytes_.append(reinterpret_cast<const char*>(m.data()),
                  static_cast<std::size_t>(m.size()) * sizeof(typename Derived::Scalar));
  }
  const std::string& Bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what Writer wrote; every read is bounds-checked, so a truncated or corrupt payload is a
// CheckpointError, never a crash or a huge allocation.
class Reader {
 public:
  Reader(const std::string& bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}
  template <typename T>
  T Get() {
    static_assert(std::is_trivially_copyable_v<T>);
    Need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string GetString() {
    const std::uint64_t n = Get<std::uint64_t>();
    Need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  template <typename T>
  std::vector<T> GetVector() {
    const std::uint64_t n = Get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) Fail("truncated or corrupt (vector size)");
    std::vector<T> v(n);
    std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return v;
  }
  template <typename M>
  M GetMatrix() {
    const auto rows = Get<std::int64_t>();
    const auto cols = Get<std::int64_t>();
    using S = typename M::Scalar;
    if (rows < 0 || cols < 0 || (cols > 0 && static_cast<std::uint64_t>(rows) >
                                                 (bytes_.size() - at_) / sizeof(S) /
                                                     static_cast<std::uint64_t>(cols))) {
      Fail("truncated or corrupt (matrix size)");
    }
    M m(rows, cols);
    std::memcpy(m.data(), bytes_.data() + at_, static_cast<std::size_t>(m.size()) * sizeof(S));
    at_ += static_cast<std::size_t>(m.size()) * sizeof(S);
    return m;
  }
  bool AtEnd() const { return at_ == bytes_.size(); }
  [[noreturn]] void Fail(const std::string& what) const {
    throw CheckpointError(file_ + ": " + what);
  }

 private:
  void Need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) Fail("truncated or corrupt (ends early)");
  }
  const std::string& bytes_;
  std::string file_;
  std::size_t at_{0};
};

// The format a header is written in (kCheckpointFormat's comment).
std::uint32_t FormatOf(const CheckpointHeader& h) {
  if (h.safety_shield.enabled) return 3;
  return h.threat_gate.enabled ? 2 : 1;
}

void PutHeader(Writer& w, const CheckpointHeader& h) {
  w.PutString(h.policy);
  w.PutString(h.sharing);
  w.Put<std::int32_t>(h.models);
  w.Put<std::int32_t>(h.observation_bodies);
  w.Put<double>(h.sensing_range_m);
  w.Put<double>(h.observation_horizon_s);
  w.Put<std::int32_t>(h.obs_dim);
  w.PutVector(h.speed_deltas_mps);
  w.PutVector(h.heading_deltas_rad);
  w.Put<std::int64_t>(h.episodes);
  w.Put<std::uint64_t>(h.seed);
  w.PutString(h.scenario);
  const std::uint32_t format = FormatOf(h);
  if (format == 2) w.Put<std::uint8_t>(1);
  if (format == 3) w.Put<std::uint8_t>(h.threat_gate.enabled ? 1 : 0);
  if (h.threat_gate.enabled) {
    w.Put<double>(h.threat_gate.horizon_s);
    w.Put<double>(h.threat_gate.margin_m);
    w.Put<double>(h.threat_gate.hold_s);
    w.Put<std::uint8_t>(h.threat_gate.moving_only ? 1 : 0);
  }
  if (format == 3) {
    w.Put<std::uint8_t>(1);
    w.Put<double>(h.safety_shield.horizon_s);
    w.Put<double>(h.safety_shield.margin_m);
  }
}

CheckpointHeader GetHeader(Reader& r, std::uint32_t format) {
  CheckpointHeader h;
  h.policy = r.GetString();
  h.sharing = r.GetString();
  h.models = r.Get<std::int32_t>();
  h.observation_bodies = r.Get<std::int32_t>();
  h.sensing_range_m = r.Get<double>();
  h.observation_horizon_s = r.Get<double>();
  h.obs_dim = r.Get<std::int32_t>();
  h.speed_deltas_mps = r.GetVector<double>();
  h.heading_deltas_rad = r.GetVector<double>();
  h.episodes = r.Get<std::int64_t>();
  h.seed = r.Get<std::uint64_t>();
  h.scenario = r.GetString();
  if (format >= 2) {
    const auto gate = r.Get<std::uint8_t>();
    if (gate > 1 || (format == 2 && gate != 1)) r.Fail("corrupt header (threat gate)");
    h.threat_gate.enabled = gate == 1;
  }
  if (h.threat_gate.enabled) {
    h.threat_gate.horizon_s = r.Get<double>();
    h.threat_gate.margin_m = r.Get<double>();
    h.threat_gate.hold_s = r.Get<double>();
    h.threat_gate.moving_only = r.Get<std::uint8_t>() != 0;
  }
  if (format >= 3) {
    if (r.Get<std::uint8_t>() != 1) r.Fail("corrupt header (safety shield)");
    h.safety_shield.enabled = true;
    h.safety_shield.horizon_s = r.Get<double>();
    h.safety_shield.margin_m = r.Get<double>();
  }
  if (h.models < 1 || h.models > 100000) r.Fail("corrupt header (model count)");
  return h;
}

void PutMlp(Writer& w, const math::MlpParams& p) {
  w.PutVector(p.layer_sizes);
  w.PutVector(p.values);
}

math::MlpParams GetMlp(Reader& r) {
  math::MlpParams p;
  p.layer_sizes = r.GetVector<int>();
  p.values = r.GetVector<float>();
  return p;
}

void PutSnapshot(Writer& w, const learning::QPolicySnapshot& s) {
  w.Put<std::uint32_t>(s.version);
  w.Put<std::int64_t>(s.transitions);
  w.Put<std::int32_t>(s.num_actions);
  w.Put<std::int32_t>(s.support.atoms);
  w.Put<double>(s.support.v_min);
  w.Put<double>(s.support.v_max);
  PutMlp(w, s.network);
  w.Put<double>(s.discount);
  w.Put<std::int32_t>(s.prior.dim);
  w.Put<double>(s.prior.lambda_prior);
  w.Put<double>(s.prior.a0);
  w.Put<double>(s.prior.b0);
  w.Put<std::uint64_t>(s.posteriors.size());
  for (const math::BayesLinRegState& p : s.posteriors) {
    w.PutMatrix(p.precision_cholesky);
    w.PutMatrix(p.phi_y);
    w.Put<double>(p.yy);
    w.Put<std::int64_t>(p.count);
  }
}

learning::QPolicySnapshot GetSnapshot(Reader& r) {
  learning::QPolicySnapshot s;
  s.version = r.Get<std::uint32_t>();
  s.transitions = r.Get<std::int64_t>();
  s.num_actions = r.Get<std::int32_t>();
  s.support.atoms = r.Get<std::int32_t>();
  s.support.v_min = r.Get<double>();
  s.support.v_max = r.Get<double>();
  s.network = GetMlp(r);
  s.discount = r.Get<double>();
  s.prior.dim = r.Get<std::int32_t>();
  s.prior.lambda_prior = r.Get<double>();
  s.prior.a0 = r.Get<double>();
  s.prior.b0 = r.Get<double>();
  const auto n = r.Get<std::uint64_t>();
  if (n > 100000) r.Fail("corrupt model (posterior count)");
  for (std::uint64_t a = 0; a < n; ++a) {
    math::BayesLinRegState p;
    p.precision_cholesky = r.GetMatrix<Eigen::MatrixXd>();
    p.phi_y = r.GetMatrix<Eigen::VectorXd>();
    p.yy = r.Get<double>();
    p.count = r.Get<std::int64_t>();
    s.posteriors.push_back(std::move(p));
  }
  try {
    learning::Validate(s);
    // A posterior must be loadable: a positive, finite Cholesky diagonal.
    for (const math::BayesLinRegState& p : s.posteriors) math::BayesLinReg(s.prior).SetState(p);
  } catch (const std::invalid_argument& e) {
    r.Fail(std::string("inconsistent model: ") + e.what());
  }
  return s;
}

void PutReplay(Writer& w, const learning::ReplayBufferState& s) {
  w.Put<std::int32_t>(s.obs_dim);
  w.Put<std::int32_t>(s.capacity);
  w.Put<std::int32_t>(s.size);
  w.Put<std::int32_t>(s.head);
  w.Put<std::int64_t>(s.total_added);
  w.PutMatrix(s.obs);
  w.PutMatrix(s.next_obs);
  w.PutVector(s.actions);
  w.PutVector(s.rewards);
  w.PutVector(s.terminals);
  w.PutVector(s.steps);
}

learning::ReplayBufferState GetReplay(Reader& r) {
  learning::ReplayBufferState s;
  s.obs_dim = r.Get<std::int32_t>();
  s.capacity = r.Get<std::int32_t>();
  s.size = r.Get<std::int32_t>();
  s.head = r.Get<std::int32_t>();
  s.total_added = r.Get<std::int64_t>();
  s.obs = r.GetMatrix<Eigen::MatrixXf>();
  s.next_obs = r.GetMatrix<Eigen::MatrixXf>();
  s.actions = r.GetVector<int>();
  s.rewards = r.GetVector<double>();
  s.terminals = r.GetVector<std::uint8_t>();
  s.steps = r.GetVector<std::uint8_t>();
  return s;
}

void PutLearnerState(Writer& w, const learning::QLearnerState& s) {
  PutMlp(w, s.online);
  PutMlp(w, s.target);
  w.PutMatrix(s.adam.m);
  w.PutMatrix(s.adam.v);
  w.Put<std::int64_t>(s.adam.t);
  w.Put<std::int64_t>(s.train_steps);
  PutReplay(w, s.replay);
  PutSnapshot(w, s.latest);
}

learning::QLearnerState GetLearnerState(Reader& r) {
  learning::QLearnerState s;
  s.online = GetMlp(r);
  s.target = GetMlp(r);
  s.adam.m = r.GetMatrix<Eigen::VectorXf>();
  s.adam.v = r.GetMatrix<Eigen::VectorXf>();
  s.adam.t = r.Get<std::int64_t>();
  s.train_steps = r.Get<std::int64_t>();
  s.replay = GetReplay(r);
  s.latest = GetSnapshot(r);
  return s;
}

void PutProgress(Writer& w, const LearnerProgress& p) {
  w.Put<std::int32_t>(p.next_episode);
  w.PutVector(p.train_budget);
  w.Put<std::uint64_t>(p.train_rng.size());
  for (const std::string& s : p.train_rng) w.PutString(s);
  w.Put<std::int64_t>(p.steps_since_publish);
  w.Put(p.stats);
}

LearnerProgress GetProgress(Reader& r) {
  LearnerProgress p;
  p.next_episode = r.Get<std::int32_t>();
  p.train_budget = r.GetVector<double>();
  const auto n = r.Get<std::uint64_t>();
  if (n > 100000) r.Fail("corrupt progress (engine count)");
  for (std::uint64_t i = 0; i < n; ++i) p.train_rng.push_back(r.GetString());
  p.steps_since_publish = r.Get<std::int64_t>();
  p.stats = r.Get<LearnerStats>();
  return p;
}

void WriteContainer(const fs::path& path, std::uint32_t format, CheckpointKind kind,
                    const std::string& payload) {
  Writer w;
  for (char c : kMagic) w.Put(c);
  w.Put<std::uint32_t>(format);
  w.Put<std::uint32_t>(static_cast<std::uint32_t>(kind));
  w.Put<std::uint64_t>(payload.size());
  w.Put<std::uint32_t>(Crc32(reinterpret_cast<const unsigned char*>(payload.data()),
                             payload.size()));
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  fs::create_directories(dir);
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp.string());
  bool ok = true;
  for (const std::string* part : {&w.Bytes(), &payload}) {
    std::size_t done = 0;
    while (ok && done < part->size()) {
      const ssize_t n = ::write(fd, part->data() + done, part->size() - done);
      ok = n > 0;
      if (ok) done += static_cast<std::size_t>(n);
    }
  }
  ok = ok && ::fsync(fd) == 0;
  ok = ::close(fd) == 0 && ok;
  if (!ok) {
    fs::remove(tmp);
    throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
  // The rename itself must reach the disk too.
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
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
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw CheckpointError(file + ": cannot read");
  const std::string bytes = text.str();
  if (bytes.size() < kPreamble || std::memcmp(bytes.data(), kMagic, 8) != 0) {
    throw CheckpointError(file + ": not a bnl-swarm checkpoint (bad magic)");
  }
  Reader r(bytes, file);
  for (int i = 0; i < 8; ++i) r.Get<char>();
  const auto format = r.Get<std::uint32_t>();
  if (format < 1 || format > kCheckpointFormat) {
    throw CheckpointError(file + ": checkpoint format " + std::to_string(format) +
                          ", this build reads formats 1 to " + std::to_string(kCheckpointFormat));
  }
  const auto kind = r.Get<std::uint32_t>();
  if (kind != static_cast<std::uint32_t>(CheckpointKind::kPolicy) &&
      kind != static_cast<std::uint32_t>(CheckpointKind::kTraining)) {
    throw CheckpointError(file + ": unknown checkpoint kind " + std::to_string(kind));
  }
  const auto size = r.Get<std::uint64_t>();
  const auto crc = r.Get<std::uint32_t>();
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

std::string Join(const std::vector<double>& v) {
  std::ostringstream out;
  for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  return "[" + out.str() + "]";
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
                          {header, learner.ModelStates(), learner.Progress()});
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

CheckpointHeader MakeHeader(const core::config::RunConfig& c, std::int64_t episodes) {
  CheckpointHeader h;
  h.policy = core::config::PolicyKindName(c.run.policy);
  h.sharing = core::config::ModelSharingName(c.learning.sharing);
  h.models = core::formation::NumModels(c.learning, c.scenario);
  h.observation_bodies = c.learning.observation_bodies;
  h.sensing_range_m = c.learning.sensing_range_m;
  h.observation_horizon_s = c.learning.observation_horizon_s;
  h.obs_dim = core::formation::ObservationSize(core::formation::MakeObservationConfig(c.learning));
  h.speed_deltas_mps = c.scenario.actions.speed_deltas_mps;
  h.heading_deltas_rad = c.scenario.actions.heading_deltas_rad;
  h.episodes = episodes;
  h.seed = c.run.seed;
  h.scenario = c.scenario.name;
  h.threat_gate = c.learning.threat_gate;
  if (!h.threat_gate.enabled) h.threat_gate = {};  // formats 1 and 3 may record no gate
  h.safety_shield = c.learning.safety_shield;
  if (!h.safety_shield.enabled) h.safety_shield = {};  // formats 1 and 2 record no shield
  return h;
}

namespace {

std::string Describe(const core::config::ThreatGateConfig& g) {
  std::ostringstream out;
  out << "the threat gate at horizon " << g.horizon_s << " s, margin " << g.margin_m
      << " m, hold " << g.hold_s << " s" << (g.moving_only ? ", moving bodies only" : "");
  return out.str();
}

std::string Describe(const core::config::SafetyShieldConfig& g) {
  std::ostringstream out;
  out << "the safety shield at horizon " << g.horizon_s << " s, margin " << g.margin_m << " m";
  return out.str();
}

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

void AdoptTrainedFilters(const CheckpointHeader& h, core::config::RunConfig* c,
                         const fs::path& file) {
  Adopt(h.threat_gate, &c->learning.threat_gate, "learning.threat_gate", file);
  Adopt(h.safety_shield, &c->learning.safety_shield, "learning.safety_shield", file);
}

void CheckCompatible(const CheckpointHeader& h, const core::config::RunConfig& c,
                     const fs::path& file) {
  const CheckpointHeader want = MakeHeader(c, 0);
  const std::string f = file.string() + ": ";
  if (h.policy != want.policy) {
    throw CheckpointError(f + "holds a '" + h.policy + "' policy, the run uses '" + want.policy +
                          "' (set run.policy or --policy " + h.policy + ")");
  }
  if (h.observation_bodies != want.observation_bodies || h.obs_dim != want.obs_dim ||
      h.sensing_range_m != want.sensing_range_m ||
      h.observation_horizon_s != want.observation_horizon_s) {
    auto describe = [](const CheckpointHeader& x) {
      std::ostringstream out;
      out << x.observation_bodies << " bodies, sensing range " << x.sensing_range_m
          << " m, horizon " << x.observation_horizon_s << " s (" << x.obs_dim << " values)";
      return out.str();
    };
    throw CheckpointError(f + "was trained on observations of " + describe(h) +
                          "; the run's learning section gives " + describe(want));
  }
  if (h.speed_deltas_mps != want.speed_deltas_mps ||
      h.heading_deltas_rad != want.heading_deltas_rad) {
    throw CheckpointError(f + "was trained with actions speed " + Join(h.speed_deltas_mps) +
                          " x heading " + Join(h.heading_deltas_rad) +
                          ", the run's scenario.actions differ");
  }
  if (h.models != want.models) {
    throw CheckpointError(f + "holds " + std::to_string(h.models) + " models (" + h.sharing +
                          "), the run needs " + std::to_string(want.models) + " (" +
                          want.sharing + ")");
  }
}

void WritePolicyCheckpoint(const fs::path& path, const PolicyCheckpoint& c) {
  Writer w;
  PutHeader(w, c.header);
  w.Put<std::uint64_t>(c.models.size());
  for (const learning::QPolicySnapshot& m : c.models) PutSnapshot(w, m);
  WriteContainer(path, FormatOf(c.header), CheckpointKind::kPolicy, w.Bytes());
}

void WriteTrainingCheckpoint(const fs::path& path, const TrainingCheckpoint& c) {
  Writer w;
  PutHeader(w, c.header);
  w.Put<std::uint64_t>(c.models.size());
  for (const learning::QLearnerState& m : c.models) PutLearnerState(w, m);
  PutProgress(w, c.progress);
  WriteContainer(path, FormatOf(c.header), CheckpointKind::kTraining, w.Bytes());
}

PolicyCheckpoint ReadPolicyCheckpoint(const fs::path& path) {
  const auto [format, kind, payload] = ReadContainer(path);
  if (kind == CheckpointKind::kTraining) {
    const TrainingCheckpoint t = ReadTrainingCheckpoint(path);
    PolicyCheckpoint p{t.header, {}};
    for (const learning::QLearnerState& m : t.models) p.models.push_back(m.latest);
    return p;
  }
  Reader r(payload, path.string());
  PolicyCheckpoint c;
  c.header = GetHeader(r, format);
  const auto n = r.Get<std::uint64_t>();
  if (n != static_cast<std::uint64_t>(c.header.models)) r.Fail("model count differs from header");
  for (std::uint64_t i = 0; i < n; ++i) c.models.push_back(GetSnapshot(r));
  if (!r.AtEnd()) r.Fail("corrupt (trailing bytes)");
  for (const learning::QPolicySnapshot& m : c.models) {
    if (m.ObsDim() != c.header.obs_dim) r.Fail("model input size differs from the header");
  }
  return c;
}

TrainingCheckpoint ReadTrainingCheckpoint(const fs::path& path) {
  const auto [format, kind, payload] = ReadContainer(path);
  if (kind != CheckpointKind::kTraining) {
    throw CheckpointError(path.string() + ": a policy checkpoint cannot resume training");
  }
  Reader r(payload, path.string());
  TrainingCheckpoint c;
  c.header = GetHeader(r, format);
  const auto n = r.Get<std::uint64_t>();
  if (n != static_cast<std::uint64_t>(c.header.models)) r.Fail("model count differs from header");
  for (std::uint64_t i = 0; i < n; ++i) c.models.push_back(GetLearnerState(r));
  c.progress = GetProgress(r);
  if (!r.AtEnd()) r.Fail("corrupt (trailing bytes)");
  return c;
}

}  // namespace swarm::learner
