/// \file
/// \brief `AprilTagFiducial`: an optional AprilTag at the deck's centre (libapriltag).
///
/// Families tag36h11 and tagStandard41h12. At short range the tag gives the deck centre (the
/// tag's centre), its identity and, with the camera intrinsics and the printed tag size, the
/// pose of the tag in the camera frame. libapriltag types stay out of this header.
///
/// \code
///   deck::AprilTagParams p;
///   p.tag_size_m = 0.20;                       // black border edge to edge
///   deck::AprilTagFiducial tags(p);
///   deck::AprilTagObservation o;
///   if (tags.Detect(view, &intrinsics, &o)) use(o.id, o.center_x_px, o.T_cam_tag_t_m);
/// \endcode
///
/// Detect is noexcept and deterministic (single thread). libapriltag allocates its work images
/// and result lists inside every call; that is the one per-frame allocation of deck::track and
/// it happens only when the tag is enabled.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "deck/core/camera.hpp"
#include "deck/core/image_view.hpp"

namespace deck {

enum class TagFamily { kTag36h11, kTagStandard41h12 };
const char* ToString(TagFamily f);

struct AprilTagParams {
  bool family_36h11 = true;          ///< look for tag36h11
  bool family_standard41h12 = true;  ///< look for tagStandard41h12
  /// libapriltag quad_decimate, [1, 8]: 2 halves the resolution of the quad search (faster;
  /// the tag at close range is large).
  double quad_decimate = 2.0;
  /// libapriltag quad_sigma (Gaussian blur before the quad search), px, [0, 5].
  double quad_sigma = 0.0;
  /// Largest corrected bit errors, [0, 3]. 2 is libapriltag's recommendation.
  int max_hamming = 1;
  /// Smallest decision margin accepted, >= 0 (rejects weak decodes).
  double min_decision_margin = 20.0;
  /// Only this id is accepted when >= 0; any id when -1.
  int accept_id = -1;
  /// Printed tag side (outer black border), m, > 0: scales the pose.
  double tag_size_m = 0.2;

  bool IsValid(std::string* why) const;
};

struct AprilTagObservation {
  bool found = false;
  TagFamily family = TagFamily::kTag36h11;
  int id = -1;
  int hamming = 0;
  double decision_margin = 0.0;
  double center_x_px = 0.0, center_y_px = 0.0;
  std::array<std::array<double, 2>, 4> corners_px{};  ///< libapriltag order, image px
  /// Pose of the tag in the camera frame (x right, y down, z forward), when intrinsics given.
  bool pose_valid = false;
  std::array<double, 9> R_cam_tag{};    ///< row-major rotation
  std::array<double, 3> t_cam_tag_m{};  ///< tag centre in the camera frame, m
  double pose_error = 0.0;              ///< libapriltag's object-space error
};

class AprilTagFiducial {
 public:
  /// Params must be valid (DECK_ENSURE).
  explicit AprilTagFiducial(const AprilTagParams& params = AprilTagParams());
  ~AprilTagFiducial();
  AprilTagFiducial(AprilTagFiducial&&) noexcept;
  AprilTagFiducial& operator=(AprilTagFiducial&&) noexcept;
  AprilTagFiducial(const AprilTagFiducial&) = delete;
  AprilTagFiducial& operator=(const AprilTagFiducial&) = delete;

  /// Best tag (largest decision margin) passing the params. `intrinsics` may be null (no pose).
  bool Detect(const ImageView& image, const CameraIntrinsics* intrinsics,
              AprilTagObservation* out) noexcept;

  const AprilTagParams& params() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deck
