// The config schema (core/config/run_schema.hpp) covers every field: each struct member is
// declared in its VisitFields, and a config with every field changed from its default dumps and
// reads back field for field (so no field can be read but not written, or written but not read).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/config/run_schema.hpp"
#include "idl/files/config_loader.hpp"

namespace swarm::runfiles {
namespace {

namespace cfg = core::config;

// --- Every member of every struct is in the schema --------------------------------------------

template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};

// Converts to any member type (declaration only: used in unevaluated brace-initialisation).
struct AnyMember {
  template <typename T>
  requires(!IsOptional<T>::value)  // std::optional converts from it by its own constructor
  operator T() const;
};

template <typename T, typename... A>
concept BraceInitializable = requires {
  T{std::declval<A>()...};
};

// Number of members of the aggregate T: the most initialisers T{...} accepts.
template <typename T, typename... A>
constexpr std::size_t MemberCount() {
  if constexpr (BraceInitializable<T, A..., AnyMember>) {
    return MemberCount<T, A..., AnyMember>();
  } else {
    return sizeof...(A);
  }
}

// Counts the fields one VisitFields declares (not those of nested structs).
struct FieldCounter {
  std::size_t n{0};
  template <typename T>
  void Field(const T&, const cfg::FieldInfo&) {
    ++n;
  }
  template <typename E, typename Spec>
  void Enum(const E&, const cfg::FieldInfo&, const Spec&) {
    ++n;
  }
  template <typename S>
  void Struct(const S&, const cfg::FieldInfo&) {
    ++n;
  }
  template <typename S>
  void StructList(const S&, const cfg::FieldInfo&) {
    ++n;
  }
};

template <typename S>
void ExpectEveryMemberDeclared(const char* name) {
  const S value{};
  FieldCounter counter;
  cfg::VisitFields(value, counter);
  EXPECT_EQ(counter.n, MemberCount<S>()) << name << ": a member is missing from its VisitFields";
}

TEST(ConfigSchemaTest, EveryStructMemberIsDeclared) {
  ExpectEveryMemberDeclared<cfg::ArenaConfig>("ArenaConfig");
  ExpectEveryMemberDeclared<cfg::RobotConfig>("RobotConfig");
  ExpectEveryMemberDeclared<cfg::FormationConfig>("FormationConfig");
  ExpectEveryMemberDeclared<cfg::ObstaclesConfig>("ObstaclesConfig");
  ExpectEveryMemberDeclared<cfg::StaticBoxConfig>("StaticBoxConfig");
  ExpectEveryMemberDeclared<cfg::RewardConfig>("RewardConfig");
  ExpectEveryMemberDeclared<cfg::ActionSetConfig>("ActionSetConfig");
  ExpectEveryMemberDeclared<cfg::ScriptedPolicyConfig>("ScriptedPolicyConfig");
  ExpectEveryMemberDeclared<cfg::OrcaPolicyConfig>("OrcaPolicyConfig");
  ExpectEveryMemberDeclared<cfg::LookaheadPlannerConfig>("LookaheadPlannerConfig");
  ExpectEveryMemberDeclared<core::control::UnicycleLimits>("UnicycleLimits");
  ExpectEveryMemberDeclared<core::control::ConsensusGains>("ConsensusGains");
  ExpectEveryMemberDeclared<cfg::ScenarioConfig>("ScenarioConfig");
  ExpectEveryMemberDeclared<cfg::LearningConfig>("LearningConfig");
  ExpectEveryMemberDeclared<cfg::RunSettings>("RunSettings");
  ExpectEveryMemberDeclared<cfg::RuntimeConfig>("RuntimeConfig");
  ExpectEveryMemberDeclared<cfg::SecurityConfig>("SecurityConfig");
  ExpectEveryMemberDeclared<cfg::RunConfig>("RunConfig");
}

// --- Every field survives a dump and a read ---------------------------------------------------

std::string Exact(double x) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// Writes every leaf as "path=value" (doubles exactly), one line each.
class Flattener {
 public:
  Flattener(std::string prefix, std::set<std::string>* lines)
      : prefix_(std::move(prefix)), lines_(lines) {}

  template <typename T>
  void Field(const T& x, const cfg::FieldInfo& f) {
    lines_->insert(prefix_ + f.key + "=" + Text(x));
  }
  template <typename E>
  void Enum(const E& x, const cfg::FieldInfo& f, const cfg::EnumSpec<E>& spec) {
    lines_->insert(prefix_ + f.key + "=" + std::string(spec.name(x)));
  }
  template <typename S>
  void Struct(const S& s, const cfg::FieldInfo& f) {
    Flattener inner(prefix_ + f.key + ".", lines_);
    cfg::VisitFields(s, inner);
  }
  template <typename S>
  void StructList(const std::vector<S>& list, const cfg::FieldInfo& f) {
    lines_->insert(prefix_ + f.key + ".size=" + std::to_string(list.size()));
    for (std::size_t i = 0; i < list.size(); ++i) {
      Flattener inner(prefix_ + f.key + "[" + std::to_string(i) + "].", lines_);
      cfg::VisitFields(list[i], inner);
    }
  }

 private:
  template <typename T>
  static std::string Text(const T& x) {
    if constexpr (std::is_same_v<T, double>) {
      return Exact(x);
    } else if constexpr (std::is_same_v<T, bool> || std::is_integral_v<T>) {
      return std::to_string(x);
    } else if constexpr (std::is_same_v<T, std::string>) {
      return x;
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d>) {
      return Exact(x.x()) + "," + Exact(x.y());
    } else if constexpr (std::is_same_v<T, std::optional<int>>) {
      return x ? std::to_string(*x) : "auto";
    } else {
      std::string out = "[";
      for (const auto& e : x) out += Text(e) + ";";
      return out + "]";
    }
  }

  std::string prefix_;
  std::set<std::string>* lines_;
};

std::set<std::string> Flatten(const cfg::RunConfig& c) {
  std::set<std::string> lines;
  Flattener f("", &lines);
  cfg::VisitFields(c, f);
  return lines;
}

// Changes every leaf from its value, each by a different amount (k counts the leaves), and
// gives every list of structs two changed entries.
class Perturber {
 public:
  explicit Perturber(int* k) : k_(k) {}

  template <typename T>
  void Field(T& x, const cfg::FieldInfo&) {
    const int k = ++*k_;
    if constexpr (std::is_same_v<T, double>) {
      x += 0.1 * k + 1e-9;
    } else if constexpr (std::is_same_v<T, bool>) {
      x = !x;
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      x = std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(k);
    } else if constexpr (std::is_integral_v<T>) {
      x += static_cast<T>(k);
    } else if constexpr (std::is_same_v<T, std::string>) {
      x.append(1, '_').append(std::to_string(k));
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d>) {
      x += Eigen::Vector2d(0.25 * k, -0.5 * k);
    } else if constexpr (std::is_same_v<T, std::optional<int>>) {
      x = x ? std::nullopt : std::optional<int>(k % 231);
    } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
      x.push_back({0.0, 1.5 * k});
      x.push_back({2.5, 0.0});
    } else {
      x.push_back(static_cast<typename T::value_type>(k));
    }
  }
  template <typename E>
  void Enum(E& x, const cfg::FieldInfo&, const cfg::EnumSpec<E>& spec) {
    ++*k_;
    const auto at = std::find(spec.values.begin(), spec.values.end(), x);
    x = (at + 1 == spec.values.end()) ? spec.values.front() : *(at + 1);
  }
  template <typename S>
  void Struct(S& s, const cfg::FieldInfo&) {
    cfg::VisitFields(s, *this);
  }
  template <typename S>
  void StructList(std::vector<S>& list, const cfg::FieldInfo&) {
    for (int i = 0; i < 2; ++i) {
      S entry{};
      cfg::VisitFields(entry, *this);
      list.push_back(entry);
    }
  }

 private:
  int* k_;
};

TEST(ConfigSchemaTest, EveryFieldChangedFromItsDefaultSurvivesDumpAndRead) {
  cfg::RunConfig changed;
  int leaves = 0;
  Perturber perturb(&leaves);
  cfg::VisitFields(changed, perturb);
  EXPECT_GT(leaves, 100);

  // Every leaf of the defaults was changed.
  const std::set<std::string> defaults = Flatten(cfg::RunConfig{});
  const std::set<std::string> expected = Flatten(changed);
  for (const std::string& line : defaults) {
    if (line.find(".size=") == std::string::npos) {
      EXPECT_EQ(expected.count(line), 0u) << "not changed: " << line;
    }
  }

  // ReadRunConfig: keys and types only (the changed values need not pass Validate).
  const std::string dumped = DumpRunConfig(changed);
  const cfg::RunConfig back = ReadRunConfig(dumped, "dumped.yaml");
  const std::set<std::string> got = Flatten(back);
  for (const std::string& line : expected) EXPECT_EQ(got.count(line), 1u) << "lost: " << line;
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_EQ(DumpRunConfig(back), dumped);
}

// Adds an unknown key to every mapping below `node` (one at a time) and expects ReadRunConfig of
// the whole `root` to refuse it, naming its path.
void ExpectUnknownKeysRefused(const YAML::Node& root, YAML::Node node, const std::string& path,
                              int* mappings) {
  if (node.IsMap()) {
    ++*mappings;
    node["no_such_key"] = 1;
    YAML::Emitter e;
    e << root;
    const std::string field = path.empty() ? "no_such_key" : path + ".no_such_key";
    try {
      ReadRunConfig(e.c_str(), "x.yaml");
      ADD_FAILURE() << "accepted " << field;
    } catch (const ConfigError& error) {
      EXPECT_EQ(error.Field(), field) << error.what();
      EXPECT_EQ(error.Message(), "unknown field") << error.what();
    }
    node.remove("no_such_key");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      ExpectUnknownKeysRefused(root, kv.second, path.empty() ? key : path + "." + key, mappings);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      ExpectUnknownKeysRefused(root, node[i], path + "[" + std::to_string(i) + "]", mappings);
    }
  }
}

TEST(ConfigSchemaTest, EveryMappingRefusesAnUnknownKey) {
  // One entry in every list of mappings, so that every mapping of the schema is present.
  const YAML::Node root = YAML::Load(DumpRunConfig(ReadRunConfig(
      "scenario: {formations: [{robots: [{}]}], obstacle_mix: [{}], static_boxes: [{}],\n"
      "           generator: {patterns: [{}], shapes: [{}]}}\n"
      "hosts: {machines: [{name: h1, address: 10.0.0.1}]}\n",
      "x.yaml")));
  int mappings = 0;
  ExpectUnknownKeysRefused(root, root, "", &mappings);
  // The root, scenario and its 8 sub-mappings (arena, unicycle, consensus, reward, actions,
  // scripted, orca, lookahead), a formation, a robot, obstacles, a mix entry, a box, the
  // generator with a pattern and a shape entry, run, learning and its threat_gate,
  // safety_shield, shield_anneal and epistemic_gate, runtime, security, deployment, hosts and a
  // host.
  EXPECT_EQ(mappings, 29);
}

TEST(ConfigSchemaTest, AMisspeltKeyGetsTheNearestKnownOne) {
  try {
    ReadRunConfig("scenario: {formations: [{robots: [{}]}], max_stpes: 10}\n", "x.yaml");
    ADD_FAILURE() << "accepted scenario.max_stpes";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.Field(), "scenario.max_stpes") << error.what();
    EXPECT_EQ(error.Message(), "unknown field; did you mean 'max_steps'?") << error.what();
  }
}

}  // namespace
}  // namespace swarm::runfiles
