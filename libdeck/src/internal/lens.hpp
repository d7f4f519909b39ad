// Detection through a distorting lens (private to the detector). An ellipse is an ellipse only
// in the undistorted image, so the edge points are undistorted between the edge stage and the
// arc stage (arcs, grouping and fitting then see true ellipses); each fitted candidate goes
// back to the frame as the least-squares ellipse of its distorted outline, so that validation,
// verification and the refits that sample the frame work on the original pixels unchanged;
// the deck found is finally measured again on the frame and fitted in undistorted pixels.
//
// Coordinates of the ellipse stages may be those of a reduced working image: full-image px =
// off + scale * p. Every function here takes that mapping.
#pragma once

#include <vector>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"
#include "deck/core/undistort_map.hpp"
#include "deck/edges/edge_extractor.hpp"
#include "deck/ellipses/ellipse_fit.hpp"

namespace deck::internal {

/// Working-image px <-> full-image px.
struct StageFrame {
  double scale = 1.0, off_x = 0.0, off_y = 0.0;
};

/// The hook between the edge and the arc stage: `in` with positions undistorted and gradients
/// carried along (covectors: g_u = J^T g_d, J the distortion's Jacobian), into *out (reused).
/// Points the lens cannot undistort are dropped from their chain (chains are rebuilt). Returns
/// *out. No allocation once warm.
void UndistortEdgePoints(const UndistortMap& lens, const StageFrame& f,
                         const std::vector<EdgePoint>& in, const std::vector<EdgeChain>& chains,
                         std::vector<EdgePoint>* out, std::vector<EdgeChain>* out_chains) noexcept;

/// An undistorted candidate (working px) -> the least-squares ellipse through its distorted
/// outline (working px), the outline cut where its squared normalised radius exceeds `max_r2`
/// (the lens's fold, UndistortMap::max_radius2). False when that fit fails.
bool ToFrameEllipse(const CameraModel& cam, double max_r2, const StageFrame& f,
                    const Ellipse& undistorted, Ellipse* frame) noexcept;

/// A frame ellipse (full-image px) -> the least-squares ellipse of its outline mapped to
/// undistorted px point by point, where the outline lies in the w x h frame (a border-cut
/// ring's ellipse beyond the frame is extrapolated, and mapping it near a strong lens's fold
/// would magnify the extrapolation). No image measurement: for a prediction, or as the start
/// of RefitUndistorted. False when too little of the outline maps.
bool MapFrameEllipse(const UndistortMap& lens, const Ellipse& frame, int w, int h,
                     Ellipse* undistorted) noexcept;

struct LensRefitBuffers {
  std::vector<Point2f> pts;  // undistorted edge points
  std::vector<float> g;      // their undistorted px per frame px across the curve
};

/// Final measurement of a found deck: edge points of the ring's outer edge (dark inside) found
/// across its outline in the frame (sub-pixel gradient maxima), undistorted and fitted in
/// undistorted px. `frame_ellipse` is the detector's ellipse (full-image px); on success
/// *undistorted receives the fit and *frame_ellipse is replaced by the least-squares ellipse of
/// its distorted outline (the same definition as the synthesizer's truth). On too little
/// evidence both are derived from `frame_ellipse` by mapping its outline. Returns false only
/// when no undistorted ellipse could be formed.
bool RefitUndistorted(const ImageView& im, const UndistortMap& lens, Ellipse* frame_ellipse,
                      Ellipse* undistorted, LensRefitBuffers* buf) noexcept;

}  // namespace deck::internal
