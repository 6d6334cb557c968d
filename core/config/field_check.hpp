#pragma once
/// Range and size checks of every field from the schema (VisitFields, core/config/*_schema.hpp):
/// numbers finite and in their range, strings and lists within their sizes. Validate() runs
/// these first and adds the cross-field rules by hand.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/config/config_issue.hpp"
#include "core/config/field_info.hpp"

namespace swarm::core::config {

/// A schema visitor that appends one issue per field out of range; paths are prefix + key.
class FieldChecker {
 public:
  FieldChecker(std::string prefix, ConfigIssues* issues)
      : prefix_(std::move(prefix)), issues_(issues) {}

  template <typename T>
  void Field(const T& x, const FieldInfo& f) {
    const std::string path = prefix_ + f.key;
    if constexpr (std::is_same_v<T, double>) {
      Number(x, f.range, false, path);
    } else if constexpr (std::is_same_v<T, bool>) {
      // Any value.
    } else if constexpr (std::is_integral_v<T>) {
      Number(static_cast<double>(x), f.range, true, path);
    } else if constexpr (std::is_same_v<T, std::string>) {
      Size(x.size(), f, path);
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d>) {
      if (!f.range.Contains(x.x()) || !f.range.Contains(x.y())) Issue(path, f.range, false);
    } else if constexpr (std::is_same_v<T, std::optional<int>>) {
      if (x && !f.range.Contains(*x)) {
        issues_->push_back({path, "must be auto or " + RangeText(f.range, true)});
      }
    } else if constexpr (std::is_same_v<T, std::vector<std::vector<double>>>) {
      Size(x.size(), f, path);
      for (std::size_t i = 0; i < x.size(); ++i) Numbers(x[i], f.range, Index(path, i));
    } else {
      static_assert(std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<int>>);
      Size(x.size(), f, path);
      Numbers(x, f.range, path);
    }
  }

  template <typename E, typename Spec>
  void Enum(const E&, const FieldInfo&, const Spec&) {}  // parsing admits known names only

  template <typename S>
  void Struct(const S& s, const FieldInfo& f) {
    FieldChecker inner(prefix_ + f.key + ".", issues_);
    VisitFields(s, inner);
  }

  template <typename S>
  void StructList(const std::vector<S>& list, const FieldInfo& f) {
    const std::string path = prefix_ + f.key;
    Size(list.size(), f, path);
    for (std::size_t i = 0; i < list.size(); ++i) {
      FieldChecker inner(Index(path, i) + ".", issues_);
      VisitFields(list[i], inner);
    }
  }

 private:
  static std::string Index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }
  void Issue(const std::string& path, const Range& range, bool integer) {
    issues_->push_back({path, "must be " + RangeText(range, integer)});
  }
  void Number(double x, const Range& range, bool integer, const std::string& path) {
    if (!range.Contains(x)) Issue(path, range, integer);
  }
  template <typename T>
  void Numbers(const std::vector<T>& xs, const Range& range, const std::string& path) {
    for (std::size_t i = 0; i < xs.size(); ++i) {
      Number(static_cast<double>(xs[i]), range, std::is_integral_v<T>, Index(path, i));
    }
  }
  void Size(std::size_t n, const FieldInfo& f, const std::string& path) {
    if (n < f.min_size) {
      issues_->push_back({path, f.min_size == 1 ? std::string("must not be empty")
                                                : "needs at least " + std::to_string(f.min_size)});
    } else if (n > f.max_size) {
      issues_->push_back({path, "at most " + std::to_string(f.max_size) + " entries"});
    }
  }

  std::string prefix_;
  ConfigIssues* issues_;
};

/// The range and size issues of `value` (a config struct with a VisitFields), paths
/// prefix + key.
template <typename S>
ConfigIssues CheckFields(const S& value, const std::string& prefix) {
  ConfigIssues issues;
  FieldChecker checker(prefix, &issues);
  VisitFields(value, checker);
  return issues;
}

}  // namespace swarm::core::config
