// Bindings of deck/core: Ellipse and its conventions, boxes, conics, camera intrinsics.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "bind_util.hpp"
#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"

namespace deck::py_bind {

void BindCore(py::module_& m) {
  auto ellipse =
      StructBinder<Ellipse>(m, "Ellipse",
                            "An ellipse in image pixels (x right, y down). `a` is the semi-axis "
                            "along `theta_rad` (from +x towards +y, clockwise on screen), `b` "
                            "the one across it. No ordering of a and b is implied.")
          .field("cx", &Ellipse::cx, "centre x, px")
          .field("cy", &Ellipse::cy, "centre y, px")
          .field("a", &Ellipse::a, "semi-axis along theta_rad, px")
          .field("b", &Ellipse::b, "semi-axis across theta_rad, px")
          .field("theta_rad", &Ellipse::theta_rad, "orientation of axis a, rad")
          .done();
  auto box = StructBinder<Box>(m, "Box", "Axis-aligned box, px.")
                 .field("x0", &Box::x0, "left, px")
                 .field("y0", &Box::y0, "top, px")
                 .field("x1", &Box::x1, "right, px")
                 .field("y1", &Box::y1, "bottom, px")
                 .done();
  (void)box;

  auto ann =
      StructBinder<AnnotatedEllipse>(
          m, "AnnotatedEllipse",
          "The annotation convention: an OpenCV RotatedRect as cv.fitEllipse returns it. Full "
          "axis lengths in px, angle in degrees (image y down); width is the axis along angle.")
          .field("cx", &AnnotatedEllipse::cx, "centre x, px")
          .field("cy", &AnnotatedEllipse::cy, "centre y, px")
          .field("width", &AnnotatedEllipse::width, "full axis along angle_deg, px")
          .field("height", &AnnotatedEllipse::height, "full axis across angle_deg, px")
          .field("angle_deg", &AnnotatedEllipse::angle_deg, "angle of the width axis, deg")
          .done();
  ann.def("normalized", &AnnotatedEllipse::Normalized,
          "Same ellipse with width <= height and angle in [0, 180).")
      .def("to_ellipse", &FromAnnotation, "The same ellipse as an `Ellipse` (semi-axes, rad).")
      .def(
          "to_array",
          [](const AnnotatedEllipse& e) {
            py::array_t<double> a(5);
            auto r = a.mutable_unchecked<1>();
            r(0) = e.cx, r(1) = e.cy, r(2) = e.width, r(3) = e.height, r(4) = e.angle_deg;
            return a;
          },
          "numpy array [cx, cy, width, height, angle_deg].");

  auto conic = StructBinder<Conic>(m, "Conic", "A x^2 + B x y + C y^2 + D x + E y + F = 0.")
                   .field("A", &Conic::A, "")
                   .field("B", &Conic::B, "")
                   .field("C", &Conic::C, "")
                   .field("D", &Conic::D, "")
                   .field("E", &Conic::E, "")
                   .field("F", &Conic::F, "")
                   .done();
  conic.def(
      "to_ellipse",
      [](const Conic& c) -> std::optional<Ellipse> {
        Ellipse e;
        if (!FromConic(c, &e)) return std::nullopt;
        return e;
      },
      "The ellipse, or None when the conic is not a real ellipse.");
  conic.def(
      "to_matrix",
      [](const Conic& c) {
        py::array_t<double> a({py::ssize_t{3}, py::ssize_t{3}});
        auto r = a.mutable_unchecked<2>();
        r(0, 0) = c.A, r(0, 1) = c.B / 2, r(0, 2) = c.D / 2;
        r(1, 0) = c.B / 2, r(1, 1) = c.C, r(1, 2) = c.E / 2;
        r(2, 0) = c.D / 2, r(2, 1) = c.E / 2, r(2, 2) = c.F;
        return a;
      },
      "Symmetric 3x3 matrix of the conic (p^T M p = 0 for p = (x, y, 1)).");

  auto rect = StructBinder<RectI>(m, "RectI",
                                  "Integer pixel rectangle, half-open: [x, x+width) x "
                                  "[y, y+height).")
                  .field("x", &RectI::x, "left, px")
                  .field("y", &RectI::y, "top, px")
                  .field("width", &RectI::width, "px")
                  .field("height", &RectI::height, "px")
                  .done();
  rect.def("empty", &RectI::empty, "True when width or height is not positive.");

  auto K = StructBinder<CameraIntrinsics>(
               m, "CameraIntrinsics",
               "Pinhole intrinsics of an undistorted image (px; x right, y down).")
               .field("fx", &CameraIntrinsics::fx, "focal length along x, px (> 0)")
               .field("fy", &CameraIntrinsics::fy, "focal length along y, px (> 0)")
               .field("cx", &CameraIntrinsics::cx, "principal point x, px")
               .field("cy", &CameraIntrinsics::cy, "principal point y, px")
               .field("width", &CameraIntrinsics::width, "image width, px (> 0)")
               .field("height", &CameraIntrinsics::height, "image height, px (> 0)")
               .done();
  AddValidity(K);
  K.def(
      "matrix",
      [](const CameraIntrinsics& k) {
        py::array_t<double> a({py::ssize_t{3}, py::ssize_t{3}});
        auto r = a.mutable_unchecked<2>();
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) r(i, j) = 0.0;
        r(0, 0) = k.fx, r(1, 1) = k.fy, r(0, 2) = k.cx, r(1, 2) = k.cy, r(2, 2) = 1.0;
        return a;
      },
      "The 3x3 camera matrix K.");

  // Ellipse methods last, so that their signatures name the Python classes.
  ellipse.def("canonical", &Ellipse::Canonical, "Same ellipse with a >= b, theta in [0, pi).")
      .def("is_valid", &Ellipse::IsValid, "True when finite with both semi-axes positive.")
      .def(
          "point_at",
          [](const Ellipse& e, double t) {
            auto p = e.PointAt(t);
            return py::make_tuple(p[0], p[1]);
          },
          py::arg("t"), "Point (x, y) on the ellipse at parameter t, rad.")
      .def(
          "points",
          [](const Ellipse& e, int n) {
            if (n < 1) throw py::value_error("points: n must be >= 1");
            py::array_t<double> out({static_cast<py::ssize_t>(n), py::ssize_t{2}});
            auto r = out.mutable_unchecked<2>();
            for (int i = 0; i < n; ++i) {
              auto p = e.PointAt(2.0 * 3.14159265358979323846 * i / n);
              r(i, 0) = p[0];
              r(i, 1) = p[1];
            }
            return out;
          },
          py::arg("n") = 128, "n points evenly spaced in the parameter, as an (n, 2) array.")
      .def("scaled", &Ellipse::Scaled, py::arg("s"), "Same ellipse scaled about its centre.")
      .def("to_annotation", &ToAnnotation,
           "The annotation convention (full axes, degrees), as the MBZIRC files.")
      .def("to_conic", &ToConic, "Conic coefficients A x^2 + B xy + C y^2 + D x + E y + F.")
      .def("bounding_box", &BoundingBox, "Axis-aligned bounding box, px.")
      .def("inside_image", &InsideImage, py::arg("width"), py::arg("height"),
           "True when the ellipse lies wholly inside a width x height image.")
      .def("normalized_radius", &NormalizedRadius, py::arg("x"), py::arg("y"),
           "1 on the ellipse, < 1 inside.")
      .def(
          "to_array",
          [](const Ellipse& e) {
            py::array_t<double> a(5);
            auto r = a.mutable_unchecked<1>();
            r(0) = e.cx, r(1) = e.cy, r(2) = e.a, r(3) = e.b, r(4) = e.theta_rad;
            return a;
          },
          "numpy array [cx, cy, a, b, theta_rad].")
      .def_static(
          "from_array",
          [](py::array_t<double, py::array::c_style | py::array::forcecast> a) {
            if (a.ndim() != 1 || a.shape(0) != 5) {
              throw py::value_error("Ellipse.from_array: expected 5 values [cx, cy, a, b, theta]");
            }
            auto r = a.unchecked<1>();
            return Ellipse{r(0), r(1), r(2), r(3), r(4)};
          },
          py::arg("values"), "Ellipse from [cx, cy, a, b, theta_rad].");

  m.def("to_annotation", &ToAnnotation, py::arg("ellipse"),
        "Ellipse -> annotation convention (full axes, degrees).");
  m.def("from_annotation", &FromAnnotation, py::arg("annotation"),
        "Annotation convention -> Ellipse (semi-axes, radians).");
}

}  // namespace deck::py_bind
