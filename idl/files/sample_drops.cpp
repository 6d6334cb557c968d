#include "idl/files/sample_drops.hpp"

#include <string>

namespace swarm::runfiles {

namespace {

constexpr std::array<std::string_view, kDropReasonCount> kNames = {
    "shape", "range", "non_finite", "not_positive_definite", "prior", "foreign"};
static_assert(static_cast<std::size_t>(DropReason::kForeign) + 1 == kDropReasonCount,
              "kNames lists every DropReason");

}  // namespace

std::string_view DropReasonName(DropReason reason) {
  return kNames[static_cast<std::size_t>(reason)];
}

std::uint64_t DropCounts::Total() const {
  std::uint64_t total = 0;
  for (std::uint64_t n : by_reason) total += n;
  return total;
}

DropCounts& DropCounts::operator+=(const DropCounts& other) {
  for (std::size_t r = 0; r < kDropReasonCount; ++r) by_reason[r] += other.by_reason[r];
  return *this;
}

DropCounts DropCounts::Since(const DropCounts& earlier) const {
  DropCounts delta;
  for (std::size_t r = 0; r < kDropReasonCount; ++r) {
    delta.by_reason[r] = by_reason[r] - earlier.by_reason[r];
  }
  return delta;
}

nlohmann::json DropCountsToJson(const DropCounts& counts) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t r = 0; r < kDropReasonCount; ++r) {
    j[std::string(kNames[r])] = counts.by_reason[r];
  }
  return j;
}

DropCounts DropCountsFromJson(const nlohmann::json& j) {
  DropCounts counts;
  for (std::size_t r = 0; r < kDropReasonCount; ++r) {
    const std::string name(kNames[r]);
    if (j.contains(name)) counts.by_reason[r] = j.at(name).get<std::uint64_t>();
  }
  return counts;
}

}  // namespace swarm::runfiles
