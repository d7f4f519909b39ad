// Bindings of the detector chain: stage params, DeckDetector, EllipseDetector, DeckVerifier.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "bind_util.hpp"
#include "deck/detector.hpp"
#include "deck/ellipses/ellipse_detector.hpp"
#include "deck/verify/deck_pattern.hpp"

namespace deck::py_bind {

namespace {

RectI RoiOrFull(const std::optional<RectI>& roi, const ImageView& v) {
  return roi ? *roi : RectI{0, 0, v.width, v.height};
}

// DeckDetector plus a lock: Python threads may share one detector (calls are serialised,
// the GIL is released while C++ works, so other Python threads keep running).
struct PyDeckDetector {
  explicit PyDeckDetector(const DeckDetectorParams& p) : det(p) {}
  PyDeckDetector(const DeckDetectorParams& p, const CameraModel& c) : det(p, c) {}
  DeckDetector det;
  DetectionStats last_stats;
  std::mutex mu;

  std::pair<DeckDetection, DetectionStats> Run(const py::handle& image,
                                               const std::optional<RectI>& roi) {
    GrayInput in(image, "image");
    DeckDetection d;
    DetectionStats stats;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mu);
      d = roi ? det.Detect(in.view(), *roi, &stats) : det.Detect(in.view(), &stats);
      last_stats = stats;
    }
    return {d, stats};
  }
};

struct PyEllipseDetector {
  explicit PyEllipseDetector(const EllipseDetectorParams& p) : det(p) {}
  EllipseDetector det;
  EllipseDetectorStats last_stats;
  std::mutex mu;
};

// Typed so that the signature (help, stubs) reads `-> DeckDetection | None`.
std::optional<DeckDetection> DetectionOrNone(const DeckDetection& d) {
  return d.found ? std::optional<DeckDetection>(d) : std::nullopt;
}

}  // namespace

void BindDetector(py::module_& m) {
  py::enum_<Polarity>(m, "Polarity", "Which side of a curve is darker.")
      .value("BRIGHT_INSIDE", kBrightInside, "bright inside, dark outside")
      .value("ANY", kAnyPolarity, "either")
      .value("DARK_INSIDE", kDarkInside, "dark inside (outer edge of the black ring)");

  auto edges =
      StructBinder<EdgeParams>(m, "EdgeParams", "Edge stage: Sobel + hysteresis + chaining.")
          .field("low_threshold", &EdgeParams::low_threshold,
                 "hysteresis low threshold on |gx|+|gy| (0..2040); lower for low contrast")
          .field("high_threshold", &EdgeParams::high_threshold,
                 "hysteresis high threshold (seeds), >= low_threshold")
          .field("presmooth", &EdgeParams::presmooth,
                 "binomial 3x3 smoothing before the gradient (suppresses texture)")
          .field("min_chain_pixels", &EdgeParams::min_chain_pixels,
                 "shorter chains are dropped, >= 2")
          .done();
  AddValidity(edges);

  auto arcs =
      StructBinder<ArcParams>(m, "ArcParams", "Arc stage: polylines split into smooth arcs.")
          .field("polyline_tolerance_px", &ArcParams::polyline_tolerance_px,
                 "Douglas-Peucker tolerance, px, (0, 5]")
          .field("max_turn_rad", &ArcParams::max_turn_rad, "largest turn at a vertex, rad")
          .field("corner_sagitta_factor", &ArcParams::corner_sagitta_factor, "corner test factor")
          .field("min_corner_turn_rad", &ArcParams::min_corner_turn_rad,
                 "long-segment corner test applies above this turn, rad")
          .field("inflection_min_turn_rad", &ArcParams::inflection_min_turn_rad,
                 "smallest turn counted for an inflection, rad")
          .field("min_length_px", &ArcParams::min_length_px, "shortest arc kept, px")
          .field("min_total_turn_rad", &ArcParams::min_total_turn_rad,
                 "smallest total turn of an arc, rad")
          .field("min_gradient_consistency", &ArcParams::min_gradient_consistency,
                 "smallest share of gradients agreeing with the arc's polarity")
          .done();
  AddValidity(arcs);

  auto groups =
      StructBinder<GroupParams>(m, "GroupParams", "Arc grouping stage.")
          .field("max_arcs", &GroupParams::max_arcs, "longest arcs considered")
          .field("max_groups", &GroupParams::max_groups, "groups formed at most")
          .field("single_arc_min_turn_rad", &GroupParams::single_arc_min_turn_rad,
                 "a single arc is fitted alone when it turns at least this, rad")
          .field("chord_tolerance_px", &GroupParams::chord_tolerance_px, "chord test tolerance, px")
          .field("max_pair_distance_px", &GroupParams::max_pair_distance_px,
                 "largest distance between paired arcs, px")
          .done();
  AddValidity(groups);

  auto fit = StructBinder<FitParams>(m, "FitParams", "Direct least-squares ellipse fit.")
                 .field("min_points", &FitParams::min_points, "fewest points fitted")
                 .field("max_rms_residual_px", &FitParams::max_rms_residual_px,
                        "largest RMS residual of a fit, px")
                 .field("min_axis_ratio", &FitParams::min_axis_ratio, "smallest b/a of a candidate")
                 .done();
  AddValidity(fit);

  auto val =
      StructBinder<ValidationParams>(m, "ValidationParams",
                                     "Support validation, refit and merging of candidates.")
          .field("sample_spacing_px", &ValidationParams::sample_spacing_px,
                 "support sample spacing, px, [0.5, 10]")
          .field("refine_spacing_px", &ValidationParams::refine_spacing_px,
                 "refit point spacing, px, [0.5, 10]")
          .field("search_px", &ValidationParams::search_px, "search across the curve, px, [0, 5]")
          .field("max_gradient_angle_rad", &ValidationParams::max_gradient_angle_rad,
                 "gradient vs normal, rad, (0, pi/2]")
          .field("min_support", &ValidationParams::min_support,
                 "smallest supported share of visible samples, (0, 1]")
          .field("min_visible_fraction", &ValidationParams::min_visible_fraction,
                 "smallest share of the ellipse inside the region, (0, 1]")
          .field("min_coverage", &ValidationParams::min_coverage,
                 "smallest share of visible sectors (of 16) with support, [0, 1]")
          .field("refine_iterations", &ValidationParams::refine_iterations, "refits, [0, 5]")
          .field("merge_centre_factor", &ValidationParams::merge_centre_factor,
                 "duplicate centre distance / smaller semi-minor axis")
          .field("merge_axis_tolerance", &ValidationParams::merge_axis_tolerance,
                 "duplicate axis agreement (relative)")
          .done();
  AddValidity(val);

  auto ep = StructBinder<EllipseDetectorParams>(m, "EllipseDetectorParams",
                                                "The general-purpose ellipse detector's stages.")
                .field("edges", &EllipseDetectorParams::edges, "EdgeParams")
                .field("arcs", &EllipseDetectorParams::arcs, "ArcParams")
                .field("grouping", &EllipseDetectorParams::grouping, "GroupParams")
                .field("fit", &EllipseDetectorParams::fit, "FitParams")
                .field("validation", &EllipseDetectorParams::validation, "ValidationParams")
                .field("min_semi_minor_px", &EllipseDetectorParams::min_semi_minor_px,
                       "smallest semi-minor axis reported, px")
                .field("max_semi_major_px", &EllipseDetectorParams::max_semi_major_px,
                       "largest semi-major axis reported, px")
                .field("polarity", &EllipseDetectorParams::polarity,
                       "Polarity.DARK_INSIDE, BRIGHT_INSIDE or ANY (as int)")
                .field("max_results", &EllipseDetectorParams::max_results, "most ellipses returned")
                .field("downscale", &EllipseDetectorParams::downscale,
                       "stages run on the image reduced by 1 or 2 (results in full-image px)")
                .field("full_res_refine", &EllipseDetectorParams::full_res_refine,
                       "refit each result on full-resolution gradient maxima")
                .field("refine_search_px", &EllipseDetectorParams::refine_search_px,
                       "half-width of the full-resolution search, px, [1, 8]")
                .done();
  AddValidity(ep);

  auto pattern = StructBinder<DeckPattern>(m, "DeckPattern",
                                           "Geometry of the landing pattern, in outer-ring radii.")
                     .field("ring_inner_ratio", &DeckPattern::ring_inner_ratio,
                            "inner / outer edge of the black ring (MBZIRC 0.81)")
                     .field("cross_arm_width_ratio", &DeckPattern::cross_arm_width_ratio,
                            "cross arm width / outer radius (informative)")
                     .field("surround_ratio", &DeckPattern::surround_ratio,
                            "white surround extent, outer radii, (1, 2]")
                     .field("min_cross_angle_rad", &DeckPattern::min_cross_angle_rad,
                            "smallest angle between the cross lines, rad, (0, pi/2]")
                     .field("square_half_side_ratio", &DeckPattern::square_half_side_ratio,
                            "half side of the white square / outer radius (MBZIRC 1.43), "
                            "(1, 3]; used by the pattern fit")
                     .done();
  AddValidity(pattern);
  pattern.def_static("mbzirc", &DeckPattern::Mbzirc, "The MBZIRC 2017 deck (default).")
      .def_static("thin_ring", &DeckPattern::ThinRing, "The thin gascola variant.");

  auto verify = StructBinder<VerifyParams>(m, "VerifyParams", "Thresholds of the deck verifier.")
                    .field("rays", &VerifyParams::rays, "rays around the ring, [16, 512]")
                    .field("cross_angles", &VerifyParams::cross_angles,
                           "angles per circle of the cross test, [32, 1024]")
                    .field("min_contrast", &VerifyParams::min_contrast,
                           "white - ring contrast, grey levels, >= 0")
                    .field("min_relative_contrast", &VerifyParams::min_relative_contrast,
                           "contrast / white, [0, 1)")
                    .field("min_ring_fraction", &VerifyParams::min_ring_fraction,
                           "share of visible rays showing the ring, (0, 1]")
                    .field("min_visible_fraction", &VerifyParams::min_visible_fraction,
                           "share of rays inside the image, (0, 1]")
                    .field("min_cross_score", &VerifyParams::min_cross_score, "[0, 1]")
                    .field("min_ring_only_fraction", &VerifyParams::min_ring_only_fraction,
                           "ring fraction when the cross region is out of the image, (0, 1]")
                    .field("max_occluded_fraction", &VerifyParams::max_occluded_fraction,
                           "largest share of visible rays left out as hidden, [0, 1); 0 judges "
                           "every ray")
                    .field("min_ring_fraction_hidden", &VerifyParams::min_ring_fraction_hidden,
                           "ring fraction of the rays judged when some were hidden, (0, 1]")
                    .field("min_cross_score_hidden", &VerifyParams::min_cross_score_hidden,
                           "cross score when some rays were hidden, [0, 1]")
                    .field("min_occlusion_contrast", &VerifyParams::min_occlusion_contrast,
                           "hidden sectors only when the median ring contrast is at least this "
                           "share of the white, [0, 1]")
                    .field("min_judged_fraction", &VerifyParams::min_judged_fraction,
                           "share of visible rays left to judge after the hidden ones, (0, 1]")
                    .field("min_occluded_sector_rays", &VerifyParams::min_occluded_sector_rays,
                           "shortest run of hidden rays taken as a sector, [1, rays]")
                    .field("max_occluded_sectors", &VerifyParams::max_occluded_sectors,
                           "most hidden sectors left out, >= 0")
                    .done();
  AddValidity(verify);

  auto params =
      StructBinder<DeckDetectorParams>(
          m, "DeckDetectorParams",
          "Parameters of the deck detector; defaults suit the MBZIRC deck in 640x360 frames.")
          .field("reference_size_px", &DeckDetectorParams::reference_size_px,
                 "longer image side, px, that the size-like params refer to (scaled by "
                 "max(width, height) / this), [64, 8192]")
          .field("min_semi_axis_px", &DeckDetectorParams::min_semi_axis_px,
                 "smallest outer-ring semi-minor axis reported, px of the reference frame; "
                 "lower for far decks")
          .field("min_confidence", &DeckDetectorParams::min_confidence,
                 "lowest verification confidence reported, [0, 1]")
          .field("max_verified", &DeckDetectorParams::max_verified,
                 "candidates verified per frame, >= 1")
          .field("ellipses", &DeckDetectorParams::ellipses,
                 "EllipseDetectorParams (min_semi_minor_px and polarity are overridden)")
          .field("pattern", &DeckDetectorParams::pattern, "DeckPattern")
          .field("verify", &DeckDetectorParams::verify, "VerifyParams")
          .field("min_support", &DeckDetectorParams::min_support,
                 "smallest edge support of a reported deck (hidden sectors left out), (0, 1]")
          .field("full_res_fallback", &DeckDetectorParams::full_res_fallback,
                 "search again without the 2x2 reduction when no deck is found")
          .field("fallback_max_edge_fraction", &DeckDetectorParams::fallback_max_edge_fraction,
                 "skip that fallback above this edge-pixel share, (0, 1]")
          .field("fallback_max_groups", &DeckDetectorParams::fallback_max_groups,
                 "arc groups fitted by that fallback, >= 1")
          .field("ring_refine", &DeckDetectorParams::ring_refine,
                 "refit border-cut decks jointly with the ring's inner edge")
          .field("pattern_fit", &DeckDetectorParams::pattern_fit,
                 "complete decks mostly out of view from the planar pattern fit (ring edges and "
                 "the white square) when the ring search finds none")
          .field("pattern_fit_candidates", &DeckDetectorParams::pattern_fit_candidates,
                 "border-cut candidates tried by the pattern fit per frame, >= 1")
          .done();
  AddValidity(params);
  params.def("to_list", &DeckDetectorParams::ToList,
             "Flat list of (name, value) pairs, as in deckbench reports.");

  auto det = StructBinder<DeckDetection>(m, "DeckDetection", "One deck found in a frame.")
                 .field("found", &DeckDetection::found, "always True for a returned detection")
                 .field("ellipse", &DeckDetection::ellipse,
                        "outer edge of the black ring, frame px (the edge the annotations use; "
                        "through a lens the least-squares ellipse of its distorted outline)")
                 .field("ellipse_undistorted", &DeckDetection::ellipse_undistorted,
                        "the same edge in undistorted px (exact ellipse; equal to ellipse "
                        "without a camera or distortion): the input of estimate_deck_pose")
                 .field("confidence", &DeckDetection::confidence, "verification confidence, [0, 1]")
                 .field("support", &DeckDetection::support, "edge support of the ellipse, [0, 1]")
                 .field("border_cut", &DeckDetection::border_cut,
                        "True when the ellipse is not wholly inside the image")
                 .field("completed_from_pattern", &DeckDetection::completed_from_pattern,
                        "True when the ring's ellipse was completed from the planar pattern fit "
                        "(too little ring in view for the ring search)")
                 .field("pattern_homography", &DeckDetection::pattern_homography,
                        "with completed_from_pattern: row-major 3x3, deck plane in outer-ring "
                        "radii (square sides along the axes) -> frame px; zeros otherwise")
                 .done();
  det.def(
      "to_annotation", [](const DeckDetection& d) { return ToAnnotation(d.ellipse); },
      "The ellipse in the annotation convention (full axes, degrees).");

  auto stats = StructBinder<DetectionStats>(m, "DetectionStats",
                                            "Per-frame counts and times (ms) of each stage.")
                   .field("total_ms", &DetectionStats::total_ms, "")
                   .field("reduce_ms", &DetectionStats::reduce_ms,
                          "box reduction to the working image (0 at factor 1)")
                   .field("working_factor", &DetectionStats::working_factor,
                          "the frame was box-reduced by this factor for the search")
                   .field("edges_ms", &DetectionStats::edges_ms, "")
                   .field("arcs_ms", &DetectionStats::arcs_ms, "")
                   .field("grouping_ms", &DetectionStats::grouping_ms, "")
                   .field("fitting_ms", &DetectionStats::fitting_ms, "")
                   .field("verify_ms", &DetectionStats::verify_ms, "")
                   .field("validation_ms", &DetectionStats::validation_ms,
                          "support validation, refit and merging")
                   .field("edge_pixels", &DetectionStats::edge_pixels, "")
                   .field("chains", &DetectionStats::chains, "")
                   .field("arcs", &DetectionStats::arcs, "")
                   .field("groups", &DetectionStats::groups, "")
                   .field("candidates", &DetectionStats::candidates, "")
                   .field("verified", &DetectionStats::verified, "")
                   .field("frame_size_mismatch", &DetectionStats::frame_size_mismatch,
                          "the frame's size differs from the camera's: not searched")
                   .field("used_fallback", &DetectionStats::used_fallback,
                          "the pass without the 2x2 reduction ran")
                   .field("pattern_fits", &DetectionStats::pattern_fits,
                          "border-cut candidates fitted as the planar pattern")
                   .done();
  (void)stats;

  py::class_<PyDeckDetector>(
      m, "DeckDetector",
      "Finds the MBZIRC landing deck in one grayscale frame. Images are numpy uint8 arrays: "
      "(H, W) grayscale are used in place (no copy) when each row is contiguous; (H, W, 3) "
      "colour is taken as BGR and converted with OpenCV's luma weights (use deck.to_gray(img, "
      "'rgb') for RGB). The GIL is released while detecting; one detector may be shared by "
      "threads (calls are serialised), use one per thread for parallelism.")
      .def(py::init([](const std::optional<DeckDetectorParams>& p,
                       const std::optional<CameraModel>& camera) {
             DeckDetectorParams params = p.value_or(DeckDetectorParams());
             RequireValid(params, "DeckDetectorParams");
             if (!camera) return std::make_unique<PyDeckDetector>(params);
             RequireValid(*camera, "CameraModel");
             return std::make_unique<PyDeckDetector>(params, *camera);
           }),
           py::arg("params") = py::none(), py::arg("camera") = py::none(),
           "Raises ValueError naming the field when the params (or the camera) are invalid. "
           "With `camera` (a CameraModel) detection works through its distortion: frames must "
           "have its size, and detections carry ellipse (frame px) and ellipse_undistorted.")
      .def_property_readonly(
          "camera",
          [](PyDeckDetector& d) -> py::object {
            if (d.det.camera().K.width == 0) return py::none();
            return py::cast(d.det.camera());
          },
          "The CameraModel given at construction, or None.")
      .def_property_readonly(
          "params", [](PyDeckDetector& d) { return d.det.params(); }, "A copy of the params.")
      .def_property_readonly(
          "last_stats",
          [](PyDeckDetector& d) {
            py::gil_scoped_release release;
            std::lock_guard<std::mutex> lock(d.mu);
            return d.last_stats;
          },
          "DetectionStats of the last call.")
      .def(
          "detect",
          [](PyDeckDetector& d, const py::handle& image, const std::optional<RectI>& roi) {
            return DetectionOrNone(d.Run(image, roi).first);
          },
          py::arg("image"), py::arg("roi") = py::none(),
          "The deck in `image` (optionally only in `roi`, a RectI, full-image coordinates "
          "kept), or None when no deck is found.")
      .def(
          "detect_with_stats",
          [](PyDeckDetector& d, const py::handle& image, const std::optional<RectI>& roi) {
            auto r = d.Run(image, roi);
            return std::make_tuple(DetectionOrNone(r.first), r.second);
          },
          py::arg("image"), py::arg("roi") = py::none(), "(detection or None, DetectionStats).")
      .def("__repr__", [](PyDeckDetector&) { return std::string("DeckDetector(...)"); });

  auto scored =
      StructBinder<ScoredEllipse>(m, "ScoredEllipse", "One validated ellipse.")
          .field("ellipse", &ScoredEllipse::ellipse, "canonical, full-image px")
          .field("score", &ScoredEllipse::score, "support x sqrt(coverage), [0, 1]")
          .field("support", &ScoredEllipse::support, "share of visible samples with support")
          .field("coverage", &ScoredEllipse::coverage, "share of visible sectors with support")
          .field("visible_fraction", &ScoredEllipse::visible_fraction,
                 "share of the ellipse inside the processed region")
          .field("polarity", &ScoredEllipse::polarity, "Polarity as int")
          .field("points", &ScoredEllipse::points, "supporting points of the final fit")
          .done();
  (void)scored;

  py::class_<PyEllipseDetector>(m, "EllipseDetector",
                                "General-purpose ellipse detector (the detector's first stages).")
      .def(py::init([](const std::optional<EllipseDetectorParams>& p) {
             EllipseDetectorParams params = p.value_or(EllipseDetectorParams());
             RequireValid(params, "EllipseDetectorParams");
             return std::make_unique<PyEllipseDetector>(params);
           }),
           py::arg("params") = py::none())
      .def_property_readonly("params", [](PyEllipseDetector& d) { return d.det.params(); })
      .def(
          "detect",
          [](PyEllipseDetector& d, const py::handle& image, const std::optional<RectI>& roi) {
            GrayInput in(image, "image");
            std::vector<ScoredEllipse> out;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(d.mu);
              out = d.det.Detect(in.view(), RoiOrFull(roi, in.view()), nullptr);
            }
            return out;
          },
          py::arg("image"), py::arg("roi") = py::none(),
          "Validated ellipses, best first (list of ScoredEllipse).");

  auto ver = StructBinder<DeckVerification>(m, "DeckVerification",
                                            "Result of verifying one candidate ellipse.")
                 .field("accepted", &DeckVerification::accepted, "")
                 .field("confidence", &DeckVerification::confidence,
                        "[0, 1]: mean of ring and cross scores")
                 .field("ring_score", &DeckVerification::ring_score,
                        "share of visible rays showing the dark ring")
                 .field("cross_score", &DeckVerification::cross_score, "[0, 1]")
                 .field("ring_contrast", &DeckVerification::ring_contrast,
                        "median white - ring, grey levels")
                 .field("cross_angle_rad", &DeckVerification::cross_angle_rad,
                        "strongest cross line, normalised frame, rad")
                 .field("visible_rays", &DeckVerification::visible_rays, "")
                 .field("occluded_rays", &DeckVerification::occluded_rays,
                        "visible rays left out because the ring's outline is hidden there")
                 .field("hidden_rays", &DeckVerification::hidden_rays,
                        "all rays left out as hidden (outline or inner disc)")
                 .done();
  (void)ver;

  py::class_<DeckVerifier>(m, "DeckVerifier",
                           "Is this ellipse the outer edge of the deck's black ring?")
      .def(py::init([](const std::optional<DeckPattern>& p, const std::optional<VerifyParams>& v) {
             DeckPattern pattern = p.value_or(DeckPattern());
             VerifyParams params = v.value_or(VerifyParams());
             RequireValid(pattern, "DeckPattern");
             RequireValid(params, "VerifyParams");
             return DeckVerifier(pattern, params);
           }),
           py::arg("pattern") = py::none(), py::arg("params") = py::none())
      .def_property_readonly("pattern", &DeckVerifier::pattern)
      .def_property_readonly("params", &DeckVerifier::params)
      .def(
          "verify",
          [](const DeckVerifier& v, const py::handle& image, const Ellipse& outer) {
            GrayInput in(image, "image");
            py::gil_scoped_release release;
            return v.Verify(in.view(), outer);
          },
          py::arg("image"), py::arg("outer"),
          "Verifies `outer` (candidate outer ring edge, px) on `image`.")
      .def(
          "verify_projective",
          [](const DeckVerifier& v, const py::handle& image, const Homography& H) {
            GrayInput in(image, "image");
            py::gil_scoped_release release;
            return v.VerifyProjective(in.view(), H);
          },
          py::arg("image"), py::arg("H"),
          "The same tests through H (9 numbers, row-major): the deck plane in outer-ring radii "
          "-> image px.");
}

}  // namespace deck::py_bind
