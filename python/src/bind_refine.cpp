// Bindings of deck/refine: the Ceres orthogonal-distance ellipse refiner.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>

#include "bind_util.hpp"
#include "deck/refine/ellipse_refiner.hpp"

namespace deck::py_bind {

namespace {

struct PyRefiner {
  explicit PyRefiner(const EllipseRefinerParams& p) : refiner(p) {}
  EllipseRefiner refiner;
  std::mutex mu;
};

}  // namespace

void BindRefine(py::module_& m) {
  py::enum_<RobustLoss>(m, "RobustLoss", "Robust loss on the orthogonal distance.")
      .value("NONE", RobustLoss::kNone, "plain least squares")
      .value("HUBER", RobustLoss::kHuber, "quadratic then linear")
      .value("CAUCHY", RobustLoss::kCauchy, "log(1 + (d/s)^2)");
  py::enum_<EdgePolarity>(m, "EdgePolarity", "Intensity step across the refined edge.")
      .value("DARK_INSIDE", EdgePolarity::kDarkInside, "outer edge of the black ring")
      .value("BRIGHT_INSIDE", EdgePolarity::kBrightInside, "inner edge of the ring")
      .value("ANY", EdgePolarity::kAny, "strongest gradient");

  using P = EllipseRefinerParams;
  auto params =
      StructBinder<P>(m, "EllipseRefinerParams", "Parameters of the ellipse refiner.")
          .field("loss", &P::loss, "RobustLoss")
          .field("loss_scale_px", &P::loss_scale_px, "scale of the loss, px, > 0")
          .field("max_iterations", &P::max_iterations, "Ceres iterations per solve, [1, 1000]")
          .field("min_points", &P::min_points, "points needed for a usable result")
          .field("min_semi_axis_px", &P::min_semi_axis_px, "semi-axis lower bound, px")
          .field("search_band_px", &P::search_band_px,
                 "half-width of the first edge search along normals, px")
          .field("refine_band_px", &P::refine_band_px, "half-width for later passes, px")
          .field("passes", &P::passes, "collect-and-solve passes, [1, 5]")
          .field("num_normals", &P::num_normals, "normals sampled, [8, 4096]")
          .field("profile_step_px", &P::profile_step_px, "profile spacing, px, [0.1, 2]")
          .field("min_gradient", &P::min_gradient, "grey levels per px, >= 0")
          .field("max_normal_angle_deg", &P::max_normal_angle_deg, "deg, (0, 90]")
          .field("polarity", &P::polarity, "EdgePolarity")
          .done();
  AddValidity(params);

  auto summary =
      StructBinder<RefineSummary>(m, "RefineSummary", "What one refinement did.")
          .field("usable", &RefineSummary::usable, "the result can replace the initial ellipse")
          .field("iterations", &RefineSummary::iterations, "Ceres iterations, all passes")
          .field("initial_cost", &RefineSummary::initial_cost, "")
          .field("final_cost", &RefineSummary::final_cost, "")
          .field("rms_px", &RefineSummary::rms_px, "RMS orthogonal distance at the result, px")
          .field("points_found", &RefineSummary::points_found, "")
          .field("points_used", &RefineSummary::points_used, "")
          .field("passes", &RefineSummary::passes, "")
          .field("message", &RefineSummary::message, "")
          .done();
  summary.def("brief_report", &RefineSummary::BriefReport);

  py::class_<PyRefiner>(m, "EllipseRefiner",
                        "Geometric (orthogonal-distance) ellipse refinement with Ceres.")
      .def(py::init([](const std::optional<P>& p) {
             P params = p.value_or(P());
             RequireValid(params, "EllipseRefinerParams");
             return std::make_unique<PyRefiner>(params);
           }),
           py::arg("params") = py::none())
      .def_property_readonly("params", [](PyRefiner& r) { return r.refiner.params(); })
      .def(
          "refine",
          [](PyRefiner& r, const Ellipse& init,
             py::array_t<double, py::array::c_style | py::array::forcecast> xy) {
            if (!(xy.ndim() == 2 && xy.shape(1) == 2) && !(xy.ndim() == 1 && xy.shape(0) == 0)) {
              throw py::value_error("refine: points must be an (N, 2) array of x, y");
            }
            const int n = xy.ndim() == 2 ? static_cast<int>(xy.shape(0)) : 0;
            Ellipse out;
            RefineSummary s;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(r.mu);
              r.refiner.Refine(init, xy.data(), n, &out, &s);
            }
            return py::make_tuple(out, s);
          },
          py::arg("init"), py::arg("points"),
          "(ellipse, RefineSummary) refined on (N, 2) points; the initial ellipse when not "
          "usable.")
      .def(
          "refine_on_image",
          [](PyRefiner& r, const py::handle& image, const Ellipse& init) {
            GrayInput in(image, "image");
            Ellipse out;
            RefineSummary s;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(r.mu);
              r.refiner.RefineOnImage(in.view(), init, &out, &s);
            }
            return py::make_tuple(out, s);
          },
          py::arg("image"), py::arg("init"),
          "(ellipse, RefineSummary): edge points searched along the normals of `init`.")
      .def(
          "last_points",
          [](PyRefiner& r) {
            std::lock_guard<std::mutex> lock(r.mu);
            const int n = r.refiner.last_num_points();
            py::array_t<double> out({static_cast<py::ssize_t>(n), py::ssize_t{2}});
            if (n > 0)
              std::copy(r.refiner.last_points(), r.refiner.last_points() + 2 * n,
                        out.mutable_data());
            return out;
          },
          "Edge points of the last refine_on_image pass, (N, 2) array.");

  m.def(
      "signed_distance_to_ellipse",
      [](const Ellipse& e, double x, double y) {
        double t = 0.0;
        const double d = SignedDistanceToEllipse(e, x, y, &t);
        return py::make_tuple(d, t);
      },
      py::arg("ellipse"), py::arg("x"), py::arg("y"),
      "(signed orthogonal distance px, positive outside; ellipse parameter of the foot point).");
}

}  // namespace deck::py_bind
