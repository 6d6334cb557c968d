#include "idl/policy_wire_fields.hpp"

namespace swarm::wire {

namespace {

std::string Sizes(const std::vector<int>& sizes) {
  std::string out = "{";
  for (std::size_t l = 0; l < sizes.size(); ++l) {
    if (l > 0) out.push_back(' ');
    out.append(std::to_string(sizes[l]));
  }
  out.push_back('}');
  return out;
}

std::optional<std::string> Differs(std::int64_t got, std::int64_t want, const char* what) {
  if (got == want) return std::nullopt;
  return std::to_string(got) + " " + what + ", the run's have " + std::to_string(want);
}

}  // namespace

std::int64_t ParameterCount(const std::vector<int>& sizes) {
  std::int64_t params = 0;
  for (std::size_t l = 1; l < sizes.size(); ++l) {
    params += std::int64_t{sizes[l]} * sizes[l - 1] + sizes[l];
  }
  return params;
}

std::optional<std::string> ShapeProblem(std::string_view key, int x, const RunShape& shape) {
  if (key == "num_actions") return Differs(x, shape.num_actions, "actions");
  if (key == "support.atoms") return Differs(x, shape.atoms, "atoms");
  return std::nullopt;
}

std::optional<std::string> ShapeProblem(std::string_view key, const std::vector<int>& x,
                                        const RunShape& shape) {
  if (key != "network.layer_sizes" || x == shape.layer_sizes) return std::nullopt;
  return "layers " + Sizes(x) + ", the run's network has " + Sizes(shape.layer_sizes);
}

std::optional<std::string> ShapeProblem(std::string_view key, const std::vector<float>& x,
                                        const RunShape& shape) {
  if (key != "network.values") return std::nullopt;
  return Differs(static_cast<std::int64_t>(x.size()), ParameterCount(shape.layer_sizes),
                 "network parameters");
}

std::optional<std::string> ShapeProblem(std::string_view key, const Eigen::MatrixXd& x,
                                        const RunShape& shape) {
  if (key != "precision_cholesky") return std::nullopt;
  return Differs(x.rows(), shape.feature_size, "factor rows (the feature dimension)");
}

std::optional<std::string> ShapeProblem(std::string_view key, const Eigen::VectorXd& x,
                                        const RunShape& shape) {
  if (key != "phi_y") return std::nullopt;
  return Differs(x.size(), shape.feature_size, "values (the feature dimension)");
}

std::optional<std::string> ListShapeProblem(std::string_view key, std::int64_t count,
                                            const RunShape& shape) {
  if (key != "posteriors") return std::nullopt;
  return Differs(count, shape.bayesian ? shape.num_actions : 0, "posteriors");
}

}  // namespace swarm::wire
