// The truck-pass scene seen by the onboard camera, rendered with OpenCV (not installed).
// Ground texture by homography warp, truck box by back-face-culled, near-clipped polygons, the
// deck by deck::synth::RenderDeck, then the UAV's shadow, light, sun glare, motion blur,
// noise and a JPEG round trip. Deterministic for a given seed.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "deck/core/camera.hpp"
#include "deck/core/camera_model.hpp"
#include "deck/synth/deck_pattern_render.hpp"
#include "sim/geometry.hpp"

namespace deck::sim::internal {

/// What the renderer needs of the world at one instant (world frame: x road, y right, z down).
struct SceneState {
  Pose T_w_cam;    ///< camera pose (optical frame); it may roll
  Pose T_w_truck;  ///< truck body frame: origin at the roof centre, x forward
  Eigen::Vector3d uav_w = Eigen::Vector3d::Zero();  ///< UAV body origin, for the shadow
  double uav_yaw_rad = 0.0;
  std::array<double, 2> blur_px{0.0, 0.0};  ///< image motion during the exposure, px
  double illumination = 1.0;                ///< global gain
  double glare_level = 0.0;                 ///< specular blob peak, grey levels (0 = none)
  double noise_sigma = 2.0;
};

struct SceneConfig {
  CameraIntrinsics K;
  /// Optional lens (K.width > 0 and a distortion model): its K must be `K` in OpenCV's pixel
  /// convention (cx, cy 0.5 less, same fx, fy and size). The scene is rendered through a
  /// pinhole on a canvas large enough to hold the undistorted image of the whole frame, then
  /// remapped into the frame with a table built once; the light effects, noise and JPEG are
  /// applied to the distorted frame.
  CameraModel lens;
  double road_width_m = 3.0;
  double road_curvature_1_m = 0.0;
  double truck_length_m = 3.0, truck_width_m = 1.5, truck_height_m = 1.5;
  double deck_x_in_truck_m = -0.7;  ///< deck centre along the truck x from the roof centre
  synth::DeckPatternSpec deck;
  int deck_supersample = 2;
  Eigen::Vector3d sun_dir_w{0.3, 0.2, -0.93};             ///< unit, towards the sun (z down)
  double ground_x_min_m = -80.0, ground_x_max_m = 320.0;  ///< textured extent along x
  double ground_half_width_m = 40.0;
  double texture_m_per_px = 0.05;
  bool shadow = true;
  int jpeg_quality = 85;
};

class SceneRenderer {
 public:
  SceneRenderer(const SceneConfig& config, std::uint64_t seed);
  /// Renders into *out (CV_8UC1, K.width x K.height). `deck_coverage` (optional) receives the
  /// fraction of the ring centre's pixel covered by the deck (for scoring only).
  void Render(const SceneState& s, cv::Mat* out);

 private:
  void DrawTruck(const SceneState& s, cv::Mat* img);
  void DrawShadow(const SceneState& s);
  void BuildLensMap();
  SceneConfig c_;
  CameraIntrinsics Kc_;  // the pinhole canvas (= K without a lens)
  bool lens_ = false;
  cv::Mat map_x_, map_y_;  // frame px -> canvas px (CV_32F), with a lens
  cv::Mat canvas_, canvas_cov_, canvas_shadow_;
  std::uint64_t seed_;
  cv::RNG rng_;
  cv::Mat texture_;  // CV_8UC1 ground texture
  cv::Mat frame_, coverage_, shadow_mask_, lit_, noise_, kernel_;
  cv::Mat vignette_;  // CV_32F
  std::vector<unsigned char> jpeg_;
  int frame_index_ = 0;
};

}  // namespace deck::sim::internal
