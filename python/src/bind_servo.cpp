// Bindings of deck/servo (submodule deck.servo): frames, IBVS on ViSP, the gimbal law.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "bind_util.hpp"
#include "deck/servo/frames.hpp"
#include "deck/servo/gimbal.hpp"
#include "deck/servo/ibvs.hpp"

namespace deck::py_bind {

namespace {

template <size_t R, size_t C>
py::array_t<double> Matrix(const std::array<double, R * C>& a) {
  py::array_t<double> out({static_cast<py::ssize_t>(R), static_cast<py::ssize_t>(C)});
  std::copy(a.begin(), a.end(), out.mutable_data());
  return out;
}

template <size_t N>
py::array_t<double> Vector(const std::array<double, N>& a) {
  py::array_t<double> out(static_cast<py::ssize_t>(N));
  std::copy(a.begin(), a.end(), out.mutable_data());
  return out;
}

}  // namespace

void BindServo(py::module_& m) {
  auto g = StructBinder<GimbalAngles>(m, "GimbalAngles",
                                      "Gimbal angles relative to the levelled body frame, rad "
                                      "(R = Rz(yaw) Ry(pitch) Rx(roll); pitch -pi/2 looks down).")
               .field("roll_rad", &GimbalAngles::roll_rad, "")
               .field("pitch_rad", &GimbalAngles::pitch_rad, "positive raises the optical axis")
               .field("yaw_rad", &GimbalAngles::yaw_rad, "")
               .done();
  g.def("is_finite", &GimbalAngles::IsFinite);

  auto pose = StructBinder<Pose3>(m, "Pose3",
                                  "Rigid transform T_a_b: p_a = R p_b + t (R row-major, 9 values).")
                  .field("R", &Pose3::R, "rotation, row-major list of 9")
                  .field("t", &Pose3::t, "translation, list of 3")
                  .done();
  pose.def(
      "matrix",
      [](const Pose3& p) {
        py::array_t<double> out({py::ssize_t{4}, py::ssize_t{4}});
        auto r = out.mutable_unchecked<2>();
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) r(i, j) = (i == 3 && j == 3) ? 1.0 : 0.0;
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) r(i, j) = p.R[3 * i + j];
          r(i, 3) = p.t[i];
        }
        return out;
      },
      "The 4x4 homogeneous matrix.");
  pose.def_static(
      "from_matrix",
      [](py::array_t<double, py::array::c_style | py::array::forcecast> a) {
        if (a.ndim() != 2 || a.shape(0) < 3 || a.shape(1) != 4) {
          throw py::value_error("Pose3.from_matrix: expected a 3x4 or 4x4 matrix");
        }
        auto r = a.unchecked<2>();
        Pose3 p;
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) p.R[3 * i + j] = r(i, j);
          p.t[i] = r(i, 3);
        }
        return p;
      },
      py::arg("matrix"));

  m.def(
      "body_from_camera_rotation",
      [](const GimbalAngles& a) { return Matrix<3, 3>(BodyFromCameraRotation(a)); },
      py::arg("gimbal"), "3x3 rotation from the camera frame to the body frame.");
  m.def("body_from_camera", &BodyFromCamera, py::arg("gimbal"), py::arg("t_body_cam_m"),
        "T_body_cam from gimbal angles and the camera centre in the body frame (m).");
  m.def(
      "camera_from_body_twist",
      [](const Pose3& T_body_cam) { return Matrix<6, 6>(CameraFromBodyTwist(T_body_cam)); },
      py::arg("T_body_cam"), "The 6x6 twist matrix cVb (body twist -> camera twist).");

  py::enum_<IbvsFeatures>(m, "IbvsFeatures", "Which image features drive the servo.")
      .value("FIVE_POINTS", IbvsFeatures::kFivePoints, "centre + 4 bounding-box corners")
      .value("ELLIPSE_MOMENTS", IbvsFeatures::kEllipseMoments, "xc, yc, n20, n11, n02");
  py::enum_<ServoStatus>(m, "ServoStatus", "Why a command was withheld.")
      .value("OK", ServoStatus::kOk)
      .value("INVALID_ELLIPSE", ServoStatus::kInvalidEllipse)
      .value("INVALID_GIMBAL", ServoStatus::kInvalidGimbal)
      .value("INVALID_FEED_FORWARD", ServoStatus::kInvalidFeedForward)
      .value("NON_FINITE_OUTPUT", ServoStatus::kNonFiniteOutput)
      .value("VISP_ERROR", ServoStatus::kVispError);

  auto lim = StructBinder<VelocityLimits>(m, "VelocityLimits", "Platform limits on commands.")
                 .field("max_horizontal_m_s", &VelocityLimits::max_horizontal_m_s,
                        "max norm of (vx, vy), m/s")
                 .field("max_vertical_m_s", &VelocityLimits::max_vertical_m_s, "max |vz|, m/s")
                 .field("max_yaw_rate_rad_s", &VelocityLimits::max_yaw_rate_rad_s, "rad/s")
                 .done();
  AddValidity(lim);

  auto bv = StructBinder<BodyVelocity>(m, "BodyVelocity", "A body-frame (FRD) velocity command.")
                .field("v_body_m_s", &BodyVelocity::v_body_m_s, "[vx, vy, vz], m/s")
                .field("yaw_rate_rad_s", &BodyVelocity::yaw_rate_rad_s, "about body z, rad/s")
                .done();
  (void)bv;
  m.def(
      "saturate",
      [](const VelocityLimits& l, BodyVelocity v) {
        const bool changed = Saturate(l, &v);
        return py::make_tuple(v, changed);
      },
      py::arg("limits"), py::arg("velocity"), "(saturated velocity, changed).");

  auto ip =
      StructBinder<IbvsParams>(m, "IbvsParams", "Parameters of the IBVS law.")
          .field("features", &IbvsParams::features, "IbvsFeatures")
          .field("lam", &IbvsParams::lambda, "constant gain lambda, 1/s, > 0")
          .field("adaptive_gain", &IbvsParams::adaptive_gain, "use ViSP's adaptive gain")
          .field("gain_at_zero", &IbvsParams::gain_at_zero, "1/s")
          .field("gain_at_infinity", &IbvsParams::gain_at_infinity, "1/s")
          .field("slope_at_zero", &IbvsParams::slope_at_zero, "")
          .field("deck_radius_m", &IbvsParams::deck_radius_m,
                 "radius of the tracked circle (outer ring edge), m")
          .field("landing_height_m", &IbvsParams::landing_height_m,
                 "body origin above the deck centre at landing, m")
          .field("landing_gimbal", &IbvsParams::landing_gimbal, "GimbalAngles at landing")
          .field("t_body_cam_m", &IbvsParams::t_body_cam_m, "camera centre in the body frame, m")
          .field("control_yaw", &IbvsParams::control_yaw, "command the yaw rate")
          .field("limits", &IbvsParams::limits, "VelocityLimits")
          .done();
  AddValidity(ip);

  auto in = StructBinder<IbvsInput>(m, "IbvsInput", "One frame of servo input.")
                .field("deck_px", &IbvsInput::deck_px, "tracked deck ellipse, px")
                .field("gimbal", &IbvsInput::gimbal, "current GimbalAngles")
                .field("v_ff_body_m_s", &IbvsInput::v_ff_body_m_s,
                       "feed-forward: vehicle velocity in the body frame, m/s")
                .field("yaw_rate_ff_rad_s", &IbvsInput::yaw_rate_ff_rad_s, "rad/s")
                .done();
  (void)in;

  auto cmd = StructBinder<ServoCommand>(m, "ServoCommand", "Result of one Ibvs.compute.")
                 .field("status", &ServoCommand::status, "ServoStatus; OK to send")
                 .field("cmd", &ServoCommand::cmd, "saturated BodyVelocity to send")
                 .field("feedback", &ServoCommand::feedback, "-lambda J^+ e")
                 .field("saturated", &ServoCommand::saturated, "")
                 .field("error_norm", &ServoCommand::error_norm, "|s - s*|, normalised units")
                 .field("lam", &ServoCommand::lambda, "gain used, 1/s")
                 .done();
  cmd.def("ok", &ServoCommand::ok);

  m.def(
      "five_point_features",
      [](const Ellipse& e, const CameraIntrinsics& K) {
        return Vector<10>(FivePointFeatures(e, K));
      },
      py::arg("ellipse_px"), py::arg("K"),
      "Centre + 4 image-aligned box corners, normalised (10 values).");
  m.def(
      "ellipse_moment_features",
      [](const Ellipse& e, const CameraIntrinsics& K) {
        return Vector<5>(EllipseMomentFeatures(e, K));
      },
      py::arg("ellipse_px"), py::arg("K"), "xc, yc, n20, n11, n02, normalised.");
  m.def(
      "project_circle",
      [](const CameraIntrinsics& K, const Pose3& T_cam_deck, double r_m) -> std::optional<Ellipse> {
        Ellipse e;
        if (!ProjectCircle(K, T_cam_deck, r_m, &e)) return std::nullopt;
        return e;
      },
      py::arg("K"), py::arg("T_cam_deck"), py::arg("r_m"),
      "Image (px) of the deck-plane circle of radius r_m, or None when not imaged.");

  py::class_<Ibvs>(m, "Ibvs", "The IBVS controller (one per control loop).")
      .def(py::init([](const IbvsParams& p, const CameraIntrinsics& K) {
             std::string why;
             std::unique_ptr<Ibvs> ibvs = Ibvs::Create(p, K, &why);
             if (!ibvs) throw py::value_error("Ibvs: " + why);
             return ibvs;
           }),
           py::arg("params"), py::arg("K"), "Raises ValueError with the reason on bad input.")
      .def(
          "compute",
          [](Ibvs& s, const IbvsInput& in) {
            py::gil_scoped_release release;
            return s.Compute(in);
          },
          py::arg("input"), "One control step (never raises; see ServoCommand.status).")
      .def("desired_ellipse", &Ibvs::DesiredEllipse, "Deck ellipse at the landing pose, px.")
      .def("desired_depth_m", &Ibvs::DesiredDepthM)
      .def("feature_dim", &Ibvs::FeatureDim)
      .def(
          "desired_features",
          [](const Ibvs& s) {
            py::array_t<double> out(s.FeatureDim());
            std::copy(s.DesiredFeatures(), s.DesiredFeatures() + s.FeatureDim(),
                      out.mutable_data());
            return out;
          },
          "s* as an array.")
      .def_property_readonly("params", &Ibvs::params)
      .def_property_readonly("intrinsics", &Ibvs::intrinsics);

  py::enum_<GimbalLaw>(m, "GimbalLaw")
      .value("VERTICAL", GimbalLaw::kVertical, "signed vertical error (default)")
      .value("PAPER_NORM", GimbalLaw::kPaperNorm, "paper Eq. 3 magnitude, signed");
  auto gp = StructBinder<GimbalParams>(m, "GimbalParams", "Proportional gimbal pitch law.")
                .field("law", &GimbalParams::law, "GimbalLaw")
                .field("k_1_s", &GimbalParams::k_1_s, "gain, 1/s")
                .field("max_pitch_rate_rad_s", &GimbalParams::max_pitch_rate_rad_s, "")
                .field("min_pitch_rad", &GimbalParams::min_pitch_rad, "")
                .field("max_pitch_rad", &GimbalParams::max_pitch_rad, "")
                .field("desired_offset_x_px", &GimbalParams::desired_offset_x_px, "")
                .field("desired_offset_y_px", &GimbalParams::desired_offset_y_px, "")
                .done();
  AddValidity(gp);
  auto gc = StructBinder<GimbalCommand>(m, "GimbalCommand", "One gimbal step.")
                .field("ok", &GimbalCommand::ok, "false: hold")
                .field("pitch_rate_rad_s", &GimbalCommand::pitch_rate_rad_s, "")
                .field("pitch_setpoint_rad", &GimbalCommand::pitch_setpoint_rad, "")
                .field("error_y_norm", &GimbalCommand::error_y_norm, "")
                .field("saturated", &GimbalCommand::saturated, "")
                .done();
  (void)gc;
  py::class_<GimbalController>(m, "GimbalController", "Gimbal pitch controller.")
      .def(py::init([](const GimbalParams& p, const CameraIntrinsics& K) {
             RequireValid(p, "GimbalParams");
             RequireValid(K, "CameraIntrinsics");
             return GimbalController(p, K);
           }),
           py::arg("params"), py::arg("K"))
      .def("set_desired_center_px", &GimbalController::SetDesiredCenterPx, py::arg("u"),
           py::arg("v"))
      .def_property_readonly("desired_u_px", &GimbalController::desired_u_px)
      .def_property_readonly("desired_v_px", &GimbalController::desired_v_px)
      .def("compute", &GimbalController::Compute, py::arg("deck_px"), py::arg("current_pitch_rad"),
           py::arg("dt_s"));
}

}  // namespace deck::py_bind
