#include "core/config/field_info.hpp"

#include <charconv>
#include <cmath>

namespace swarm::core::config {

bool Range::Contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above = min_open ? x > min : x >= min;
  const bool below = max_open ? x < max : x <= max;
  return above && below;
}

std::string FormatNumber(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == std::floor(x) && std::abs(x) < 1e15) {
    return std::to_string(static_cast<long long>(x));
  }
  char buf[32];
  const std::to_chars_result res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string RangeText(const Range& r, bool integer) {
  const bool low = std::isfinite(r.min);
  const bool high = std::isfinite(r.max);
  if (!low && !high) return "finite";
  if (!high) return std::string(r.min_open ? "> " : ">= ") + FormatNumber(r.min);
  if (!low) return std::string(r.max_open ? "< " : "<= ") + FormatNumber(r.max);
  if (integer && !r.min_open && !r.max_open) {
    return "in " + FormatNumber(r.min) + ".." + FormatNumber(r.max);
  }
  return std::string("in ") + (r.min_open ? "(" : "[") + FormatNumber(r.min) + ", " +
         FormatNumber(r.max) + (r.max_open ? ")" : "]");
}

FieldInfo FieldInfo::Sizes(std::size_t min, std::size_t max) const {
  FieldInfo f = *this;
  f.min_size = min;
  f.max_size = max;
  return f;
}

FieldInfo FieldInfo::Required() const {
  FieldInfo f = *this;
  f.required = true;
  return f;
}

FieldInfo FieldInfo::Flow() const {
  FieldInfo f = *this;
  f.flow = true;
  return f;
}

}  // namespace swarm::core::config
