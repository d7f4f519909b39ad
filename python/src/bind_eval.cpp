// Bindings of deck/eval: the authors' matching rule and the detection metrics.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "bind_util.hpp"
#include "deck/eval/matching.hpp"
#include "deck/eval/metrics.hpp"

namespace deck::py_bind {

void BindEval(py::module_& m) {
  auto rule = StructBinder<MatchRule>(m, "MatchRule",
                                      "Tolerances of the matching rule (the authors' defaults).")
                  .field("center_fraction", &MatchRule::center_fraction,
                         "centre tolerance as a fraction of min(W, H)")
                  .field("axis_fraction", &MatchRule::axis_fraction,
                         "width and height tolerance, fraction of W and H")
                  .done();
  (void)rule;
  auto match =
      StructBinder<MatchResult>(m, "MatchResult", "Outcome of the matching rule.")
          .field("match", &MatchResult::match, "")
          .field("center_error_px", &MatchResult::center_error_px, "distance of centres, px")
          .field("width_error_pct", &MatchResult::width_error_pct, "|w - W| / W * 100")
          .field("height_error_pct", &MatchResult::height_error_pct, "|h - H| / H * 100")
          .field("axis_error_pct", &MatchResult::axis_error_pct,
                 "mean of the two relative axis errors, %")
          .field("center_tolerance_px", &MatchResult::center_tolerance_px,
                 "the rule's centre tolerance for this truth, px")
          .field("axis_tolerance_pct", &MatchResult::axis_tolerance_pct,
                 "the rule's width and height tolerance, %")
          .done();
  (void)match;
  m.def("explain_mismatch", &ExplainMismatch, py::arg("match"),
        "Why a detection does not match, in words (centre off by N px, width/height off by N%); "
        "empty when it matches.");
  m.def("match_ellipses", &MatchEllipses, py::arg("detection"), py::arg("truth"),
        py::arg_v("rule", MatchRule(), "MatchRule()"),
        "The authors' rule between two AnnotatedEllipse: centre within 0.1 min(W, H), width "
        "and height within 10% (both brought to width <= height first).");

  auto outcome = StructBinder<FrameOutcome>(m, "FrameOutcome", "What happened on one frame.")
                     .field("truth", &FrameOutcome::truth, "Truth of the frame")
                     .field("border_cut", &FrameOutcome::border_cut,
                            "positive frame whose truth leaves the image")
                     .field("detected", &FrameOutcome::detected, "")
                     .field("match", &FrameOutcome::match, "MatchResult (positive and detected)")
                     .field("latency_ms", &FrameOutcome::latency_ms, "time of the detection call")
                     .field("failed", &FrameOutcome::failed, "the frame could not be read")
                     .done();
  (void)outcome;

  py::enum_<OutcomeKind>(m, "OutcomeKind", "Classification of one outcome.")
      .value("TP", OutcomeKind::kTP)
      .value("FN", OutcomeKind::kFN)
      .value("FP_AND_FN", OutcomeKind::kFPandFN)
      .value("FP", OutcomeKind::kFP)
      .value("TN", OutcomeKind::kTN)
      .value("UNANNOTATED", OutcomeKind::kUnannotated)
      .value("UNSCORED", OutcomeKind::kUnscored);
  m.def("classify", &Classify, py::arg("outcome"), "OutcomeKind of a FrameOutcome.");
  m.def("explain_outcome", &ExplainOutcome, py::arg("outcome"),
        "Why a frame was scored wrong, in words ('not found', the mismatch, ...); empty when "
        "it was right.");

  auto lat =
      StructBinder<LatencySummary>(m, "LatencySummary", "Latency percentiles, ms.")
          .field("median", &LatencySummary::median, "")
          .field("p95", &LatencySummary::p95, "")
          .field("p99", &LatencySummary::p99, "")
          .field("max", &LatencySummary::max, "")
          .field("samples", &LatencySummary::samples, "frames timed (0: the figures are n/a)")
          .done();
  (void)lat;
  m.def(
      "summarize_latency",
      [](py::array_t<double, py::array::c_style | py::array::forcecast> samples) {
        std::vector<double> v(samples.data(), samples.data() + samples.size());
        return SummarizeLatency(std::move(v));
      },
      py::arg("samples_ms"),
      "Median, p95, p99, max by linear interpolation between order statistics.");

  auto metrics =
      StructBinder<Metrics>(m, "Metrics",
                            "Detection metrics over frames. A ratio whose denominator is zero "
                            "(precision without detections, recall without positives, F1 "
                            "without TP/FP/FN, border-cut recall without border-cut frames, "
                            "the medians without a TP) is None, never 0 or 1.")
          .field("frames", &Metrics::frames, "scored frames: positives + negatives")
          .field("tp", &Metrics::tp, "")
          .field("fp", &Metrics::fp, "")
          .field("fn", &Metrics::fn, "")
          .field("tn", &Metrics::tn, "")
          .field("positives", &Metrics::positives, "")
          .field("negatives", &Metrics::negatives, "")
          .field("precision", &Metrics::precision, "tp / (tp + fp), or None")
          .field("recall", &Metrics::recall, "tp / (tp + fn), or None")
          .field("f1", &Metrics::f1, "2 tp / (2 tp + fp + fn), or None")
          .field("fp_rate_no_target", &Metrics::fp_rate_no_target, "FP on negatives / negatives")
          .field("center_error_px_median", &Metrics::center_error_px_median, "over TPs")
          .field("axis_error_pct_median", &Metrics::axis_error_pct_median, "over TPs")
          .field("frames_border_cut", &Metrics::frames_border_cut, "")
          .field("tp_border_cut", &Metrics::tp_border_cut, "")
          .field("recall_border_cut", &Metrics::recall_border_cut,
                 "tp_border_cut / frames_border_cut, or None")
          .field("frames_unannotated", &Metrics::frames_unannotated, "")
          .field("detected_unannotated", &Metrics::detected_unannotated, "")
          .field("frames_failed", &Metrics::frames_failed, "frames that could not be read")
          .field("latency_ms", &Metrics::latency_ms, "LatencySummary")
          .done();
  (void)metrics;

  py::class_<MetricsAccumulator>(m, "MetricsAccumulator",
                                 "Collects one FrameOutcome per frame; compute() the metrics.")
      .def(py::init<>())
      .def("add", &MetricsAccumulator::Add, py::arg("outcome"))
      .def("merge", &MetricsAccumulator::Merge, py::arg("other"))
      .def("compute", &MetricsAccumulator::Compute)
      .def_property_readonly("outcomes", &MetricsAccumulator::outcomes)
      .def("__len__", [](const MetricsAccumulator& a) { return a.outcomes().size(); });
}

}  // namespace deck::py_bind
