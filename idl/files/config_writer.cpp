// DumpRunConfig: RunConfig -> YAML by walking the schema (core/config/run_schema.hpp), so every
// field the reader knows is written. Numbers are written as their shortest exact text; vectors,
// number lists, empty lists and the entries of `flow` lists on one line each; strings quoted.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <type_traits>

#include "core/config/run_schema.hpp"
#include "idl/files/config_loader.hpp"

namespace swarm::runfiles {
namespace {

namespace cfg = core::config;

// A schema visitor that emits the fields of one mapping (the caller opens and closes it).
class MapWriter {
 public:
  explicit MapWriter(YAML::Emitter* e) : e_(*e) {}

  template <typename T>
  void Field(const T& x, const cfg::FieldInfo& f) {
    e_ << YAML::Key << f.key << YAML::Value;
    Value(x);
  }

  template <typename E>
  void Enum(const E& x, const cfg::FieldInfo& f, const cfg::EnumSpec<E>& spec) {
    e_ << YAML::Key << f.key << YAML::Value << std::string(spec.name(x));
  }

  template <typename S>
  void Struct(const S& s, const cfg::FieldInfo& f) {
    e_ << YAML::Key << f.key << YAML::Value;
    Map(s, false);
  }

  template <typename S>
  void StructList(const std::vector<S>& list, const cfg::FieldInfo& f) {
    e_ << YAML::Key << f.key << YAML::Value;
    if (list.empty()) e_ << YAML::Flow;  // "[]" on the key's line
    e_ << YAML::BeginSeq;
    for (const S& s : list) Map(s, f.flow);
    e_ << YAML::EndSeq;
  }

  template <typename S>
  void Map(const S& s, bool flow) {
    if (flow) e_ << YAML::Flow;
    e_ << YAML::BeginMap;
    cfg::VisitFields(s, *this);
    e_ << YAML::EndMap;
  }

 private:
  template <typename T>
  void Value(const T& x) {
    if constexpr (std::is_same_v<T, double>) {
      e_ << cfg::FormatNumber(x);
    } else if constexpr (std::is_same_v<T, bool>) {
      e_ << x;
    } else if constexpr (std::is_integral_v<T>) {
      e_ << std::to_string(x);
    } else if constexpr (std::is_same_v<T, std::string>) {
      e_ << YAML::DoubleQuoted << x;
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d>) {
      e_ << YAML::Flow << YAML::BeginSeq << cfg::FormatNumber(x.x()) << cfg::FormatNumber(x.y())
         << YAML::EndSeq;
    } else if constexpr (std::is_same_v<T, std::optional<int>>) {
      e_ << (x ? std::to_string(*x) : std::string("auto"));
    } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
      if (x.empty()) e_ << YAML::Flow;  // "[]" on the key's line
      e_ << YAML::BeginSeq;
      for (const std::vector<double>& row : x) Value(row);
      e_ << YAML::EndSeq;
    } else {
      e_ << YAML::Flow << YAML::BeginSeq;
      for (const auto& v : x) Value(v);
      e_ << YAML::EndSeq;
    }
  }

  YAML::Emitter& e_;
};

}  // namespace

std::string DumpRunConfig(const core::config::RunConfig& config) {
  YAML::Emitter e;
  MapWriter(&e).Map(config, false);
  return std::string(e.c_str()) + "\n";
}

}  // namespace swarm::runfiles
