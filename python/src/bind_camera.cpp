// Bindings of the camera model (distortion), calibration files, the metric deck pose and
// in-memory image decoding (bag messages).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "bind_util.hpp"
#include "deck/core/camera_model.hpp"
#include "deck/io/calibration.hpp"
#include "deck/io/image_io.hpp"
#include "deck/pose/deck_pose.hpp"

namespace deck::py_bind {
namespace {

[[noreturn]] void RaiseStatus(const Status& s, bool file) {
  if (file) {
    // "PATH: cannot open ..." is a missing file; anything else a bad file.
    if (s.message().find(": cannot open calibration file") != std::string::npos)
      throw py::value_error(s.message());  // FileNotFoundError is raised by the caller
  }
  throw py::value_error(s.message());
}

}  // namespace

void BindCamera(py::module_& m) {
  py::enum_<DistortionModel>(m, "DistortionModel",
                             "Lens distortion models (ROS camera_info names).")
      .value("NONE", DistortionModel::kNone, "ideal pinhole")
      .value("PLUMB_BOB", DistortionModel::kPlumbBob, "radial-tangential k1 k2 p1 p2 k3")
      .value("RATIONAL_POLYNOMIAL", DistortionModel::kRationalPolynomial, "k1 k2 p1 p2 k3 k4 k5 k6")
      .value("EQUIDISTANT", DistortionModel::kEquidistant, "fisheye k1 k2 k3 k4");

  auto cam =
      StructBinder<CameraModel>(
          m, "CameraModel",
          "Intrinsics and lens distortion of one camera (OpenCV conventions: x right, y down, "
          "pixel centres at integers). 'Undistorted px' is the ideal pinhole image of the same "
          "K, where the ring is an exact ellipse; 'frame px' the original (distorted) frame.")
          .field("K", &CameraModel::K, "CameraIntrinsics (fx, fy, cx, cy, width, height)")
          .field("model", &CameraModel::model, "DistortionModel")
          .field("coeffs", &CameraModel::coeffs,
                 "8 coefficients in the model's order (unused ones 0)")
          .done();
  AddValidity(cam);
  cam.def_static("pinhole", &CameraModel::Pinhole, py::arg("K"), "A camera without distortion.")
      .def("has_distortion", &CameraModel::HasDistortion)
      .def(
          "distort_pixel",
          [](const CameraModel& c, double uu, double vu) {
            double u, v;
            c.DistortPixel(uu, vu, &u, &v);
            return py::make_tuple(u, v);
          },
          py::arg("u"), py::arg("v"), "Undistorted px -> frame px, (u, v).")
      .def(
          "undistort_pixel",
          [](const CameraModel& c, double u, double v) -> py::object {
            double uu, vu;
            if (!c.UndistortPixel(u, v, &uu, &vu)) return py::none();
            return py::make_tuple(uu, vu);
          },
          py::arg("u"), py::arg("v"),
          "Frame px -> undistorted px, (u, v); None past the model's valid domain.")
      .def("max_undistorted_radius", &CameraModel::MaxUndistortedRadius,
           "Normalised radius where the radial distortion folds back (1e9: never).");

  m.def(
      "load_camera_model",
      [](const py::handle& path) {
        const std::string p = py::str(py::module_::import("os").attr("fspath")(path));
        CameraModel c;
        const Status s = LoadCameraModel(p, &c);
        if (!s.ok()) {
          if (s.message().find(": cannot open calibration file") != std::string::npos) {
            py::object err =
                py::reinterpret_borrow<py::object>(PyExc_FileNotFoundError)(2, s.message(), p);
            PyErr_SetObject(PyExc_FileNotFoundError, err.ptr());
            throw py::error_already_set();
          }
          RaiseStatus(s, true);
        }
        return c;
      },
      py::arg("path"),
      "Reads an OpenCV YAML/XML (cv::FileStorage) or ROS camera_info YAML calibration file. "
      "Raises FileNotFoundError, or ValueError whose message names the file and the field.");
  m.def(
      "camera_model_from_camera_info",
      [](int width, int height, const std::string& model, const std::vector<double>& K,
         const std::vector<double>& D, const std::string& what) {
        CameraModel c;
        const Status s = CameraModelFromCameraInfo(width, height, model, K, D, what, &c);
        if (!s.ok()) RaiseStatus(s, false);
        return c;
      },
      py::arg("width"), py::arg("height"), py::arg("distortion_model"), py::arg("K"), py::arg("D"),
      py::arg("what") = "camera_info",
      "A CameraModel from the fields of a sensor_msgs/CameraInfo message (row-major 3x3 K, "
      "coefficients D). ValueError names `what` and the field.");
  m.def(
      "save_camera_model",
      [](const py::handle& path, const CameraModel& c) {
        const std::string p = py::str(py::module_::import("os").attr("fspath")(path));
        const Status s = SaveCameraModel(p, c);
        if (!s.ok()) throw py::value_error(s.message());
      },
      py::arg("path"), py::arg("camera"), "Writes an OpenCV YAML/XML calibration file.");
  m.def("camera_info_yaml", &CameraInfoYaml, py::arg("camera"), py::arg("camera_name") = "camera",
        "The camera as ROS camera_info YAML text (camera_calibration_parsers layout).");

  m.def(
      "imdecode",
      [](const py::bytes& data, const std::string& what) {
        const std::string buf = data;  // one copy, then decoded without the GIL
        cv::Mat gray;
        Status s;
        {
          py::gil_scoped_release release;
          if (buf.empty()) {
            s = Status::Error(what + ": empty image data (0 bytes)");
          } else {
            cv::Mat decoded;
            try {
              const cv::Mat raw(1, static_cast<int>(buf.size()), CV_8UC1,
                                const_cast<char*>(buf.data()));
              decoded = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
            } catch (const cv::Exception& e) {
              s = Status::Error(what + ": not a readable image (" + e.what() + ")");
            }
            if (s.ok() && decoded.empty())
              s = Status::Error(what + ": not a readable image (truncated or not an image)");
            if (s.ok()) s = ToGray(decoded, what, &gray);
          }
        }
        if (!s.ok()) throw py::value_error(s.message());
        return MatToNumpy(std::move(gray));
      },
      py::arg("data"), py::arg("what") = "image",
      "Decodes compressed image bytes (JPEG, PNG, ...) to an 8-bit grayscale (H, W) array by "
      "the same rule as imread (the file reader of deckbench). ValueError names `what`.");

  m.def("inside_image", &InsideImage, py::arg("ellipse"), py::arg("width"), py::arg("height"),
        "True when the ellipse lies wholly inside a width x height image (the border-cut rule "
        "of deckbench eval).");
  m.def("visible_fraction", &VisibleFraction, py::arg("ellipse"), py::arg("width"),
        py::arg("height"), py::arg("samples") = 72,
        "Fraction of the ellipse's outline inside a width x height image.");

  // --- pose -----------------------------------------------------------------------------------
  py::enum_<PoseAmbiguity>(m, "PoseAmbiguity",
                           "How the circle pose's two-fold ambiguity was settled.")
      .value("UNIQUE", PoseAmbiguity::kUnique, "the two solutions agree")
      .value("CROSS", PoseAmbiguity::kCross, "the cross's point symmetry")
      .value("GRAVITY", PoseAmbiguity::kGravity, "gravity (level deck)")
      .value("UNRESOLVED", PoseAmbiguity::kUnresolved, "no test was decisive");
  auto sol =
      StructBinder<CirclePoseSolution>(m, "CirclePoseSolution",
                                       "One plane solution of the circle pose.")
          .field("p_cam_m", &CirclePoseSolution::p_cam_m, "circle centre in the camera frame, m")
          .field("n_cam", &CirclePoseSolution::n_cam, "unit normal towards the camera")
          .done();
  (void)sol;
  auto pp = StructBinder<DeckPoseParams>(m, "DeckPoseParams", "Parameters of the deck pose.")
                .field("ring_outer_radius_m", &DeckPoseParams::ring_outer_radius_m,
                       "outer radius of the black ring, m (MBZIRC 0.525)")
                .field("ring_inner_ratio", &DeckPoseParams::ring_inner_ratio, "(0, 1)")
                .field("edge_noise_px", &DeckPoseParams::edge_noise_px,
                       "std of one edge position, frame px, for the covariance")
                .field("unique_angle_deg", &DeckPoseParams::unique_angle_deg, "")
                .field("cross_min_margin", &DeckPoseParams::cross_min_margin, "")
                .field("cross_samples", &DeckPoseParams::cross_samples, "[8, 128]")
                .done();
  AddValidity(pp);
  auto pose =
      StructBinder<DeckPose>(
          m, "DeckPose",
          "The deck in metres, camera frame (x right, y down, z forward): centre, normal "
          "towards the camera, covariances, the other solution and how the ambiguity was "
          "settled.")
          .field("valid", &DeckPose::valid, "")
          .field("p_cam_deck_m", &DeckPose::p_cam_deck_m, "deck centre [x, y, z], m")
          .field("n_cam_deck", &DeckPose::n_cam_deck, "unit deck normal towards the camera")
          .field("cov_p_m2", &DeckPose::cov_p_m2, "covariance of the centre, row-major 3x3, m^2")
          .field("cov_n", &DeckPose::cov_n, "covariance of the normal, row-major 3x3")
          .field("other", &DeckPose::other, "CirclePoseSolution not chosen")
          .field("resolved_by", &DeckPose::resolved_by, "PoseAmbiguity")
          .field("cross_asymmetry", &DeckPose::cross_asymmetry, "-1 when not tested")
          .field("cross_asymmetry_other", &DeckPose::cross_asymmetry_other, "")
          .field("range_m", &DeckPose::range_m, "")
          .field("position_std_m", &DeckPose::position_std_m,
                 "sqrt of the largest eigenvalue of cov_p_m2")
          .done();
  (void)pose;
  m.def(
      "solve_circle_pose",
      [](const Ellipse& e, const CameraIntrinsics& K, double radius_m) {
        CirclePoseSolution s[2];
        const int n = SolveCirclePose(e, K, radius_m, s);
        std::vector<CirclePoseSolution> out(s, s + n);
        return out;
      },
      py::arg("undistorted"), py::arg("K"), py::arg("radius_m"),
      "Both plane solutions for the image (undistorted px) of a circle of known radius.");
  m.def(
      "estimate_deck_pose",
      [](const py::object& image, const Ellipse& ring_undistorted, const CameraModel& camera,
         const std::optional<DeckPoseParams>& params,
         const std::optional<std::array<double, 3>>& gravity_cam) {
        const DeckPoseParams p = params.value_or(DeckPoseParams());
        RequireValid(p, "DeckPoseParams");
        RequireValid(camera, "CameraModel");
        std::optional<GrayInput> in;
        if (!image.is_none()) in.emplace(image, "image");
        py::gil_scoped_release release;
        return EstimateDeckPose(in ? in->view() : ImageView(), ring_undistorted, camera, p,
                                gravity_cam ? &*gravity_cam : nullptr);
      },
      py::arg("image"), py::arg("ring_undistorted"), py::arg("camera"),
      py::arg("params") = py::none(), py::arg("gravity_cam") = py::none(),
      "The deck's pose from the ring's undistorted ellipse (DeckDetection.ellipse_undistorted). "
      "`image` is the frame (for the cross test; None skips it), `gravity_cam` the gravity "
      "direction in the camera frame when known (gimbal or IMU).");
}

}  // namespace deck::py_bind
