/// \file
/// \brief Proportional gimbal pitch law keeping the deck at its desired image row (Eq. 3).
///
/// The paper's Eq. 3, delta = k |s_c* - s_c|, gives a magnitude only. A pitch axis can only
/// move the deck along the image column, so the default law uses the signed vertical
/// error: pitch_rate = -k (y_c - y_c*), with y in normalised units (~rad), positive pitch
/// raising the optical axis (frames: deck/servo/frames.hpp). A deck below its desired
/// position therefore pitches the camera down. `GimbalLaw::kPaperNorm` uses the paper's
/// magnitude |s_c* - s_c| with the sign of the vertical error.
///
/// The desired centre s_c* carries the offset that compensates for the gimbal not being at
/// the body centre: pass `Ibvs::DesiredEllipse()`'s centre to `SetDesiredCenterPx`.
///
/// \code
///   deck::GimbalController gimbal(deck::GimbalParams{}, K);
///   gimbal.SetDesiredCenterPx(ibvs->DesiredEllipse().cx, ibvs->DesiredEllipse().cy);
///   deck::GimbalCommand g = gimbal.Compute(tracked_ellipse, current_pitch_rad, 1.0 / 30.0);
///   if (g.ok) send_gimbal_pitch(g.pitch_setpoint_rad);
/// \endcode
#pragma once

#include <string>

#include "deck/core/camera.hpp"
#include "deck/core/ellipse.hpp"

namespace deck {

enum class GimbalLaw {
  kVertical,   ///< signed vertical error (default)
  kPaperNorm,  ///< paper Eq. 3 magnitude, signed by the vertical error
};

struct GimbalParams {
  GimbalLaw law = GimbalLaw::kVertical;
  /// Proportional gain k, 1/s, > 0: pitch rate per unit of normalised image error.
  double k_1_s = 3.0;
  /// Max |pitch rate|, rad/s, > 0 (Zenmuse X3 is specified at up to 120 deg/s).
  double max_pitch_rate_rad_s = 2.0;
  /// Mechanical pitch range, rad; min < max. X3: -90 deg (down) to +30 deg.
  double min_pitch_rad = -1.5707963267948966;
  double max_pitch_rad = 0.5235987755982988;
  /// Desired centre offset from the principal point, px, used until SetDesiredCenterPx.
  double desired_offset_x_px = 0.0;
  double desired_offset_y_px = 0.0;
  bool IsValid(std::string* why) const;
};

struct GimbalCommand {
  bool ok = false;                  ///< false: ellipse, pitch or dt not finite/valid; hold
  double pitch_rate_rad_s = 0.0;    ///< saturated rate command
  double pitch_setpoint_rad = 0.0;  ///< current + rate * dt, clipped to the pitch range
  double error_y_norm = 0.0;        ///< y_c - y_c*, normalised
  bool saturated = false;
};

/// Stateless apart from the desired centre. Not thread-safe.
class GimbalController {
 public:
  /// Params and intrinsics must be valid (DECK_ENSURE).
  GimbalController(const GimbalParams& params, const CameraIntrinsics& K);
  void SetDesiredCenterPx(double u, double v);
  double desired_u_px() const { return u_star_; }
  double desired_v_px() const { return v_star_; }
  /// One step. `dt_s` > 0 is the control period. Never throws.
  GimbalCommand Compute(const Ellipse& deck_px, double current_pitch_rad, double dt_s) const;

 private:
  GimbalParams p_;
  CameraIntrinsics K_;
  double u_star_ = 0.0, v_star_ = 0.0;
};

}  // namespace deck
