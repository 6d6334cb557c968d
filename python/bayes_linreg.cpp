// Python bindings of the Bayesian linear regression (core/math/bayes_linreg.hpp, paper §IV-A) and
// of the project's random engine. Rows in, as numpy users write them: fit takes Phi as (n, d),
// one observation per ROW (the C++ Refit takes one per column).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

#include "core/math/bayes_linreg.hpp"
#include "core/math/rng.hpp"
#include "python/array_io.hpp"
#include "python/bindings.hpp"

namespace swarm::python {
namespace cm = core::math;

namespace {

cm::PosteriorScale ScaleFrom(const std::string& name) {
  const std::optional<cm::PosteriorScale> scale = cm::PosteriorScaleFromName(name);
  if (!scale) throw std::invalid_argument("scale must be 'unit' or 'noise-scaled', got '" + name + "'");
  return *scale;
}

// (mean, epistemic variance) at every row of phi ((n, d) or (d,)).
py::tuple Predict(const cm::BayesLinReg& model, const py::handle& phi, const std::string& scale) {
  const cm::PosteriorScale s = ScaleFrom(scale);
  Eigen::VectorXd work;
  double mean = 0.0;
  double zeta2 = 0.0;
  const py::array as_array = py::array::ensure(phi);
  if (as_array && as_array.ndim() == 2) {
    const Eigen::MatrixXd rows = MatrixFrom(phi, -1, model.Dim(), "BayesLinReg.predict: phi");
    Eigen::VectorXd means(rows.rows());
    Eigen::VectorXd vars(rows.rows());
    for (Eigen::Index i = 0; i < rows.rows(); ++i) {
      model.Predict(rows.row(i).transpose(), s, &mean, &zeta2, &work);
      means(i) = mean;
      vars(i) = zeta2;
    }
    return py::make_tuple(ToNumpy(means), ToNumpy(vars));
  }
  const Eigen::VectorXd x = VectorFrom(phi, model.Dim(), "BayesLinReg.predict: phi");
  model.Predict(x, s, &mean, &zeta2, &work);
  return py::make_tuple(mean, zeta2);
}

}  // namespace

void BindBayesLinReg(py::module_& m) {
  py::class_<cm::Rng>(m, "Rng", "The project's seeded engine (mt19937_64); pass it explicitly")
      .def(py::init([](std::uint64_t seed) { return cm::Rng(seed); }), py::arg("seed"))
      .def("next_u64", [](cm::Rng& r) { return static_cast<std::uint64_t>(r()); });

  py::class_<cm::BayesLinReg>(m, "BayesLinReg",
                              "Normal-Inverse-Gamma Bayesian linear regression (paper §IV-A)")
      .def(py::init([](int dim, double lambda_prior, double a0, double b0) {
             return cm::BayesLinReg(cm::BayesLinRegConfig{dim, lambda_prior, a0, b0});
           }),
           py::arg("dim"), py::arg("lambda_prior") = 0.25, py::arg("a0") = 6.0,
           py::arg("b0") = 6.0)
      .def(
          "fit",
          [](cm::BayesLinReg& model, const py::handle& phi, const py::handle& y) {
            const Eigen::MatrixXd rows = MatrixFrom(phi, -1, model.Dim(), "BayesLinReg.fit: phi");
            const Eigen::VectorXd targets =
                VectorFrom(y, static_cast<int>(rows.rows()), "BayesLinReg.fit: y");
            model.Refit(rows.transpose(), targets);
          },
          py::arg("phi"), py::arg("y"),
          "The posterior from the prior and all rows of phi (n, d) with targets y (n,)")
      .def(
          "update",
          [](cm::BayesLinReg& model, const py::handle& phi, double y) {
            model.Update(VectorFrom(phi, model.Dim(), "BayesLinReg.update: phi"), y);
          },
          py::arg("phi"), py::arg("y"), "Absorbs one observation (rank-one Cholesky update)")
      .def("predict", &Predict, py::arg("phi"), py::arg("scale") = "unit",
           "(mean, epistemic variance zeta^2, Eq. 7) at phi (d,), or arrays for rows (n, d)")
      .def(
          "sample",
          [](const cm::BayesLinReg& model, cm::Rng& rng, const std::string& scale) {
            Eigen::VectorXd w;
            model.SampleWeights(rng, ScaleFrom(scale), &w);
            return ToNumpy(w);
          },
          py::arg("rng"), py::arg("scale") = "noise-scaled",
          "A Thompson draw of the weights w (d,)")
      .def_property_readonly("dim", &cm::BayesLinReg::Dim)
      .def_property_readonly("count", &cm::BayesLinReg::Count)
      .def_property_readonly("mean", [](const cm::BayesLinReg& m) { return ToNumpy(m.Mean()); })
      .def_property_readonly("precision", [](const cm::BayesLinReg& m) {
        const Eigen::MatrixXd l = m.PrecisionCholesky().triangularView<Eigen::Lower>();
        return MatrixToNumpy(Eigen::MatrixXd(l * l.transpose()));
      })
      .def_property_readonly("a", &cm::BayesLinReg::A)
      .def_property_readonly("b", &cm::BayesLinReg::B)
      .def_property_readonly("noise_variance", &cm::BayesLinReg::NoiseVariance);
}

}  // namespace swarm::python
