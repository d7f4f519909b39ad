/// \file
/// \brief Seeded synthesis of annotated MBZIRC-like frames: random views and close-range descents.
///
/// Each frame is a textured ground (asphalt, grass or dirt, road lines, clutter, shadows) with
/// the deck warped by the homography of a random pinhole camera, then occluders, glare,
/// brightness/contrast, blur and noise. The ground truth is exact: the image of the ring's outer
/// circle is the conic H^-T C H^-1 (`ProjectCircle`), written in the annotation convention, and
/// the image of the deck centre H (0, 0, 1) is kept apart (it is not the ellipse centre).
/// Frame i depends only on (seed, i) in independent mode, so any frame can be re-rendered alone;
/// a close-range sequence depends only on the seed.
///
/// \code
///   deck::synth::SynthParams p;
///   p.seed = 7;
///   p.frames = 100;
///   std::string why;
///   if (!p.IsValid(&why)) { /* report why */ }
///   deck::synth::Synthesizer synth(p);
///   deck::synth::SynthFrame f;
///   for (int i = 0; i < p.frames; ++i) {
///     synth.Render(i, &f);                // f.image CV_8UC1, f.truth
///     deck::AnnotatedEllipse row = f.truth.annotation;   // what ground_truth.txt holds
///   }
/// \endcode
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "deck/core/camera_model.hpp"
#include "deck/core/ellipse.hpp"
#include "deck/core/status.hpp"
#include "deck/core/undistort_map.hpp"
#include "deck/synth/deck_pattern_render.hpp"

namespace deck::synth {

/// Camera path of a close-range descent (one sequence): the camera starts high and off-centre
/// and comes down over the deck until the ring fills and overflows the view.
struct CloseRangeParams {
  double start_distance_m = 9.0;  ///< camera height above the deck at frame 0, m, > end
  double end_distance_m = 0.45;   ///< height at the last frame, m, > 0.1
  double start_offset_m = 2.5;    ///< max horizontal offset from the deck at frame 0, m, >= 0
  double max_tilt_deg = 8.0;      ///< camera wobble about level, deg, [0, 30]
  double deck_height_m = 1.4;     ///< deck above the ground (vehicle roof), m, >= 0

  bool IsValid(std::string* why) const;
};

/// Everything the synthesizer draws, with defaults close to the real MBZIRC frames.
struct SynthParams {
  std::uint64_t seed = 1;  ///< all randomness derives from it
  int frames = 100;        ///< frames per set (or per sequence), >= 1
  int width = 640;         ///< image width, px, [64, 4096]
  int height = 360;        ///< image height, px, [64, 4096]
  double hfov_deg = 80.0;  ///< horizontal field of view, deg, (10, 150); unused with `camera`

  /// Optional camera with lens distortion. When `camera.K.width > 0` its intrinsics replace
  /// hfov_deg (its frame size must equal width x height) and, with `apply_distortion`, frames
  /// are rendered through its distortion model: the original (distorted) frame the lens
  /// delivers. Views are drawn in the pinhole image of its K, so one seed gives the same 3D
  /// scenes with and without distortion (`apply_distortion = false`): the undistorted render
  /// of the same scenes.
  deck::CameraModel camera;
  bool apply_distortion = true;

  // --- what is in view (independent mode) ---
  double negative_probability = 0.2;      ///< frames without the deck, [0, 1]
  double border_cut_probability = 0.15;   ///< positives whose ring ellipse is cut by the border
  double partial_probability = 0.1;       ///< positives partly occluded (limb, pole, box), [0, 1]
  double thin_pattern_probability = 0.1;  ///< positives drawn with DeckPatternSpec::Thin()
  double min_ring_radius_px = 10.0;       ///< smallest outer-ring radius in view, px, > 2
  double max_ring_radius_px = 200.0;      ///< largest, px, >= min
  double max_tilt_deg = 55.0;             ///< deck normal vs. line of sight, deg, [0, 80)

  // --- image degradations, each drawn uniformly in its range per frame ---
  double noise_sigma_min = 1.0;          ///< additive Gaussian noise sigma, grey levels, >= 0
  double noise_sigma_max = 6.0;          ///< >= noise_sigma_min
  double blur_sigma_max = 1.2;           ///< Gaussian blur sigma up to this, px, [0, 10]
  double motion_blur_probability = 0.1;  ///< [0, 1]
  double motion_blur_max_px = 7.0;       ///< length of the motion blur kernel, px, [1, 50]
  double brightness_min = -30.0;         ///< offset added, grey levels, [-255, 255]
  double brightness_max = 30.0;          ///< >= brightness_min
  double contrast_min = 0.7;             ///< gain about mid-grey, > 0
  double contrast_max = 1.2;             ///< >= contrast_min
  double glare_probability = 0.1;        ///< a bright blob (sun glint), [0, 1]
  double shadow_probability = 0.3;       ///< a cast shadow across the ground (and maybe the deck)

  int jpeg_quality = 92;  ///< writing only, [1, 100]

  // --- close-range descent ---
  bool close_range = false;  ///< render one descent sequence instead of independent views
  CloseRangeParams close_range_params;

  bool IsValid(std::string* why) const;
};

/// Exact truth of one frame.
struct FrameTruth {
  bool has_target = false;  ///< the deck is (at least partly) in view
  bool annotated = false;   ///< the ring image is a real ellipse (else write -1 like the files)
  /// Image of the ring's outer edge in the frame's pixels. Through a distorting lens the ring's
  /// image is not an ellipse: this is then the least-squares ellipse through the distorted
  /// outline (what an annotator draws on the frame, and what the detector reports as
  /// `DeckDetection::ellipse`).
  deck::Ellipse ring_outer;
  deck::AnnotatedEllipse annotation;  ///< same, annotation convention (W <= H, degrees)
  /// The exact ellipse in undistorted px (the pinhole image of the camera's K); equal to
  /// ring_outer without distortion.
  deck::Ellipse ring_outer_undistorted;
  bool center_valid = false;                ///< the deck centre is in front of the camera
  double center_x_px = 0, center_y_px = 0;  ///< image of the deck centre (frame px)
  /// The deck in the camera frame (x right, y down, z forward, m): centre and unit normal of
  /// the deck plane pointing towards the camera.
  std::array<double, 3> p_cam_deck_m{}, n_cam_deck{};
  bool border_cut = false;    ///< the ring ellipse is not wholly inside the image
  bool occluded = false;      ///< an occluder, shadow or glare covers part of the deck
  bool thin_pattern = false;  ///< drawn with DeckPatternSpec::Thin()
  double distance_m = 0;      ///< camera to deck centre, m
  Homography H_img_deck{};    ///< deck metres -> pixels (undistorted px with a lens)
};

/// One rendered frame; buffers are reused across calls.
struct SynthFrame {
  cv::Mat image;           ///< CV_8UC1, width x height
  cv::Mat deck_coverage;   ///< CV_8UC1, fraction of each pixel the deck covers (before occluders)
  cv::Mat occlusion_mask;  ///< CV_8UC1, 255 where an occluder, shadow or glare was drawn over it
  FrameTruth truth;
};

/// Renders frames for a validated SynthParams. Not thread-safe; one per thread.
class Synthesizer {
 public:
  explicit Synthesizer(const SynthParams& params);
  const SynthParams& params() const { return params_; }

  /// Renders frame `index` (0 <= index < frames). Returns false on invalid params or index.
  bool Render(int index, SynthFrame* out);

 private:
  SynthParams params_;
  bool valid_ = false;
  deck::UndistortMap lens_;  // built when frames are rendered through a distortion
  cv::Mat work_, layer_, ground_texture_;
};

/// Renders params.frames frames into `dir` (created if needed): frameNNNN.jpg (three identical
/// channels, like the real files), ground_truth.txt (the 7 standard columns, 3 decimals) and
/// deck_centers.txt (deck-centre image, flags, distance and H per frame) and deck_pose.txt
/// (the undistorted ring ellipse in the annotation convention and the deck's pose in the camera
/// frame: x_m y_m z_m, normal nx ny nz). `positives` and
/// `border_cut` (optional) receive counts. Errors name the path that failed.
deck::Status WriteSynthSet(const SynthParams& params, const std::string& dir,
                           int* positives = nullptr, int* border_cut = nullptr);

}  // namespace deck::synth
