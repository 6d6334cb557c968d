#include "learner/checkpoint_fingerprint.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/config/field_info.hpp"
#include "learner/checkpoint_error.hpp"

namespace swarm::learner {

namespace fs = std::filesystem;

namespace {

bool Needed(Match match, CheckpointUse use) {
  return match == Match::kModel || (match == Match::kTraining && use == CheckpointUse::kResume);
}

template <typename T>
std::string Text(const T& x) {
  if constexpr (std::is_same_v<T, bool>) {
    return x ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return "'" + x + "'";
  } else if constexpr (std::is_floating_point_v<T>) {
    return core::config::FormatNumber(x);
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(x);
  } else {
    std::string out;
    for (const auto& e : x) out += (out.empty() ? "" : ", ") + Text(e);
    return "[" + out + "]";
  }
}

// Collects the needed fields of a header as text. A HeaderField decides whether it and all that
// is nested in it are needed; nested fields (StateField, or the config schema's FieldInfo of the
// gate and the shield) only add their key to the path.
class FingerprintBuilder {
 public:
  explicit FingerprintBuilder(CheckpointUse use) : use_(use) {}

  template <typename T, typename F>
  void Field(const T& x, const F& f) {
    const Enter enter(this, f);
    if (Needed(match_, use_)) fields_.push_back({path_, Text(x)});
  }
  // The config schema (the gate and the shield) passes its FieldInfo braced.
  template <typename T>
  void Field(const T& x, const core::config::FieldInfo& f) {
    Field<T, core::config::FieldInfo>(x, f);
  }
  template <typename S, typename F>
  void Struct(const S& s, const F& f) {
    const Enter enter(this, f);
    VisitFields(s, *this);
  }
  template <typename S, typename F>
  void Optional(const std::optional<S>& x, const F& f) {
    const Enter enter(this, f);
    if (x) {
      VisitFields(*x, *this);
    } else if (Needed(match_, use_)) {
      fields_.push_back({path_, "not recorded"});
    }
  }

  std::vector<FingerprintField> Take() { return std::move(fields_); }

 private:
  // The key (and, for a header field, the Match) of the field being visited, while in scope.
  class Enter {
   public:
    template <typename F>
    Enter(FingerprintBuilder* b, const F& f) : b_(b), path_(b->path_), match_(b->match_) {
      if constexpr (std::is_same_v<F, HeaderField>) b_->match_ = f.match;
      b_->path_ = path_.empty() ? std::string(f.key) : path_ + "." + f.key;
    }
    ~Enter() {
      b_->path_ = path_;
      b_->match_ = match_;
    }
    Enter(const Enter&) = delete;
    Enter& operator=(const Enter&) = delete;

   private:
    FingerprintBuilder* b_;
    std::string path_;
    Match match_;
  };

  CheckpointUse use_;
  Match match_{Match::kRecorded};
  std::string path_;
  std::vector<FingerprintField> fields_;
};

// Throws naming the first field in which `trained` and `run` differ (both of one declaration).
void ThrowOnDifference(const std::vector<FingerprintField>& trained,
                       const std::vector<FingerprintField>& run, CheckpointUse use,
                       const fs::path& file) {
  for (std::size_t i = 0; i < trained.size() && i < run.size(); ++i) {
    if (trained[i] == run[i]) continue;
    throw CheckpointError(file.string() + ": was trained with " + trained[i].key + " = " +
                          trained[i].value + "; the run's config gives " + run[i].value +
                          (use == CheckpointUse::kResume
                               ? " (a resume must keep what the models were trained with)"
                               : " (the models only fit runs with the same value)"));
  }
}

}  // namespace

std::vector<FingerprintField> CompatibilityFingerprint(const CheckpointHeader& header,
                                                       CheckpointUse use) {
  FingerprintBuilder builder(use);
  VisitFields(header, builder);
  return builder.Take();
}

void CheckCompatible(const CheckpointHeader& header, const core::config::RunConfig& config,
                     const fs::path& file) {
  ThrowOnDifference(CompatibilityFingerprint(header, CheckpointUse::kEvaluate),
                    CompatibilityFingerprint(MakeHeader(config, 0), CheckpointUse::kEvaluate),
                    CheckpointUse::kEvaluate, file);
}

void CheckResumable(const CheckpointHeader& header, const core::config::RunConfig& config,
                    const fs::path& file) {
  if (!header.training) {
    throw CheckpointError(
        file.string() +
        ": written in checkpoint format 1, 2 or 3, which does not record the learning settings a "
        "resume must keep (learning.atoms, v_min, v_max, discount, n_step, prior_*, "
        "hidden_sizes, replay_capacity); finish this run with the build that wrote it, or start "
        "a new run (its policy.ckpt still evaluates with this build)");
  }
  ThrowOnDifference(CompatibilityFingerprint(header, CheckpointUse::kResume),
                    CompatibilityFingerprint(MakeHeader(config, 0), CheckpointUse::kResume),
                    CheckpointUse::kResume, file);
}

}  // namespace swarm::learner
