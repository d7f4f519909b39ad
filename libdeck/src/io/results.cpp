#include "deck/io/results.hpp"

#include <cstdio>

namespace deck {
namespace {

bool NeedsQuotes(const std::string& s) { return s.find_first_of(",\"\r\n") != std::string::npos; }

std::string Quoted(const std::string& s) {
  if (!NeedsQuotes(s)) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string Cell(const Field& f) {
  struct Visitor {
    int digits;
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(bool b) const { return b ? "1" : "0"; }
    std::string operator()(long long i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      if (!std::isfinite(d)) return "";
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.*f", digits, d);
      return buf;
    }
    std::string operator()(const std::string& s) const { return Quoted(s); }
  };
  return std::visit(Visitor{f.digits}, f.value);
}

FieldValue Real(double v) { return std::isfinite(v) ? FieldValue(v) : FieldValue(); }
FieldValue Real(const OptionalRatio& v) { return v ? Real(*v) : FieldValue(); }
FieldValue Int(long long v) { return FieldValue(v); }
FieldValue Text(const std::string& s) { return s.empty() ? FieldValue() : FieldValue(s); }

void AddEllipse(FieldList* f, bool found, const AnnotatedEllipse& a, double confidence) {
  f->push_back({"cx", found ? Real(a.cx) : FieldValue()});
  f->push_back({"cy", found ? Real(a.cy) : FieldValue()});
  f->push_back({"width", found ? Real(a.width) : FieldValue()});
  f->push_back({"height", found ? Real(a.height) : FieldValue()});
  f->push_back({"angle_deg", found ? Real(a.angle_deg) : FieldValue()});
  f->push_back({"confidence", found ? Real(confidence) : FieldValue()});
}

void AddMetric(FieldList* f, const MetricRecord& m) {
  f->push_back({"stamp_ns", m.stamp_ns >= 0 ? Int(m.stamp_ns) : FieldValue()});
  const bool u = m.undistorted;
  const AnnotatedEllipse& e = m.ellipse_undistorted;
  f->push_back({"cx_undist", u ? Real(e.cx) : FieldValue()});
  f->push_back({"cy_undist", u ? Real(e.cy) : FieldValue()});
  f->push_back({"width_undist", u ? Real(e.width) : FieldValue()});
  f->push_back({"height_undist", u ? Real(e.height) : FieldValue()});
  f->push_back({"angle_deg_undist", u ? Real(e.angle_deg) : FieldValue()});
  const bool p = m.pose;
  f->push_back({"x_m", p ? Real(m.p_cam_deck_m[0]) : FieldValue(), 4});
  f->push_back({"y_m", p ? Real(m.p_cam_deck_m[1]) : FieldValue(), 4});
  f->push_back({"z_m", p ? Real(m.p_cam_deck_m[2]) : FieldValue(), 4});
  f->push_back({"normal_x", p ? Real(m.n_cam_deck[0]) : FieldValue(), 4});
  f->push_back({"normal_y", p ? Real(m.n_cam_deck[1]) : FieldValue(), 4});
  f->push_back({"normal_z", p ? Real(m.n_cam_deck[2]) : FieldValue(), 4});
  f->push_back({"position_std_m", p ? Real(m.position_std_m) : FieldValue(), 4});
  f->push_back({"pose_ambiguity", p ? Text(m.pose_ambiguity) : FieldValue()});
}

std::vector<std::string> NamesOf(const FieldList& f) {
  std::vector<std::string> n;
  for (const Field& x : f) n.push_back(x.name);
  return n;
}

}  // namespace

std::string CsvHeader(const std::vector<std::string>& columns) {
  std::string line;
  for (size_t i = 0; i < columns.size(); ++i) line += (i ? "," : "") + Quoted(columns[i]);
  return line + "\n";
}

std::string CsvRow(const FieldList& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + Cell(fields[i]);
  return line + "\n";
}

std::vector<std::string> FieldNames(const FieldList& fields) { return NamesOf(fields); }

FieldList RunFields(const RunRecord& r) {
  FieldList f;
  f.push_back({"file", FieldValue(r.file)});
  f.push_back({"found", FieldValue(r.found)});
  AddEllipse(&f, r.found, r.ellipse, r.confidence);
  f.push_back({"ms", HasPixels(r.error) ? Real(r.ms) : FieldValue()});
  f.push_back({"error", Text(ToString(r.error))});
  f.push_back({"sequence", FieldValue(r.sequence)});
  f.push_back({"frame", Int(r.frame)});
  f.push_back({"t_s", Real(r.t_s), 4});
  f.push_back({"track_status", Text(r.track_status)});
  f.push_back({"error_message", Text(r.error_message)});
  AddMetric(&f, r.metric);
  f.push_back({"completed_from_pattern", FieldValue(r.completed_from_pattern)});
  return f;
}

const std::vector<std::string>& RunColumns() {
  static const std::vector<std::string> columns = NamesOf(RunFields(RunRecord()));
  return columns;
}

void RunSummary::Add(const RunRecord& r, int warnings) {
  ++frames;
  found += r.found ? 1 : 0;
  switch (r.error) {
    case FrameError::kNone:
      break;
    case FrameError::kUnreadable:
      ++unreadable;
      break;
    case FrameError::kUnsupported:
      ++unsupported;
      break;
    case FrameError::kTruncated:
      ++truncated;
      break;
    case FrameError::kCorrupt:
      ++corrupt;
      break;
  }
  decoder_warnings += warnings;
  if (HasPixels(r.error)) ms.push_back(r.ms);
}

FieldList RunSummaryFields(const RunSummary& s) {
  const LatencySummary l = SummarizeLatency(s.ms);
  auto lat = [&l](double v) { return l.samples > 0 ? Real(v) : FieldValue(); };
  return {
      {"inputs", Int(s.inputs)},
      {"inputs_unusable", Int(s.inputs_unusable)},
      {"frames", Int(s.frames)},
      {"frames_usable", Int(s.usable())},
      {"found", Int(s.found)},
      {"errors.unreadable", Int(s.unreadable)},
      {"errors.unsupported", Int(s.unsupported)},
      {"errors.truncated", Int(s.truncated)},
      {"errors.corrupt", Int(s.corrupt)},
      {"decoder_warnings", Int(s.decoder_warnings)},
      {"latency_ms.median", lat(l.median)},
      {"latency_ms.p95", lat(l.p95)},
      {"latency_ms.p99", lat(l.p99)},
      {"latency_ms.max", lat(l.max)},
      {"latency_ms.samples", Int(l.samples)},
  };
}

FieldList EvalFields(const EvalRecord& r) {
  FieldList f;
  f.push_back({"sequence", FieldValue(r.sequence)});
  f.push_back({"file", FieldValue(r.file)});
  f.push_back({"truth", FieldValue(std::string(ToString(r.truth)))});
  f.push_back({"border_cut", FieldValue(r.border_cut)});
  f.push_back({"found", FieldValue(r.found)});
  AddEllipse(&f, r.found, r.ellipse, r.confidence);
  f.push_back({"outcome", FieldValue(std::string(ToString(r.outcome)))});
  f.push_back({"center_error_px", r.scored_match ? Real(r.center_error_px) : FieldValue()});
  f.push_back({"axis_error_pct", r.scored_match ? Real(r.axis_error_pct) : FieldValue()});
  f.push_back({"ms", HasPixels(r.error) ? Real(r.ms) : FieldValue(), 4});
  f.push_back({"track_status", Text(r.track_status)});
  f.push_back({"reason", Text(r.reason)});
  f.push_back({"error", Text(ToString(r.error))});
  f.push_back({"error_message", Text(r.error_message)});
  AddMetric(&f, r.metric);
  f.push_back({"completed_from_pattern", FieldValue(r.completed_from_pattern)});
  return f;
}

const std::vector<std::string>& EvalColumns() {
  static const std::vector<std::string> columns = NamesOf(EvalFields(EvalRecord()));
  return columns;
}

FieldList MetricsFields(const Metrics& m) {
  const LatencySummary& l = m.latency_ms;
  auto lat = [&l](double v) { return l.samples > 0 ? Real(v) : FieldValue(); };
  return {
      {"frames", Int(m.frames)},
      {"tp", Int(m.tp)},
      {"fp", Int(m.fp)},
      {"fn", Int(m.fn)},
      {"tn", Int(m.tn)},
      {"positives", Int(m.positives)},
      {"negatives", Int(m.negatives)},
      {"precision", Real(m.precision)},
      {"recall", Real(m.recall)},
      {"f1", Real(m.f1)},
      {"fp_rate_no_target", Real(m.fp_rate_no_target)},
      {"center_error_px_median", Real(m.center_error_px_median)},
      {"axis_error_pct_median", Real(m.axis_error_pct_median)},
      {"frames_border_cut", Int(m.frames_border_cut)},
      {"tp_border_cut", Int(m.tp_border_cut)},
      {"recall_border_cut", Real(m.recall_border_cut)},
      {"frames_unannotated", Int(m.frames_unannotated)},
      {"detected_unannotated", Int(m.detected_unannotated)},
      {"frames_failed", Int(m.frames_failed)},
      {"latency_ms.median", lat(l.median)},
      {"latency_ms.p95", lat(l.p95)},
      {"latency_ms.p99", lat(l.p99)},
      {"latency_ms.max", lat(l.max)},
      {"latency_ms.samples", Int(l.samples)},
  };
}

}  // namespace deck
