// DumpRunConfig: RunConfig -> YAML by walking the schema (core/config/run_schema.hpp), so every
// field the reader knows is written (DumpRunConfigMarkingDefaults: the same walk, beside the
// file's own YAML, marking what the file left out). Numbers are written as their shortest exact text; vectors,
// number lists, empty lists and the entries of `flow` lists on one line each; strings quoted.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <type_traits>

#include "core/config/run_schema.hpp"
#include "idl/files/config_loader.hpp"

namespace swarm::runfiles {
namespace {

namespace cfg = core::config;

// A schema visitor that emits the fields of one mapping (the caller opens and closes it). When
// marking defaults, it is given the mapping the config file had at the same place (undefined
// when the file had none) and writes "# default" after every value the file left out; it then
// writes block style only, as comments cannot go inside a flow mapping.
class MapWriter {
 public:
  explicit MapWriter(YAML::Emitter* e) : e_(*e) {}
  MapWriter(YAML::Emitter* e, const YAML::Node& source)
      : e_(*e), marking_(true), source_(source) {}

  template <typename T>
  void Field(const T& x, const cfg::FieldInfo& f) {
    e_ << YAML::Key << f.key << YAML::Value;
    Value(x);
    MarkIfDefault(f);
  }

  template <typename E>
  void Enum(const E& x, const cfg::FieldInfo& f, const cfg::EnumSpec<E>& spec) {
    e_ << YAML::Key << f.key << YAML::Value << std::string(spec.name(x));
    MarkIfDefault(f);
  }

  template <typename S>
  void Struct(const S& s, const cfg::FieldInfo& f) {
    e_ << YAML::Key << f.key << YAML::Value;
    Child(Source(f)).Map(s, false);
  }

  template <typename S>
  void StructList(const std::vector<S>& list, const cfg::FieldInfo& f) {
    e_ << YAML::Key << f.key << YAML::Value;
    if (list.empty()) e_ << YAML::Flow;  // "[]" on the key's line
    e_ << YAML::BeginSeq;
    const YAML::Node items = Source(f);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const bool listed = items.IsDefined() && items.IsSequence() && i < items.size();
      Child(listed ? items[i] : YAML::Node(YAML::NodeType::Undefined))
          .Map(list[i], f.flow);
    }
    e_ << YAML::EndSeq;
    if (list.empty()) MarkIfDefault(f);
  }

  template <typename S>
  void Map(const S& s, bool flow) {
    if (flow && !marking_) e_ << YAML::Flow;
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

  // The file's value of `f`, or an undefined node when the file has none there.
  YAML::Node Source(const cfg::FieldInfo& f) const {
    // (A missing key gives a "zombie" node: only IsDefined() may be asked of it.)
    if (!marking_ || !source_.IsDefined() || !source_.IsMap()) {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    const YAML::Node& map = source_;
    return map[f.key];
  }
  MapWriter Child(const YAML::Node& source) const {
    return marking_ ? MapWriter(&e_, source) : MapWriter(&e_);
  }
  void MarkIfDefault(const cfg::FieldInfo& f) {
    if (marking_ && !Source(f).IsDefined()) e_ << YAML::Comment("default");
  }

  YAML::Emitter& e_;
  bool marking_{false};
  YAML::Node source_;
};

}  // namespace

std::string DumpRunConfig(const core::config::RunConfig& config) {
  YAML::Emitter e;
  MapWriter(&e).Map(config, false);
  return std::string(e.c_str()) + "\n";
}

std::string DumpRunConfigMarkingDefaults(const core::config::RunConfig& config,
                                         const std::string& source_yaml) {
  const YAML::Node source = YAML::Load(source_yaml);
  YAML::Emitter e;
  MapWriter(&e, source).Map(config, false);
  return std::string(e.c_str()) + "\n";
}

}  // namespace swarm::runfiles
