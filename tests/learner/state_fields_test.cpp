// The field declarations of the persistent formats (core/math/state_fields.hpp): each lists every
// member of its struct, every declared field survives a checkpoint encoding round trip, and the
// compatibility fingerprint covers every header field a run must share.
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/learning/q_learner_state_fields.hpp"
#include "core/learning/q_policy_snapshot_fields.hpp"
#include "learner/checkpoint.hpp"
#include "learner/checkpoint_codec.hpp"
#include "learner/checkpoint_fingerprint.hpp"
#include "learner/checkpoint_header.hpp"
#include "learner/learner_progress_fields.hpp"

namespace swarm::learner {
namespace {

namespace learning = core::learning;
namespace math = core::math;

// Counts the fields a declaration lists (nested structs count as one).
class FieldCounter {
 public:
  template <typename T, typename F>
  void Field(const T&, const F&) {
    ++count;
  }
  template <typename T>
  void Field(const T& x, const core::config::FieldInfo& f) {
    Field<T, core::config::FieldInfo>(x, f);
  }
  template <typename S, typename F>
  void Struct(const S&, const F&) {
    ++count;
  }
  template <typename S, typename F>
  void StructList(const std::vector<S>&, const F&) {
    ++count;
  }
  template <typename S, typename F>
  void Optional(const std::optional<S>&, const F&) {
    ++count;
  }
  template <typename E, typename Spec>
  void Enum(const E&, const core::config::FieldInfo&, const Spec&) {
    ++count;
  }
  int count{0};
};

template <typename S>
int DeclaredFields() {
  FieldCounter counter;
  const S value{};
  VisitFields(value, counter);
  return counter.count;
}

// Gives every leaf of a declared struct a value of its own (from one counter), lists two entries
// and optionals a value, so that no field keeps its default and no two fields are alike. Every
// value is positive and finite; `readable` also puts a unit interval's in (0, 1), so that the
// values pass every declared check the reader applies (core/math/state_checks.hpp). Without it
// the values are those the pinned layout below was computed with.
class Filler {
 public:
  explicit Filler(bool readable) : readable_(readable) {}

  template <typename T, typename F>
  void Field(T& x, const F& f) {
    Fill(x);
    if constexpr (std::is_same_v<F, math::StateField> && std::is_floating_point_v<T>) {
      if (readable_ && f.check == math::ValueCheck::kUnitInterval) x = T{1} / (x + T{1});
    }
  }
  template <typename T>
  void Field(T& x, const core::config::FieldInfo& f) {
    Field<T, core::config::FieldInfo>(x, f);
  }
  template <typename S, typename F>
  void Struct(S& s, const F&) {
    VisitFields(s, *this);
  }
  template <typename S, typename F>
  void StructList(std::vector<S>& list, const F&) {
    list.assign(2, S{});
    for (S& s : list) VisitFields(s, *this);
  }
  template <typename S, typename F>
  void Optional(std::optional<S>& x, const F&) {
    VisitFields(x.emplace(), *this);
  }

 private:
  template <typename T>
  void Fill(T& x) {
    ++n_;
    if constexpr (std::is_same_v<T, bool>) {
      x = n_ % 2 == 0;
    } else if constexpr (std::is_arithmetic_v<T>) {
      x = static_cast<T>(n_ + 1);
      if constexpr (std::is_floating_point_v<T>) x += static_cast<T>(0.25);
    } else if constexpr (std::is_same_v<T, std::string>) {
      x = std::to_string(n_);
      x.append(" text");
    } else if constexpr (DenseEigen<T>) {
      x.resize(2, T::ColsAtCompileTime == 1 ? 1 : 2);
      for (Eigen::Index i = 0; i < x.size(); ++i) {
        x.data()[i] = static_cast<typename T::Scalar>(n_ * 10 + i);
      }
    } else {
      x.assign(2, typename T::value_type{});
      for (auto& e : x) Fill(e);
    }
  }
  bool readable_;
  int n_{0};
};

constexpr bool kReadable = true;

template <typename S>
S Filled(bool readable = false) {
  S value{};
  Filler filler(readable);
  VisitFields(value, filler);
  return value;
}

// Encodes, decodes and encodes again: every declared field must come back.
template <typename S>
void ExpectRoundTrip(const S& value) {
  const std::string bytes = EncodeFields(value);
  ASSERT_NE(bytes, EncodeFields(S{})) << "the filler left every field at its default";
  ByteReader r(bytes, "round-trip");
  S back{};
  VisitFields(back, r);
  EXPECT_TRUE(r.AtEnd());
  EXPECT_EQ(EncodeFields(back), bytes);
}

// The compile-time half: a structured binding names every member, so adding a member to one of
// these structs stops this test from compiling until the binding (and the count) is updated,
// and the count then fails until the member is declared (and the format bumped).
TEST(StateFields, EveryMemberIsDeclared) {
  {
    [[maybe_unused]] const auto& [a, b, c] = math::CategoricalSupport{};
    EXPECT_EQ(DeclaredFields<math::CategoricalSupport>(), 3);
  }
  {
    [[maybe_unused]] const auto& [a, b] = math::MlpParams{};
    EXPECT_EQ(DeclaredFields<math::MlpParams>(), 2);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d] = math::BayesLinRegConfig{};
    EXPECT_EQ(DeclaredFields<math::BayesLinRegConfig>(), 4);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d] = math::BayesLinRegState{};
    EXPECT_EQ(DeclaredFields<math::BayesLinRegState>(), 4);
  }
  {
    [[maybe_unused]] const auto& [a, b, c] = math::Adam<float>::State{};
    EXPECT_EQ(DeclaredFields<math::Adam<float>::State>(), 3);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d, e, f, g, h] = learning::QPolicySnapshot{};
    EXPECT_EQ(DeclaredFields<learning::QPolicySnapshot>(), 8);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d, e, f, g, h, i, j, k] =
        learning::ReplayBufferState{};
    EXPECT_EQ(DeclaredFields<learning::ReplayBufferState>(), 11);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d, e, f] = learning::QLearnerState{};
    EXPECT_EQ(DeclaredFields<learning::QLearnerState>(), 6);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d, e, f] = LearnerStats{};
    EXPECT_EQ(DeclaredFields<LearnerStats>(), 6);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d, e] = LearnerProgress{};
    EXPECT_EQ(DeclaredFields<LearnerProgress>(), 5);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d, e, f] = learning::Transition{};
    EXPECT_EQ(DeclaredFields<learning::Transition>(), 6);
  }
  {
    [[maybe_unused]] const auto& [a] = ActorUpdates{};
    EXPECT_EQ(DeclaredFields<ActorUpdates>(), 1);
  }
  {
    [[maybe_unused]] const auto& [a, b, c, d, e, f, g, h, i, j] = TrainingSettings{};
    EXPECT_EQ(DeclaredFields<TrainingSettings>(), 10);
  }
  {
    // 15 in VisitFields (formats 4 and on), 1 in VisitHeaderExtensions (format 6 and on).
    [[maybe_unused]] const auto& [a, b, c, d, e, f, g, h, i, j, k, l, m, n, o, p] =
        CheckpointHeader{};
    EXPECT_EQ(DeclaredFields<CheckpointHeader>(), 15);
    FieldCounter extensions;
    const CheckpointHeader header{};
    VisitHeaderExtensions(header, extensions);
    EXPECT_EQ(extensions.count, 1);
  }
  {
    [[maybe_unused]] const auto& [a, b, c] = core::config::EpistemicGateConfig{};
    EXPECT_EQ(DeclaredFields<core::config::EpistemicGateConfig>(), 3);
  }
  // The gate and the shield are visited through their config schema, which lists them whole.
  {
    [[maybe_unused]] const auto& [a, b, c, d, e] = core::config::ThreatGateConfig{};
    EXPECT_EQ(DeclaredFields<core::config::ThreatGateConfig>(), 5);
  }
  {
    [[maybe_unused]] const auto& [a, b, c] = core::config::SafetyShieldConfig{};
    EXPECT_EQ(DeclaredFields<core::config::SafetyShieldConfig>(), 3);
  }
}

TEST(StateFields, EveryDeclaredFieldSurvivesTheCheckpointEncoding) {
  ExpectRoundTrip(Filled<learning::QPolicySnapshot>(kReadable));
  ExpectRoundTrip(Filled<learning::QLearnerState>(kReadable));
  ExpectRoundTrip(Filled<LearnerProgress>(kReadable));
  ExpectRoundTrip(Filled<ActorUpdates>(kReadable));
  ExpectRoundTrip(Filled<CheckpointHeader>(kReadable));
  // Spot checks by name: the decoded value is the filled one, not merely the same bytes.
  const learning::QPolicySnapshot s = Filled<learning::QPolicySnapshot>(kReadable);
  const std::string bytes = EncodeFields(s);
  ByteReader r(bytes, "spot");
  learning::QPolicySnapshot back;
  VisitFields(back, r);
  EXPECT_EQ(back.version, s.version);
  EXPECT_EQ(back.support.v_max, s.support.v_max);
  EXPECT_EQ(back.prior.b0, s.prior.b0);
  ASSERT_EQ(back.posteriors.size(), 2u);
  EXPECT_EQ(back.posteriors[1].precision_cholesky, s.posteriors[1].precision_cholesky);
  EXPECT_EQ(back.posteriors[1].count, s.posteriors[1].count);
}

// The statistics were stored as one raw 48-byte copy before format 4; their declared encoding
// is the same bytes, so formats 1-3 read through the declaration.
TEST(StateFields, StatisticsEncodeAsTheOldRawCopy) {
  const LearnerStats stats = Filled<LearnerStats>();
  static_assert(sizeof(LearnerStats) == 48 && std::is_trivially_copyable_v<LearnerStats>);
  const std::string raw(reinterpret_cast<const char*>(&stats), sizeof stats);
  EXPECT_EQ(EncodeFields(stats), raw);
}

TEST(StateFields, AReaderNamesTheFieldWhereTheBytesEnd) {
  const std::string bytes = EncodeFields(Filled<learning::QPolicySnapshot>(kReadable));
  const std::string cut = bytes.substr(0, bytes.size() - 3);
  ByteReader r(cut, "model.bin");
  learning::QPolicySnapshot back;
  try {
    VisitFields(back, r);
    ADD_FAILURE() << "a truncated model was read";
  } catch (const CheckpointError& e) {
    EXPECT_EQ(std::string(e.what()), "model.bin: posteriors[1].count: ends early");
  }
}

// The stored layout of format 5, pinned: the size and CRC-32 of each declared struct's encoding
// (filled as above). A change to a declaration or to the encoding changes them; then bump
// kCheckpointFormat (learner/checkpoint.hpp), keep a reader for the old layout
// (checkpoint_legacy.hpp, or a format test in the reader) and update these figures, so that no
// file changes without a new format. Format 5 is format 4 and the agents' updates; format 6 is
// format 5 and the header extensions (the epistemic gate, pinned at the end).
TEST(StateFields, TheFormat6LayoutIsPinned) {
  auto crc = [](const std::string& bytes) {
    return Crc32(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  };
  EXPECT_EQ(kCheckpointFormat, 6u);
  const std::string actors = EncodeFields(Filled<ActorUpdates>());
  EXPECT_EQ(actors.size(), 138u);
  EXPECT_EQ(crc(actors), 942689080u);
  const std::string header = EncodeFields(Filled<CheckpointHeader>());
  const std::string snapshot = EncodeFields(Filled<learning::QPolicySnapshot>());
  const std::string state = EncodeFields(Filled<learning::QLearnerState>());
  const std::string progress = EncodeFields(Filled<LearnerProgress>());
  EXPECT_EQ(header.size(), 255u);
  EXPECT_EQ(crc(header), 1728230332u);
  EXPECT_EQ(snapshot.size(), 304u);
  EXPECT_EQ(crc(snapshot), 3824239380u);
  EXPECT_EQ(state.size(), 580u);
  EXPECT_EQ(crc(state), 3215098639u);
  EXPECT_EQ(progress.size(), 120u);
  EXPECT_EQ(crc(progress), 507148066u);
  // present flag 1, enabled 1, threshold 8, the fallback's name as a string 8 + 12.
  CheckpointHeader gated;
  gated.epistemic_gate = core::config::EpistemicGateConfig{
      .enabled = true, .zeta_threshold = 0.25,
      .fallback = core::config::EpistemicFallback::kConservative};
  ByteWriter extensions;
  VisitHeaderExtensions(gated, extensions);
  EXPECT_EQ(extensions.Bytes().size(), 30u);
  EXPECT_EQ(crc(extensions.Bytes()), 3622563275u);
}

// Changes the `target`-th leaf of a header (in declaration order) and records its Match.
class Perturber {
 public:
  explicit Perturber(int target) : target_(target) {}

  template <typename T, typename F>
  void Field(T& x, const F& f) {
    const Match outer = match_;
    if constexpr (std::is_same_v<F, HeaderField>) match_ = f.match;
    if (leaf_++ == target_) {
      Change(x);
      changed_match = match_;
      changed_key = f.key;
    }
    match_ = outer;
  }
  template <typename T>
  void Field(T& x, const core::config::FieldInfo& f) {
    Field<T, core::config::FieldInfo>(x, f);
  }
  template <typename S, typename F>
  void Struct(S& s, const F& f) {
    const Match outer = match_;
    if constexpr (std::is_same_v<F, HeaderField>) match_ = f.match;
    VisitFields(s, *this);
    match_ = outer;
  }
  template <typename S, typename F>
  void Optional(std::optional<S>& x, const F& f) {
    Struct(*x, f);
  }

  std::optional<Match> changed_match;
  std::string changed_key;

 private:
  template <typename T>
  static void Change(T& x) {
    if constexpr (std::is_same_v<T, bool>) {
      x = !x;
    } else if constexpr (std::is_arithmetic_v<T>) {
      x = static_cast<T>(x + 1);
    } else if constexpr (std::is_same_v<T, std::string>) {
      x += "x";
    } else {
      x.push_back(1);
    }
  }
  int target_;
  int leaf_{0};
  Match match_{Match::kRecorded};
};

// Change any one header field: the fingerprint for a use changes exactly when the declaration
// says the field must match for that use.
TEST(CheckpointFingerprint, ChangesWithEveryFieldThatMustMatchAndNoOther) {
  const CheckpointHeader base = Filled<CheckpointHeader>();
  int must_match = 0;
  int leaves = 0;
  for (int i = 0;; ++i) {
    CheckpointHeader changed = base;
    Perturber perturber(i);
    VisitFields(changed, perturber);
    if (!perturber.changed_match) break;
    ++leaves;
    const Match m = *perturber.changed_match;
    must_match += m != Match::kRecorded;
    for (const CheckpointUse use : {CheckpointUse::kEvaluate, CheckpointUse::kResume}) {
      const bool needed =
          m == Match::kModel || (m == Match::kTraining && use == CheckpointUse::kResume);
      EXPECT_EQ(CompatibilityFingerprint(changed, use) != CompatibilityFingerprint(base, use),
                needed)
          << perturber.changed_key << (use == CheckpointUse::kResume ? " (resume)" : " (eval)");
    }
  }
  // 12 scalar and list fields, 5 of the gate, 3 of the shield, 10 training settings.
  EXPECT_EQ(leaves, 30);
  EXPECT_EQ(must_match, 8 + 10);
  EXPECT_EQ(CompatibilityFingerprint(base, CheckpointUse::kResume).size(), 18u);
}

TEST(CheckpointFingerprint, NamesEachFieldByItsConfigKey) {
  const CheckpointHeader h = Filled<CheckpointHeader>();
  const std::vector<FingerprintField> f = CompatibilityFingerprint(h, CheckpointUse::kResume);
  ASSERT_EQ(f.size(), 18u);
  EXPECT_EQ(f[0].key, "run.policy");
  EXPECT_EQ(f[0].value, "'" + h.policy + "'");
  EXPECT_EQ(f[8].key, "learning.hidden_sizes");
  EXPECT_EQ(f[9].key, "learning.atoms");
  EXPECT_EQ(f[9].value, std::to_string(h.training->atoms));
  EXPECT_EQ(f[13].key, "learning.n_step");
  EXPECT_EQ(f[17].key, "learning.replay_capacity");
  CheckpointHeader legacy = h;
  legacy.training.reset();
  const std::vector<FingerprintField> g = CompatibilityFingerprint(legacy, CheckpointUse::kResume);
  ASSERT_EQ(g.size(), 9u);
  EXPECT_EQ(g.back().key, "learning");
  EXPECT_EQ(g.back().value, "not recorded");
}

}  // namespace
}  // namespace swarm::learner
