// ReadRunConfig: strict YAML -> RunConfig by walking the schema (core/config/run_schema.hpp).
// Every mapping is read by a MapReader that records the keys the schema asked for, so Finish()
// rejects the unknown ones; every value is checked for its type.
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdint>
#include <optional>
#include <set>
#include <type_traits>
#include <utility>
#include <vector>

#include "cli/suggest.hpp"
#include "core/config/run_schema.hpp"
#include "idl/files/config_loader.hpp"

namespace swarm::runfiles {
namespace {

namespace cfg = core::config;

std::string Indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// Reads one YAML value of each kind the schema has, failing with the field's path.
class ValueReader {
 public:
  explicit ValueReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw ConfigError(file_, field, message);
  }

  double Number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be a number");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(path, "must be a number, got '" + n.Scalar() + "'");
    }
  }
  long long Integer(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be an integer");
    try {
      return n.as<long long>();
    } catch (const YAML::Exception&) {
      Fail(path, "must be an integer, got '" + n.Scalar() + "'");
    }
  }
  int Int(const YAML::Node& n, const std::string& path) const {
    const long long v = Integer(n, path);
    if (v < -2147483647LL || v > 2147483647LL) Fail(path, "integer out of range");
    return static_cast<int>(v);
  }
  // Decimal digits only, the whole std::uint64_t range (a seed the command line accepts).
  std::uint64_t Unsigned(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be an integer");
    const std::string& s = n.Scalar();
    if (!s.empty() && s.front() == '-') Fail(path, "must be >= 0");
    std::uint64_t v = 0;
    const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
      Fail(path, "must be an integer from 0 to 2^64 - 1, got '" + s + "'");
    }
    return v;
  }
  bool Bool(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(path, "must be true or false, got '" + n.Scalar() + "'");
    }
  }
  std::string String(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) Fail(path, "must be a string");
    return n.Scalar();
  }
  Eigen::Vector2d Vec2(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() != 2) Fail(path, "must be a list of two numbers [x, y]");
    return {Number(n[0], path + "[0]"), Number(n[1], path + "[1]")};
  }
  std::optional<int> AutoOrInt(const YAML::Node& n, const std::string& path) const {
    if (n.IsScalar() && n.Scalar() == "auto") return std::nullopt;
    if (!n.IsScalar()) Fail(path, "must be auto or an integer");
    try {
      return n.as<int>();
    } catch (const YAML::Exception&) {
      Fail(path, "must be auto or an integer, got '" + n.Scalar() + "'");
    }
  }
  template <typename T>
  std::vector<T> List(const YAML::Node& n, const std::string& path) const {
    constexpr bool kInts = std::is_same_v<T, int>;
    if (!n.IsSequence())
      Fail(path, kInts ? "must be a list of integers" : "must be a list of numbers");
    std::vector<T> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if constexpr (kInts) {
        out.push_back(Int(n[i], Indexed(path, i)));
      } else {
        out.push_back(Number(n[i], Indexed(path, i)));
      }
    }
    return out;
  }
  std::vector<std::vector<double>> Rows(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence()) Fail(path, "must be a list of rows (lists of numbers)");
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(List<double>(n[i], Indexed(path, i)));
    return out;
  }

 private:
  std::string file_;
};

// A schema visitor over one YAML mapping: each visited field is read if its key is present
// (else it keeps its default, or fails when required).
class MapReader {
 public:
  MapReader(const ValueReader& values, const YAML::Node& node, std::string path)
      : values_(values), node_(node), path_(std::move(path)) {
    if (!node_.IsMap()) values_.Fail(path_.empty() ? "(top level)" : path_, "must be a mapping");
  }

  template <typename T>
  void Field(T& x, const cfg::FieldInfo& f) {
    const std::optional<YAML::Node> n = Get(f);
    if (!n) return;
    const std::string path = Path(f.key);
    if constexpr (std::is_same_v<T, double>) {
      x = values_.Number(*n, path);
    } else if constexpr (std::is_same_v<T, bool>) {
      x = values_.Bool(*n, path);
    } else if constexpr (std::is_same_v<T, int>) {
      x = values_.Int(*n, path);
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      x = values_.Integer(*n, path);
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      x = values_.Unsigned(*n, path);
    } else if constexpr (std::is_same_v<T, std::string>) {
      x = values_.String(*n, path);
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d>) {
      x = values_.Vec2(*n, path);
    } else if constexpr (std::is_same_v<T, std::optional<int>>) {
      x = values_.AutoOrInt(*n, path);
    } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
      x = values_.Rows(*n, path);
    } else {
      x = values_.List<typename T::value_type>(*n, path);
    }
  }

  template <typename E>
  void Enum(E& x, const cfg::FieldInfo& f, const cfg::EnumSpec<E>& spec) {
    const std::optional<YAML::Node> n = Get(f);
    if (!n) return;
    const std::string path = Path(f.key);
    const std::string name = values_.String(*n, path);
    const std::optional<E> e = spec.from_name(name);
    if (!e)
      values_.Fail(path, "unknown value '" + name + "' (expected one of " + spec.Names() + ")");
    x = *e;
  }

  template <typename S>
  void Struct(S& s, const cfg::FieldInfo& f) {
    if (const std::optional<YAML::Node> n = Get(f)) s = Read<S>(*n, Path(f.key));
  }

  template <typename S>
  void StructList(std::vector<S>& list, const cfg::FieldInfo& f) {
    const std::optional<YAML::Node> n = Get(f);
    if (!n) return;
    const std::string path = Path(f.key);
    if (!n->IsSequence()) values_.Fail(path, "must be a list of mappings");
    list.clear();
    for (std::size_t i = 0; i < n->size(); ++i) list.push_back(Read<S>((*n)[i], Indexed(path, i)));
  }

  // A whole struct from `node`: its defaults, overwritten by the keys present.
  template <typename S>
  S Read(const YAML::Node& node, const std::string& path) const {
    S s{};
    MapReader reader(values_, node, path);
    cfg::VisitFields(s, reader);
    reader.Finish();
    return s;
  }

  // Rejects keys that the schema did not ask for, naming the nearest known key of this mapping
  // when the unknown one looks like a typo of it (cli/suggest.hpp, as for options).
  void Finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (used_.count(key)) continue;
      const std::optional<std::string> near =
          cli::Closest(key, std::vector<std::string>(used_.begin(), used_.end()));
      values_.Fail(Path(key),
                   near ? "unknown field; did you mean '" + *near + "'?" : "unknown field");
    }
  }

 private:
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  // The value of `f.key` if present (and marks the key known).
  std::optional<YAML::Node> Get(const cfg::FieldInfo& f) {
    used_.insert(f.key);
    const YAML::Node child = node_[f.key];
    if (child.IsDefined()) return child;
    if (f.required) values_.Fail(Path(f.key), "missing required field");
    return std::nullopt;
  }

  const ValueReader& values_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> used_;
};

}  // namespace

core::config::RunConfig ReadRunConfig(const std::string& yaml_text, const std::string& file) {
  const ValueReader values(file);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "", std::string("invalid YAML: ") + e.what());
  }
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(file, "", "file is empty");
  try {
    core::config::RunConfig config;
    MapReader reader(values, root, "");
    cfg::VisitFields(config, reader);
    reader.Finish();
    return config;
  } catch (const YAML::Exception& e) {
    throw ConfigError(file, "", std::string("invalid YAML: ") + e.what());
  }
}

}  // namespace swarm::runfiles
