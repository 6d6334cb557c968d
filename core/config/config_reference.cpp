#include "core/config/config_reference.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include "core/config/run_schema.hpp"

namespace swarm::core::config {
namespace {

std::string Code(const std::string& text) { return "`" + text + "`"; }

// "[a, b, c]" of numbers.
template <typename T>
std::string ListText(const std::vector<T>& xs) {
  std::string out = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) {
    out += (i ? ", " : "") + FormatNumber(static_cast<double>(xs[i]));
  }
  return out + "]";
}

// RangeText without its "in " ("1..500", "(0, 1]"): the column says what it is.
std::string RangeColumn(const Range& range, bool integer) {
  const std::string text = RangeText(range, integer);
  return text.rfind("in ", 0) == 0 ? text.substr(3) : text;
}

std::string SizeText(const FieldInfo& f) {
  const bool unbounded = f.max_size == std::numeric_limits<std::size_t>::max();
  if (f.min_size == 0 && unbounded) return "";
  if (f.min_size == 1 && unbounded) return "not empty";
  if (unbounded) return "at least " + std::to_string(f.min_size) + " entries";
  return std::to_string(f.min_size) + ".." + std::to_string(f.max_size) + " entries";
}

// Joins the non-empty parts with "; ".
std::string Join(const std::string& a, const std::string& b) {
  return a.empty() ? b : b.empty() ? a : a + "; " + b;
}

// A schema visitor that writes one table row per field, keys prefixed by the path of the
// enclosing mappings (list entries as "[]").
class RowWriter {
 public:
  RowWriter(std::string prefix, std::string* out) : prefix_(std::move(prefix)), out_(out) {}

  template <typename T>
  void Field(const T& x, const FieldInfo& f) {
    if constexpr (std::is_same_v<T, double>) {
      Row(f, "number", RangeColumn(f.range, false), Code(FormatNumber(x)));
    } else if constexpr (std::is_same_v<T, bool>) {
      Row(f, "bool", "", Code(x ? "true" : "false"));
    } else if constexpr (std::is_integral_v<T>) {
      Row(f, "integer", RangeColumn(f.range, true), Code(std::to_string(x)));
    } else if constexpr (std::is_same_v<T, std::string>) {
      Row(f, "string", SizeText(f), Code(x));
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d>) {
      Row(f, "[x, y]", "each " + RangeColumn(f.range, false),
          Code("[" + FormatNumber(x.x()) + ", " + FormatNumber(x.y()) + "]"));
    } else if constexpr (std::is_same_v<T, std::optional<int>>) {
      Row(f, "auto or integer", "auto or " + RangeColumn(f.range, true),
          Code(x ? std::to_string(*x) : "auto"));
    } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
      Row(f, "list of lists of numbers", Join("each " + RangeColumn(f.range, false), SizeText(f)),
          Code(x.empty() ? "[]" : "(rows)"));
    } else {
      constexpr bool kInts = std::is_same_v<T, std::vector<int>>;
      Row(f, kInts ? "list of integers" : "list of numbers",
          Join("each " + RangeColumn(f.range, kInts), SizeText(f)), Code(ListText(x)));
    }
  }

  template <typename E>
  void Enum(const E& x, const FieldInfo& f, const EnumSpec<E>& spec) {
    Row(f, "one of: " + spec.Names(), "", Code(std::string(spec.name(x))));
  }

  template <typename S>
  void Struct(const S& s, const FieldInfo& f) {
    Row(f, "mapping", "", f.required ? "required" : "");
    RowWriter inner(prefix_ + f.key + ".", out_);
    VisitFields(s, inner);
  }

  template <typename S>
  void StructList(const std::vector<S>& list, const FieldInfo& f) {
    Row(f, "list of mappings", SizeText(f),
        f.required ? "required" : Code(list.empty() ? "[]" : "(entries)"));
    RowWriter inner(prefix_ + f.key + "[].", out_);
    const S entry{};  // the defaults of an entry
    VisitFields(entry, inner);
  }

 private:
  void Row(const FieldInfo& f, const std::string& type, const std::string& range,
           const std::string& default_text) {
    *out_ += "| " + Code(prefix_ + f.key) + " | " + type + " | " + f.unit + " | " + range + " | " +
             default_text + " | " + f.doc + " |\n";
  }

  std::string prefix_;
  std::string* out_;
};

// A schema visitor over RunConfig: one section (heading and table) per top-level mapping.
class SectionWriter {
 public:
  explicit SectionWriter(std::string* out) : out_(out) {}

  template <typename S>
  void Struct(const S& s, const FieldInfo& f) {
    *out_ += std::string("\n## ") + f.key + "\n\n" + f.doc + (f.required ? " (required)" : "") +
             ".\n\n| key | type | unit | range | default | meaning |\n"
             "| --- | --- | --- | --- | --- | --- |\n";
    RowWriter rows("", out_);
    VisitFields(s, rows);
  }

 private:
  std::string* out_;
};

}  // namespace

std::string ConfigReferenceMarkdown() {
  std::string out =
      "# Run config reference\n\n"
      "Generated from the config schema (`core/config/*_schema.hpp`); do not edit by hand.\n"
      "Regenerate with `build/bin/swarm config-reference > docs/config.md`; the test\n"
      "`ConfigReferenceTest.DocsMatchTheSchema` fails while this file differs from the schema.\n\n"
      "A run config is one YAML file with the sections below. A key that is left out takes its\n"
      "default; an unknown key, a value of the wrong type and a value outside its range are\n"
      "refused (exit 2, naming the key). Keys are given relative to their section; `[]` stands\n"
      "for every entry of a list. Ranges apply to numbers (which must also be finite) and to\n"
      "every element of a list of numbers.\n";
  SectionWriter sections(&out);
  const RunConfig defaults;
  VisitFields(defaults, sections);
  return out;
}

}  // namespace swarm::core::config
