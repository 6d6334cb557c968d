// Fits y = 2 x0 - 3 x1 + 0.5 + noise with the installed BNL posterior (core/math/bayes_linreg)
// on 500 seeded samples and prints the posterior mean weights, the expected noise variance and
// the epistemic variance at one point, one "name value" pair per line.
#include <Eigen/Core>
#include <cstdio>
#include <random>

#include "core/math/bayes_linreg.hpp"
#include "core/math/rng.hpp"

int main() {
  namespace math = swarm::core::math;
  math::BayesLinReg model(math::BayesLinRegConfig{.dim = 3});
  math::Rng rng = math::MakeRng(7, {1});
  std::uniform_real_distribution<double> x(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.1);
  Eigen::VectorXd phi(3);
  for (int i = 0; i < 500; ++i) {
    phi << x(rng), x(rng), 1.0;
    model.Update(phi, 2.0 * phi(0) - 3.0 * phi(1) + 0.5 + noise(rng));
  }
  Eigen::VectorXd workspace;
  phi << 0.5, 0.5, 1.0;
  std::printf("w0 %.4f\nw1 %.4f\nbias %.4f\nnoise_variance %.5f\nzeta2 %.6f\n", model.Mean()(0),
              model.Mean()(1), model.Mean()(2), model.NoiseVariance(),
              model.EpistemicVariance(phi, &workspace));
  return 0;
}
