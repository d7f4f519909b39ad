/// \file
/// \brief Geometric (orthogonal-distance) ellipse refinement with a robust loss, in Ceres.
///
/// Takes a coarse ellipse (from the detector or the tracker) and polishes it to sub-pixel
/// accuracy, either on sub-pixel edge points the caller already has (`Refine`) or on the
/// image itself (`RefineOnImage`, which searches the edge along the normals of the coarse
/// ellipse first). The cost is the sum over points of rho(d_i^2), d_i the signed orthogonal
/// distance (px, positive outside) from point i to the ellipse, rho a Huber or Cauchy loss.
///
/// \code
///   deck::EllipseRefinerParams params;           // defaults suit the MBZIRC outer ring edge
///   params.polarity = deck::EdgePolarity::kDarkInside;
///   deck::EllipseRefiner refiner(params);        // reuse it frame after frame
///   deck::Ellipse refined;
///   deck::RefineSummary summary;
///   refiner.RefineOnImage(view, coarse, &refined, &summary);
///   if (summary.usable) use(refined); else use(coarse);
///   std::puts(summary.BriefReport().c_str());
/// \endcode
///
/// Design notes
/// - Orthogonal distance: each residual solves its foot point on the ellipse by a nested,
///   safeguarded Newton solve on the ellipse parameter t. The derivative of the distance with
///   respect to the five ellipse parameters is then analytic and exact: at the foot point the
///   distance is stationary in t (envelope theorem, the implicit-function derivative dt/dp
///   multiplies a zero), so dd/dp = -n . dX(t*, p)/dp with n the unit normal. This keeps the
///   problem at 5 unknowns with one scalar residual per point, instead of 5 + n unknowns when
///   each t_i is a parameter. The Jacobian is verified against numeric differences with
///   `ceres::GradientChecker` in the unit test. Each point's foot is warm-started from the
///   previous evaluation, so the nested solve costs one or two Newton steps.
/// - One residual block per point with the Ceres loss attached (Ceres' Triggs correction).
///   A single block holding all points with a hand-applied square-root loss was tried: less
///   Ceres bookkeeping per evaluation, but 5-10 iterations instead of 3 and no faster.
/// - Per frame, the refiner reuses its point and profile buffers, its cost functions and one
///   persistent `ceres::Problem` (one residual block per cost; blocks beyond the frame's
///   points are switched off, not removed). They grow to the largest frame and stay. Ceres
///   still allocates inside every `ceres::Solve`: the reduced program, evaluator, dense
///   linear-solver workspace and `Solver::Summary` fields, about 100 operator-new calls and
///   50 KB per `RefineOnImage` with 128 points (measured; 500 calls when the Problem was built
///   per frame). No public Ceres API avoids those.
/// - Deterministic: Ceres runs single-threaded with a dense QR solver; no randomness.
/// - No exception leaves `Refine` / `RefineOnImage`; a failure gives `usable == false` and a
///   message in `RefineSummary::message`, and `*out` is then set to the initial ellipse.
/// - Not thread-safe: one refiner per thread.
#pragma once

#include <memory>
#include <string>

#include "deck/core/ellipse.hpp"
#include "deck/core/image_view.hpp"

namespace deck {

/// Robust loss applied to each point's orthogonal distance.
enum class RobustLoss {
  kNone,    ///< plain least squares (no outlier rejection)
  kHuber,   ///< quadratic below the scale, linear above; mild, convex
  kCauchy,  ///< log(1 + (d/s)^2); strong down-weighting of far outliers, not convex
};

/// Which way the intensity steps across the edge being refined, going outwards.
enum class EdgePolarity {
  kDarkInside,    ///< dark inside, bright outside (outer edge of the MBZIRC black ring)
  kBrightInside,  ///< bright inside, dark outside (e.g. the inner edge of the ring)
  kAny,           ///< either; takes the strongest gradient magnitude
};

struct EllipseRefinerParams {
  /// Robust loss on the orthogonal distance. Cauchy when the band can hold other edges.
  RobustLoss loss = RobustLoss::kHuber;
  /// Scale of the robust loss, px (> 0). Around 2-3x the edge-point noise; 1 px suits
  /// sub-pixel edges on sharp images, raise it on blurred or noisy frames.
  double loss_scale_px = 1.0;
  /// Ceres iterations per solve, [1, 1000]. The problem has 5 unknowns; 4-10 are typical.
  int max_iterations = 25;
  /// Minimum points (finite, inside the image) needed for a usable result, [5, 100000].
  int min_points = 12;
  /// Lower bound on each semi-axis during the solve, px (> 0).
  double min_semi_axis_px = 2.0;

  // --- edge-point search, RefineOnImage only ---
  /// Half-width of the search band along each normal of the initial ellipse is
  /// `search_band_px + search_band_frac * max(a, b)`: it must cover the initial error, centre
  /// error plus axis error, which grows with the ellipse. Defaults cover 2 px + 5%. The band
  /// is capped at half the smaller semi-axis (and is at least 1 px).
  double search_band_px = 4.0;     ///< fixed part, px, (0, 100]
  double search_band_frac = 0.06;  ///< part proportional to the larger semi-axis, [0, 0.5]
  /// Half-width of the band for the passes after the first, px, (0, 100].
  double refine_band_px = 2.0;
  /// Collect-and-solve passes, [1, 5]. Pass 2+ re-searches around the refined ellipse with
  /// `refine_band_px`, so that edge points come from the normals of a nearly exact ellipse.
  /// One pass already meets the issue-4 accuracy on synthetic rings (0.008 px, 0.01%); use 2
  /// when the initial ellipse can be off by more than a few percent, at about 1.5x the cost.
  int passes = 1;
  /// Normals sampled around the ellipse (uniform in the ellipse parameter), [8, 4096].
  int num_normals = 128;
  /// Spacing of the intensity profile along a normal, px, [0.1, 2]. 1 px was both cheaper and
  /// more accurate than 0.5 px on synthetic rings (bilinear samples between pixel centres
  /// smooth the profile unevenly and bias the parabolic peak).
  double profile_step_px = 1.0;
  /// Minimum directional gradient at the edge, gray levels per px (>= 0).
  double min_gradient = 8.0;
  /// Maximum angle between the image gradient at the edge and the expected normal, deg,
  /// (0, 90]. Also rejects edges of the wrong polarity.
  double max_normal_angle_deg = 35.0;
  /// Expected polarity of the edge.
  EdgePolarity polarity = EdgePolarity::kDarkInside;

  /// True when every field is in range; otherwise `*why` names the field and the rule.
  bool IsValid(std::string* why) const;
};

/// What one refinement did. `usable` is the only field callers must check.
struct RefineSummary {
  bool usable = false;      ///< result can replace the initial ellipse
  int iterations = 0;       ///< Ceres iterations, summed over passes
  double initial_cost = 0;  ///< Ceres cost (0.5 sum rho(d^2)) at the start of the last pass
  double final_cost = 0;    ///< Ceres cost at the end of the last pass
  double rms_px = 0;        ///< RMS orthogonal distance of the points at the result, px
  int points_found = 0;     ///< points offered (given, or found on the image) in the last pass
  int points_used = 0;      ///< finite points that entered the last solve
  int passes = 0;           ///< solves done
  std::string message;      ///< why it is not usable, or the Ceres termination message

  /// One line: usable flag, points, iterations, costs, rms.
  std::string BriefReport() const;
};

class EllipseRefiner {
 public:
  /// Invalid params are not fatal: every call then returns usable == false with the reason.
  explicit EllipseRefiner(const EllipseRefinerParams& params = {});
  ~EllipseRefiner();
  EllipseRefiner(EllipseRefiner&&) noexcept;
  EllipseRefiner& operator=(EllipseRefiner&&) noexcept;
  EllipseRefiner(const EllipseRefiner&) = delete;
  EllipseRefiner& operator=(const EllipseRefiner&) = delete;

  const EllipseRefinerParams& params() const;

  /// Refines `init` on `n` points `xy` = {x0, y0, x1, y1, ...} (px). Non-finite points are
  /// skipped. `*out` is always written (the initial ellipse when not usable); `summary` may be
  /// null. Returns summary.usable. The result is in canonical form (a >= b, theta in [0, pi)).
  /// The refiner's Ceres problem grows to the largest n seen and keeps its size (unused
  /// blocks still cost a little per evaluation): keep n near `num_normals`.
  bool Refine(const Ellipse& init, const double* xy, int n, Ellipse* out,
              RefineSummary* summary) noexcept;

  /// Finds sub-pixel edge points along the normals of `init` (see the search params), skipping
  /// normals that leave the image, then refines on them; repeats for `passes`. A pass whose
  /// result moved the centre or a semi-axis by more than its search band is not usable.
  bool RefineOnImage(const ImageView& img, const Ellipse& init, Ellipse* out,
                     RefineSummary* summary) noexcept;

  /// Edge points found by the last `RefineOnImage` pass, {x0, y0, x1, y1, ...}, px; valid
  /// until the next call. For debugging and tests.
  const double* last_points() const;
  int last_num_points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Signed orthogonal distance from (x, y) to the ellipse, px, positive outside; `t_foot`
/// (may be null) receives the ellipse parameter of the foot point. Exposed for tests and tools.
double SignedDistanceToEllipse(const Ellipse& e, double x, double y, double* t_foot = nullptr);

}  // namespace deck
