// Bindings of deck/estimate (submodule deck.estimate): the level view and the deck estimator.
// Eigen vectors and matrices are numpy arrays (pybind11/eigen.h).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "bind_util.hpp"
#include "deck/estimate/deck_estimator.hpp"
#include "deck/estimate/level_view.hpp"

namespace deck::py_bind {

void BindEstimate(py::module_& m) {
  m.def("body_attitude", &BodyAttitude, py::arg("roll_rad"), py::arg("pitch_rad"),
        py::arg("yaw_rad"), "R_w_body (3x3) of an FRD body from z-y-x Euler angles.");
  m.def("camera_attitude", &CameraAttitude, py::arg("R_w_body"), py::arg("joint"),
        "R_w_cam for gimbal joint angles relative to the airframe (GimbalAngles).");

  auto lc = StructBinder<LevelCircle>(m, "LevelCircle",
                                      "The ring in the virtual level camera (normalised).")
                .field("x", &LevelCircle::x, "centre X/Z")
                .field("y", &LevelCircle::y, "centre Y/Z")
                .field("radius", &LevelCircle::radius, "area-equivalent radius, r/Z")
                .field("axis_ratio", &LevelCircle::axis_ratio, "minor/major of the conic")
                .done();
  (void)lc;
  m.def(
      "derotate_ellipse",
      [](const Ellipse& e, const CameraIntrinsics& K,
         const Eigen::Matrix3d& R_w_cam) -> std::optional<LevelCircle> {
        LevelCircle c;
        if (!DerotateEllipse(e, K, R_w_cam, &c)) return std::nullopt;
        return c;
      },
      py::arg("ellipse_px"), py::arg("K"), py::arg("R_w_cam"),
      "The ellipse de-rotated into the level camera; None when it cannot be.");
  m.def(
      "project_level_circle",
      [](const Eigen::Vector3d& p, double r, const CameraIntrinsics& K,
         const Eigen::Matrix3d& R_w_cam) -> std::optional<Ellipse> {
        Ellipse e;
        if (!ProjectLevelCircle(p, r, K, R_w_cam, &e)) return std::nullopt;
        return e;
      },
      py::arg("p_cam_circle_w_m"), py::arg("r_m"), py::arg("K"), py::arg("R_w_cam"),
      "Image (px) of a level circle; None when not wholly in front of the camera.");

  auto np = StructBinder<EllipseNoiseParams>(m, "EllipseNoiseParams",
                                             "Pixel noise of a detected ring ellipse.")
                .field("center_sigma_px", &EllipseNoiseParams::center_sigma_px, "px")
                .field("axis_sigma_px", &EllipseNoiseParams::axis_sigma_px, "px")
                .field("angle_sigma_rad", &EllipseNoiseParams::angle_sigma_rad, "rad")
                .field("angle_roundness_rad_px", &EllipseNoiseParams::angle_roundness_rad_px,
                       "angle noise added for round ellipses, rad px")
                .field("border_cut_gain", &EllipseNoiseParams::border_cut_gain,
                       "sigmas x (1 + gain (1 - visible fraction))")
                .done();
  AddValidity(np);
  m.def("ellipse_noise_covariance", &EllipseNoiseCovariance, py::arg("ellipse_px"),
        py::arg("params"), py::arg("visible_fraction") = 1.0,
        "5x5 covariance of (cx, cy, a, b, theta) under the noise model.");

  py::enum_<DeckFixMethod>(m, "DeckFixMethod", "How a ring image becomes a position.")
      .value("AREA_RADIUS", DeckFixMethod::kAreaRadius, "closed form, sqrt(a b) radius")
      .value("LEVEL_CIRCLE_FIT", DeckFixMethod::kLevelCircleFit, "weighted least squares");
  auto fx = StructBinder<DeckFix>(m, "DeckFix", "Deck centre relative to the camera, one image.")
                .field("ok", &DeckFix::ok, "")
                .field("p_cam_deck_w_m", &DeckFix::p_cam_deck_w_m, "deck - camera, world, m")
                .field("cov_m2", &DeckFix::cov_m2, "3x3 covariance, m^2")
                .field("d_p_d_attitude", &DeckFix::d_p_d_attitude, "sensitivity, m/rad")
                .field("level", &DeckFix::level, "the de-rotated ring")
                .field("fit_chi2", &DeckFix::fit_chi2, "fit residual (2 dof)")
                .field("iterations", &DeckFix::iterations, "")
                .done();
  (void)fx;
  m.def(
      "deck_fix_from_ellipse",
      [](const Ellipse& e, const EllipseCov& cov, const CameraIntrinsics& K,
         const Eigen::Matrix3d& R_w_cam, const Eigen::Vector3d& att, double r,
         DeckFixMethod method) {
        DeckFix f;
        DeckFixFromEllipse(e, cov, K, R_w_cam, att, r, &f, method);
        return f;
      },
      py::arg("ellipse_px"), py::arg("cov_px"), py::arg("K"), py::arg("R_w_cam"),
      py::arg("attitude_sigma_rad"), py::arg("ring_radius_m"),
      py::arg_v("method", DeckFixMethod::kLevelCircleFit, "DeckFixMethod.LEVEL_CIRCLE_FIT"),
      "One fix (ok False on failure).");

  auto ep =
      StructBinder<DeckEstimatorParams>(m, "DeckEstimatorParams", "Deck estimator settings.")
          .field("K", &DeckEstimatorParams::K, "camera intrinsics")
          .field("ring_radius_m", &DeckEstimatorParams::ring_radius_m, "m")
          .field("t_body_cam_m", &DeckEstimatorParams::t_body_cam_m, "lever arm, body, m")
          .field("ellipse_noise", &DeckEstimatorParams::ellipse_noise, "")
          .field("fix_method", &DeckEstimatorParams::fix_method, "")
          .field("attitude_sigma_rad", &DeckEstimatorParams::attitude_sigma_rad,
                 "white attitude error about world x, y, z, rad")
          .field("attitude_bias_sigma_rad", &DeckEstimatorParams::attitude_bias_sigma_rad,
                 "slowly varying attitude error (a state), rad")
          .field("attitude_bias_tau_s", &DeckEstimatorParams::attitude_bias_tau_s, "s")
          .field("laser_sigma_m", &DeckEstimatorParams::laser_sigma_m, "m")
          .field("laser_max_offset_m", &DeckEstimatorParams::laser_max_offset_m, "m")
          .field("accel_sigma_m_s2", &DeckEstimatorParams::accel_sigma_m_s2, "m/s^2")
          .field("vertical_accel_sigma_m_s2", &DeckEstimatorParams::vertical_accel_sigma_m_s2,
                 "m/s^2")
          .field("accel_tau_s", &DeckEstimatorParams::accel_tau_s, "s")
          .field("odom_velocity_sigma_m_s", &DeckEstimatorParams::odom_velocity_sigma_m_s, "")
          .field("odom_velocity_tau_s", &DeckEstimatorParams::odom_velocity_tau_s, "s")
          .field("init_velocity_sigma_m_s", &DeckEstimatorParams::init_velocity_sigma_m_s, "")
          .field("init_accel_sigma_m_s2", &DeckEstimatorParams::init_accel_sigma_m_s2, "")
          .field("gate_fix_chi2", &DeckEstimatorParams::gate_fix_chi2, "3 dof")
          .field("gate_bearing_chi2", &DeckEstimatorParams::gate_bearing_chi2, "2 dof")
          .field("gate_laser_chi2", &DeckEstimatorParams::gate_laser_chi2, "1 dof")
          .field("max_rejected_fixes", &DeckEstimatorParams::max_rejected_fixes, "")
          .field("keep_velocity_on_reacquire", &DeckEstimatorParams::keep_velocity_on_reacquire, "")
          .field("max_coast_s", &DeckEstimatorParams::max_coast_s, "s")
          .field("max_dt_s", &DeckEstimatorParams::max_dt_s, "s")
          .done();
  AddValidity(ep);

  py::enum_<EstimatorUpdate>(m, "EstimatorUpdate", "Outcome of one update.")
      .value("ACCEPTED", EstimatorUpdate::kAccepted)
      .value("INITIALIZED", EstimatorUpdate::kInitialized)
      .value("REINITIALIZED", EstimatorUpdate::kReinitialized)
      .value("GATED", EstimatorUpdate::kGated)
      .value("NOT_INITIALIZED", EstimatorUpdate::kNotInitialized)
      .value("OUT_OF_DECK", EstimatorUpdate::kOutOfDeck)
      .value("INVALID_INPUT", EstimatorUpdate::kInvalidInput);
  auto ur = StructBinder<EstimatorUpdateResult>(m, "EstimatorUpdateResult", "")
                .field("status", &EstimatorUpdateResult::status, "")
                .field("nis", &EstimatorUpdateResult::nis, "normalised innovation squared")
                .field("dof", &EstimatorUpdateResult::dof, "")
                .done();
  ur.def("used", &EstimatorUpdateResult::used);
  auto de = StructBinder<DeckEstimate>(m, "DeckEstimate", "The estimate at one time.")
                .field("initialized", &DeckEstimate::initialized, "")
                .field("valid", &DeckEstimate::valid, "vision within max_coast_s")
                .field("t_s", &DeckEstimate::t_s, "")
                .field("p_rel_w_m", &DeckEstimate::p_rel_w_m, "deck - UAV, world, m")
                .field("v_deck_w_m_s", &DeckEstimate::v_deck_w_m_s, "world, m/s")
                .field("a_deck_w_m_s2", &DeckEstimate::a_deck_w_m_s2, "world, m/s^2")
                .field("v_rel_w_m_s", &DeckEstimate::v_rel_w_m_s, "deck - UAV velocity")
                .field("covariance", &DeckEstimate::covariance, "9x9 of (p, v, a)")
                .field("attitude_bias_rad", &DeckEstimate::attitude_bias_rad, "")
                .field("attitude_bias_sigma_rad", &DeckEstimate::attitude_bias_sigma_rad, "")
                .field("tracked_s", &DeckEstimate::tracked_s, "")
                .field("since_vision_s", &DeckEstimate::since_vision_s, "")
                .done();
  de.def("height_above_deck_m", &DeckEstimate::height_above_deck_m)
      .def("position_sigma_m", &DeckEstimate::position_sigma_m)
      .def("velocity_sigma_m_s", &DeckEstimate::velocity_sigma_m_s);
  auto dc = StructBinder<DeckEstimatorCounters>(m, "DeckEstimatorCounters", "")
                .field("predictions", &DeckEstimatorCounters::predictions, "")
                .field("fixes", &DeckEstimatorCounters::fixes, "")
                .field("fixes_gated", &DeckEstimatorCounters::fixes_gated, "")
                .field("centers", &DeckEstimatorCounters::centers, "")
                .field("centers_gated", &DeckEstimatorCounters::centers_gated, "")
                .field("lasers", &DeckEstimatorCounters::lasers, "")
                .field("lasers_gated", &DeckEstimatorCounters::lasers_gated, "")
                .field("lasers_off_deck", &DeckEstimatorCounters::lasers_off_deck, "")
                .field("initializations", &DeckEstimatorCounters::initializations, "")
                .field("reinitializations", &DeckEstimatorCounters::reinitializations, "")
                .field("invalid_inputs", &DeckEstimatorCounters::invalid_inputs, "")
                .done();
  (void)dc;

  py::class_<DeckEstimator>(m, "DeckEstimator",
                            "Deck position/velocity/acceleration relative to the UAV (Kalman).")
      .def(py::init([](const DeckEstimatorParams& p) {
             RequireValid(p, "DeckEstimatorParams");
             return DeckEstimator(p);
           }),
           py::arg_v("params", DeckEstimatorParams(), "DeckEstimatorParams()"))
      .def("set_velocity_prior", &DeckEstimator::SetVelocityPrior, py::arg("v_w_m_s"),
           py::arg("sigma_m_s"))
      .def("clear_velocity_prior", &DeckEstimator::ClearVelocityPrior)
      .def("predict", &DeckEstimator::Predict, py::arg("t_s"), py::arg("v_uav_w_m_s"))
      .def(
          "update_ellipse",
          [](DeckEstimator& s, const Ellipse& e, double vf, const Eigen::Matrix3d& R_w_cam,
             const Eigen::Matrix3d& R_w_body) { return s.UpdateEllipse(e, vf, R_w_cam, R_w_body); },
          py::arg("ellipse_px"), py::arg("visible_fraction"), py::arg("R_w_cam"),
          py::arg("R_w_body"), "Ring update with the noise model's covariance.")
      .def(
          "update_ellipse_cov",
          [](DeckEstimator& s, const Ellipse& e, const EllipseCov& cov,
             const Eigen::Matrix3d& R_w_cam, const Eigen::Matrix3d& R_w_body) {
            return s.UpdateEllipse(e, cov, R_w_cam, R_w_body);
          },
          py::arg("ellipse_px"), py::arg("cov_px"), py::arg("R_w_cam"), py::arg("R_w_body"),
          "Ring update with a given 5x5 covariance.")
      .def("update_center", &DeckEstimator::UpdateCenter, py::arg("u_px"), py::arg("v_px"),
           py::arg("sigma_px"), py::arg("R_w_cam"), py::arg("R_w_body"))
      .def("update_nadir_range", &DeckEstimator::UpdateNadirRange, py::arg("range_m"),
           py::arg("R_w_body"))
      .def("estimate", &DeckEstimator::estimate)
      .def("predict_at", &DeckEstimator::PredictAt, py::arg("t_s"), py::arg("v_uav_w_m_s"))
      .def_property_readonly("initialized", &DeckEstimator::initialized)
      .def("reset", &DeckEstimator::Reset)
      .def_property_readonly("counters", &DeckEstimator::counters)
      .def_property_readonly("params", &DeckEstimator::params);
}

}  // namespace deck::py_bind
