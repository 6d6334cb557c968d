#pragma once
/// The boundary check of every environment's SetStateVector (the state as a flat vector of
/// doubles in the order of the environment's kStateFields, used by generic replay tools).

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace swarm::core::envs {

/// Throws std::invalid_argument naming `env` unless v has `dim` entries.
inline void CheckStateSize(const Eigen::Ref<const Eigen::VectorXd>& v, int dim, const char* env) {
  if (v.size() != dim) {
    throw std::invalid_argument(std::string(env) + ": the state has " + std::to_string(dim) +
                                " entries, got " + std::to_string(v.size()));
  }
}

}  // namespace swarm::core::envs
