#pragma once
/// The vocabulary of the config schema: what is declared once for every config
/// field (YAML key, unit, allowed range, list sizes, meaning) and how an enum
/// field is named. The schema itself is one `VisitFields(Struct&, Visitor&)`
/// per config struct (core/config/*_schema.hpp); the parser and dumper
/// (idl/files/), the range checks (field_check.hpp) and the reference
/// (config_reference.hpp, docs/config.md) are visitors over it (MuJoCo's
/// one-table model).
///
/// A visitor V provides, for a field `x` and its FieldInfo `f` (x const or
/// not):
///   v.Field(x, f)             scalars (double, int, std::int64_t,
///   std::uint64_t, bool,
///                             std::string), Eigen::Vector2d,
///                             std::optional<int> ("auto" or an integer),
///                             std::vector<double>, std::vector<int>,
///                             std::vector<std::vector<double>> (rows of
///                             numbers)
///   v.Enum(x, f, spec)        an enum written by name (EnumSpec)
///   v.Struct(x, f)            a nested struct (a YAML mapping)
///   v.StructList(x, f)        a std::vector of structs (a YAML list of
///   mappings)

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace swarm::core::config {

/// Allowed values of a number, or of every element of a list or vector of
/// numbers. Numbers must also be finite. Ignored for bools, strings and enums.
struct Range {
  double min{-std::numeric_limits<double>::infinity()};
  double max{std::numeric_limits<double>::infinity()};
  bool min_open{false};  ///< min itself is excluded
  bool max_open{false};  ///< max itself is excluded

  bool Contains(double x) const;
};

/// Any finite number.
inline constexpr Range Finite() { return {}; }
/// (0, max].
inline constexpr Range Positive(double max = std::numeric_limits<double>::infinity()) {
  return {0.0, max, true, false};
}
/// [min, max].
inline constexpr Range Closed(double min, double max = std::numeric_limits<double>::infinity()) {
  return {min, max, false, false};
}

/// The range as text after "must be ": "finite", "> 0", ">= 0", "in [0, 1)", or
/// for integers "in 1..500". Used in messages and in the reference.
std::string RangeText(const Range& range, bool integer);

/// Shortest decimal text that reads back as the same double ("0.2", "1e-05",
/// "inf").
std::string FormatNumber(double x);

/// What is declared once for one field.
struct FieldInfo {
  const char* key;          ///< YAML key (= the member's name, units in the name where
                            ///< it has one)
  const char* unit;         ///< e.g. "m", "s", "rad"; "" for none
  Range range;              ///< numbers only
  const char* doc;          ///< one line: meaning, and where the default comes from
  std::size_t min_size{0};  ///< strings and lists: fewest characters or entries
  std::size_t max_size{std::numeric_limits<std::size_t>::max()};
  bool required{false};  ///< the key must be present (no default)
  bool flow{false};      ///< lists of structs: the dump writes each entry on one line

  FieldInfo(const char* key_, const char* unit_, Range range_, const char* doc_)
      : key(key_), unit(unit_), range(range_), doc(doc_) {}
  FieldInfo Sizes(std::size_t min, std::size_t max) const;
  FieldInfo NonEmpty() const { return Sizes(1, max_size); }
  FieldInfo Required() const;
  FieldInfo Flow() const;
};

/// Field without unit or range (bools, strings, enums, mappings).
inline FieldInfo Plain(const char* key, const char* doc) { return {key, "", Finite(), doc}; }

/// How an enum is written: by name, one of `values`.
template <typename E>
struct EnumSpec {
  std::optional<E> (*from_name)(std::string_view);
  std::string_view (*name)(E);
  std::span<const E> values;  ///< every value, in the order the reference lists them

  /// "a, b, c" (for messages and the reference).
  std::string Names() const {
    std::string out;
    for (E e : values) out += (out.empty() ? "" : ", ") + std::string(name(e));
    return out;
  }
};

}  // namespace swarm::core::config
