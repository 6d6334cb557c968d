#include "core/control/time_to_collision.hpp"

#include <cmath>
#include <limits>

namespace swarm::core::control {

double TimeToCollision(const Eigen::Vector2d& rel, const Eigen::Vector2d& w, double reach) {
  // ||rel + w t||^2 = reach^2  <=>  a t^2 + 2 b t + c = 0.
  const double c = rel.squaredNorm() - reach * reach;
  const double b = rel.dot(w);
  if (c <= 0.0) return b < 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  const double a = w.squaredNorm();
  const double disc = b * b - a * c;
  if (a <= 0.0 || b >= 0.0 || disc < 0.0) return std::numeric_limits<double>::infinity();
  return (-b - std::sqrt(disc)) / a;
}

}  // namespace swarm::core::control
