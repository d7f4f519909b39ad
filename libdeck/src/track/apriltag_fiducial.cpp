#include "deck/track/apriltag_fiducial.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>
#include <apriltag/common/matd.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagStandard41h12.h>

#include <cmath>
#include <cstdlib>

#include "deck/core/status.hpp"

namespace deck {

const char* ToString(TagFamily f) {
  return f == TagFamily::kTag36h11 ? "tag36h11" : "tagStandard41h12";
}

bool AprilTagParams::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!family_36h11 && !family_standard41h12)
    return fail("family_36h11 / family_standard41h12: enable at least one family");
  if (!(std::isfinite(quad_decimate) && quad_decimate >= 1 && quad_decimate <= 8))
    return fail("quad_decimate must be in [1, 8]");
  if (!(std::isfinite(quad_sigma) && quad_sigma >= 0 && quad_sigma <= 5))
    return fail("quad_sigma must be in [0, 5]");
  if (max_hamming < 0 || max_hamming > 3) return fail("max_hamming must be in [0, 3]");
  if (!(std::isfinite(min_decision_margin) && min_decision_margin >= 0))
    return fail("min_decision_margin must be >= 0");
  if (accept_id < -1) return fail("accept_id must be >= -1");
  if (!(std::isfinite(tag_size_m) && tag_size_m > 0)) return fail("tag_size_m must be > 0");
  return true;
}

struct AprilTagFiducial::Impl {
  AprilTagParams p;
  apriltag_detector_t* td = nullptr;
  apriltag_family_t* f36 = nullptr;
  apriltag_family_t* f41 = nullptr;

  explicit Impl(const AprilTagParams& params) : p(params) {
    td = apriltag_detector_create();
    td->quad_decimate = static_cast<float>(p.quad_decimate);
    td->quad_sigma = static_cast<float>(p.quad_sigma);
    td->nthreads = 1;  // deterministic, one per thread like the rest of deck
    td->refine_edges = true;
    if (p.family_36h11) {
      f36 = tag36h11_create();
      apriltag_detector_add_family_bits(td, f36, p.max_hamming);
    }
    if (p.family_standard41h12) {
      f41 = tagStandard41h12_create();
      apriltag_detector_add_family_bits(td, f41, p.max_hamming);
    }
  }
  ~Impl() {
    if (td) apriltag_detector_destroy(td);
    if (f36) tag36h11_destroy(f36);
    if (f41) tagStandard41h12_destroy(f41);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
};

AprilTagFiducial::AprilTagFiducial(const AprilTagParams& params) {
  std::string why;
  DECK_ENSURE(params.IsValid(&why), why.c_str());
  impl_ = std::make_unique<Impl>(params);
}
AprilTagFiducial::~AprilTagFiducial() = default;
AprilTagFiducial::AprilTagFiducial(AprilTagFiducial&&) noexcept = default;
AprilTagFiducial& AprilTagFiducial::operator=(AprilTagFiducial&&) noexcept = default;
const AprilTagParams& AprilTagFiducial::params() const noexcept { return impl_->p; }

bool AprilTagFiducial::Detect(const ImageView& image, const CameraIntrinsics* K,
                              AprilTagObservation* out) noexcept {
  *out = AprilTagObservation();
  if (image.empty()) return false;
  Impl& m = *impl_;
  // libapriltag reads the pixels through its own header struct; it does not write them.
  image_u8_t im = {image.width, image.height, static_cast<int32_t>(image.stride_bytes),
                   const_cast<uint8_t*>(image.data)};
  zarray_t* dets = apriltag_detector_detect(m.td, &im);
  if (!dets) return false;
  apriltag_detection_t* best = nullptr;
  for (int i = 0; i < zarray_size(dets); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(dets, i, &d);
    if (d->hamming > m.p.max_hamming || d->decision_margin < m.p.min_decision_margin) continue;
    if (m.p.accept_id >= 0 && d->id != m.p.accept_id) continue;
    if (!best || d->decision_margin > best->decision_margin) best = d;
  }
  if (best) {
    out->found = true;
    out->family = best->family == m.f36 ? TagFamily::kTag36h11 : TagFamily::kTagStandard41h12;
    out->id = best->id;
    out->hamming = best->hamming;
    out->decision_margin = best->decision_margin;
    out->center_x_px = best->c[0];
    out->center_y_px = best->c[1];
    for (int k = 0; k < 4; ++k) out->corners_px[k] = {best->p[k][0], best->p[k][1]};
    std::string why;
    if (K && K->IsValid(&why)) {
      apriltag_detection_info_t info{best, m.p.tag_size_m, K->fx, K->fy, K->cx, K->cy};
      apriltag_pose_t pose{nullptr, nullptr};
      const double err = estimate_tag_pose(&info, &pose);
      if (pose.R && pose.t) {
        for (int i = 0; i < 9; ++i) out->R_cam_tag[i] = MATD_EL(pose.R, i / 3, i % 3);
        for (int i = 0; i < 3; ++i) out->t_cam_tag_m[i] = MATD_EL(pose.t, i, 0);
        out->pose_error = err;
        out->pose_valid = std::isfinite(err);
      }
      // The Debian libapriltag does not export matd_destroy; a matd_t is one calloc'd block
      // (header plus flexible array), which is exactly what matd_destroy frees.
      std::free(pose.R);
      std::free(pose.t);
    }
  }
  apriltag_detections_destroy(dets);
  return out->found;
}

}  // namespace deck
