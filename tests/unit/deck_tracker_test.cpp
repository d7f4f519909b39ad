#include "deck/track/deck_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "deck/eval/matching.hpp"
#include "deck/io/dataset.hpp"
#include "deck/synth/synthesizer.hpp"
#include "test_support.hpp"

namespace deck {
namespace {

// A scripted detection source: frame k's deck (if any) is reported by a full-frame search, and
// by an ROI search only when its centre lies inside the ROI. Records the calls.
class ScriptedSource : public DeckDetectionSource {
 public:
  std::vector<DeckDetection> script;  // one entry per frame
  int frame = 0;
  int roi_calls = 0, full_calls = 0;
  bool last_call_roi = false;

  DeckDetection Detect(const ImageView&, const RectI* roi) noexcept override {
    const DeckDetection d =
        frame < static_cast<int>(script.size()) ? script[frame] : DeckDetection();
    last_call_roi = roi != nullptr;
    if (roi) {
      ++roi_calls;
      if (!d.found) return d;
      const bool inside = d.ellipse.cx >= roi->x && d.ellipse.cx < roi->x + roi->width &&
                          d.ellipse.cy >= roi->y && d.ellipse.cy < roi->y + roi->height;
      return inside ? d : DeckDetection();
    }
    ++full_calls;
    return d;
  }
};

DeckDetection Det(double cx, double cy, double a = 50, double b = 35, double th = 0.4) {
  DeckDetection d;
  d.found = true;
  d.ellipse = Ellipse{cx, cy, a, b, th};
  d.confidence = 0.9;
  return d;
}

// A small gray image: the scripted source ignores pixels, the tracker only needs its size.
struct Blank {
  std::vector<std::uint8_t> px = std::vector<std::uint8_t>(640 * 360, 128);
  ImageView view() const { return ImageView(px.data(), 640, 360, 640); }
};

constexpr double kDt = 1.0 / 30.0;

// The scripted tests run on a blank image: no ring edges to probe, so no fast path and no
// evidence check before coasting.
DeckTrackerParams ScriptParams() {
  DeckTrackerParams p;
  p.fast_path = false;
  p.coast_min_support = 0.0;
  p.coast_min_inside_fraction = 0.0;
  return p;
}

TEST(DeckTrackerParams, DefaultsValidAndBadFieldNamed) {
  std::string why;
  EXPECT_TRUE(DeckTrackerParams().IsValid(&why)) << why;
  DeckTrackerParams p;
  p.max_coast_frames = -1;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_coast_frames"), std::string::npos);
  p = DeckTrackerParams();
  p.filter.axis_sigma_px = -1;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("filter.axis_sigma_px"), std::string::npos);
  p = DeckTrackerParams();
  p.roi_scale = 0.5;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("roi_scale"), std::string::npos);
}

// Issue #12: repeated, decreasing and NaN stamps were taken silently; a NaN at acquisition left
// the filter's clock NaN, so it never predicted again. Such frames are now not processed: the
// track is unchanged, the output repeats it with the reason, and nothing is thrown.
TEST(DeckTracker, FramesWithRepeatedDecreasingOrNonFiniteStampsAreNotProcessed) {
  ScriptedSource src, ref_src;
  for (int k = 0; k < 8; ++k) {
    src.script.push_back(Det(200 + 6 * k, 150));
    ref_src.script.push_back(Det(200 + 6 * k, 150));
  }
  DeckTracker tracker(ScriptParams(), &src), reference(ScriptParams(), &ref_src);
  Blank img;
  // A NaN stamp before the first frame: refused, nothing acquired.
  TrackedDeck t = tracker.Track(img.view(), std::nan(""));
  EXPECT_EQ(t.input, FrameInput::kTimeNotFinite);
  EXPECT_EQ(t.status, TrackStatus::kLost);
  EXPECT_EQ(src.full_calls, 0) << "a refused frame must not be searched";
  EXPECT_TRUE(std::isnan(tracker.last_time_s()));
  for (int k = 0; k < 4; ++k) {
    src.frame = ref_src.frame = k;
    t = tracker.Track(img.view(), k * kDt);
    const TrackedDeck r = reference.Track(img.view(), k * kDt);
    EXPECT_EQ(t.input, FrameInput::kAccepted);
    EXPECT_EQ(t.ellipse.cx, r.ellipse.cx) << k;
    EXPECT_EQ(t.covariance, r.covariance) << k;
  }
  EXPECT_EQ(tracker.last_time_s(), 3 * kDt);
  const TrackedDeck before = t;
  const int calls = src.full_calls + src.roi_calls;
  for (const double bad : {3 * kDt, 2 * kDt, -1.0, HUGE_VAL, -HUGE_VAL, std::nan("")}) {
    t = tracker.Track(img.view(), bad);
    EXPECT_EQ(t.input,
              std::isfinite(bad) ? FrameInput::kTimeNotIncreasing : FrameInput::kTimeNotFinite)
        << bad;
    EXPECT_EQ(t.status, before.status);
    EXPECT_EQ(t.ellipse.cx, before.ellipse.cx);
    EXPECT_EQ(t.covariance, before.covariance);
    EXPECT_FALSE(t.detection.found);
    EXPECT_FALSE(t.roi_searched || t.full_frame_searched);
  }
  EXPECT_EQ(src.full_calls + src.roi_calls, calls);
  EXPECT_EQ(tracker.counters().rejected, 7);  // with the NaN before the first frame
  EXPECT_EQ(tracker.counters().frames, 4);
  EXPECT_STREQ(ToString(FrameInput::kTimeNotIncreasing), "time not increasing");
  // The track goes on as if the refused frames had not come.
  for (int k = 4; k < 8; ++k) {
    src.frame = ref_src.frame = k;
    t = tracker.Track(img.view(), k * kDt);
    const TrackedDeck r = reference.Track(img.view(), k * kDt);
    EXPECT_EQ(t.ellipse.cx, r.ellipse.cx) << k;
    EXPECT_EQ(t.covariance, r.covariance) << k;
  }
  tracker.Reset();
  EXPECT_TRUE(std::isnan(tracker.last_time_s()));
  EXPECT_EQ(tracker.Track(img.view(), 0.0).input, FrameInput::kAccepted);
}

TEST(DeckTracker, AcquiresThenSearchesRoiFirst) {
  ScriptedSource src;
  for (int k = 0; k < 10; ++k) src.script.push_back(Det(200 + 3 * k, 150 + 1 * k));
  DeckTracker tracker(ScriptParams(), &src);
  Blank img;
  TrackedDeck t = tracker.Track(img.view(), 0.0);
  EXPECT_EQ(t.status, TrackStatus::kDetected);
  EXPECT_TRUE(t.reacquired);
  EXPECT_TRUE(t.full_frame_searched);
  EXPECT_FALSE(t.roi_searched);
  EXPECT_EQ(t.age_frames, 1);
  for (int k = 1; k < 10; ++k) {
    src.frame = k;
    const int full_before = src.full_calls;
    t = tracker.Track(img.view(), k * kDt);
    EXPECT_EQ(t.status, TrackStatus::kDetected) << k;
    EXPECT_TRUE(t.roi_searched) << k;
    EXPECT_FALSE(t.full_frame_searched) << k;  // the ROI was enough
    EXPECT_EQ(src.full_calls, full_before);
    EXPECT_EQ(t.age_frames, k + 1);
    EXPECT_NEAR(t.ellipse.cx, 200 + 3 * k, 3.0);
  }
  EXPECT_EQ(tracker.counters().acquisitions, 1);
}

// A candidate of the right place but half the size (e.g. the ring's inner parts) fails the
// axis-ratio gate even when the Mahalanobis gate would pass it; with the ratio gate off it is
// taken.
TEST(DeckTracker, AxisRatioGateRejectsAHalfSizeCandidate) {
  for (const double ratio : {1.5, 0.0}) {
    ScriptedSource src;
    for (int k = 0; k < 6; ++k) src.script.push_back(Det(300 + 2 * k, 200, 60, 24));
    src.script.push_back(Det(312, 200, 34, 14));  // frame 6: half-size at the predicted place
    DeckTrackerParams p = ScriptParams();
    p.gate_max_axis_ratio = ratio;
    p.gate_mahalanobis_sq = 1e6;     // only the ratio gate decides
    p.reacquire_after_outliers = 3;  // no jump to the (scripted, persistent) outlier
    p.close_range = false;
    DeckTracker tracker(p, &src);
    Blank img;
    TrackedDeck t;
    for (int k = 0; k < 7; ++k) {
      src.frame = k;
      t = tracker.Track(img.view(), k * kDt);
    }
    if (ratio > 0) {
      EXPECT_EQ(t.status, TrackStatus::kPredicted);
      EXPECT_GT(t.ellipse.a, 50.0);
    } else {
      EXPECT_EQ(t.status, TrackStatus::kDetected);
      EXPECT_LT(t.ellipse.a, 40.0);
    }
  }
  DeckTrackerParams bad;
  bad.gate_max_axis_ratio = 0.5;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("gate_max_axis_ratio"), std::string::npos);
}

TEST(DeckTracker, GateRejectsAnOutlier) {
  ScriptedSource src;
  for (int k = 0; k < 12; ++k) src.script.push_back(Det(300 + 2 * k, 180));
  src.script[8] = Det(80, 60, 20, 15, 1.2);  // a false detection far away
  DeckTrackerParams p = ScriptParams();
  p.reacquire_after_outliers = 1;  // do not jump on a single out-of-gate detection
  DeckTracker tracker(p, &src);
  Blank img;
  for (int k = 0; k < 12; ++k) {
    src.frame = k;
    const TrackedDeck t = tracker.Track(img.view(), k * kDt);
    if (k == 8) {
      EXPECT_EQ(t.status, TrackStatus::kPredicted);
      EXPECT_TRUE(t.full_frame_searched);
      EXPECT_GT(t.innovation_mahalanobis_sq, p.gate_mahalanobis_sq);
      EXPECT_NEAR(t.ellipse.cx, 316, 3.0);  // kept on the prediction
      EXPECT_FALSE(t.detection.found);
    } else {
      EXPECT_EQ(t.status, TrackStatus::kDetected) << k;
    }
  }
  EXPECT_EQ(tracker.counters().gate_rejections, 1);
  EXPECT_EQ(tracker.counters().acquisitions, 1);
}

TEST(DeckTracker, JumpsToPersistentDetectionElsewhere) {
  ScriptedSource src;
  for (int k = 0; k < 5; ++k) src.script.push_back(Det(300, 180));
  for (int k = 5; k < 8; ++k) src.script.push_back(Det(100, 80));  // large motion
  DeckTrackerParams p = ScriptParams();
  p.reacquire_after_outliers = 1;
  DeckTracker tracker(p, &src);
  Blank img;
  TrackedDeck t;
  for (int k = 0; k < 8; ++k) {
    src.frame = k;
    t = tracker.Track(img.view(), k * kDt);
    if (k == 5) {
      EXPECT_EQ(t.status, TrackStatus::kPredicted);
    }
    if (k == 6) {
      EXPECT_EQ(t.status, TrackStatus::kDetected);
      EXPECT_TRUE(t.reacquired);
    }
  }
  EXPECT_NEAR(t.ellipse.cx, 100, 2.0);
  EXPECT_EQ(tracker.counters().acquisitions, 2);
  // With the default (0), the track jumps on the first such frame.
  ScriptedSource src2 = src;
  src2.frame = 0;
  DeckTracker t0(ScriptParams(), &src2);
  for (int k = 0; k < 6; ++k) {
    src2.frame = k;
    t = t0.Track(img.view(), k * kDt);
  }
  EXPECT_EQ(t.status, TrackStatus::kDetected);
  EXPECT_TRUE(t.reacquired);
}

TEST(DeckTracker, CoastsThenLostAfterNThenReacquires) {
  ScriptedSource src;
  for (int k = 0; k < 6; ++k) src.script.push_back(Det(200 + 4 * k, 150));
  for (int k = 0; k < 6; ++k) src.script.push_back(DeckDetection());  // 6 misses
  src.script.push_back(Det(260, 170));
  DeckTrackerParams p = ScriptParams();
  p.max_coast_frames = 4;
  DeckTracker tracker(p, &src);
  Blank img;
  double last_var = 0;
  for (int k = 0; k < 13; ++k) {
    src.frame = k;
    const TrackedDeck t = tracker.Track(img.view(), k * kDt);
    if (k < 6) {
      EXPECT_EQ(t.status, TrackStatus::kDetected);
      last_var = t.covariance[0];
    } else if (k < 10) {  // coasting frames 1..4
      EXPECT_EQ(t.status, TrackStatus::kPredicted) << k;
      EXPECT_EQ(t.missed_frames, k - 5);
      EXPECT_GT(t.covariance[0], last_var) << k;  // growing uncertainty
      last_var = t.covariance[0];
      // Constant-velocity prediction continues the motion (about 4 px per frame).
      EXPECT_NEAR(t.ellipse.cx, 200 + 4 * k, 4.0) << k;
    } else if (k < 12) {
      EXPECT_EQ(t.status, TrackStatus::kLost) << k;
      EXPECT_EQ(t.age_frames, 0);
    } else {
      EXPECT_EQ(t.status, TrackStatus::kDetected);
      EXPECT_TRUE(t.reacquired);
      EXPECT_EQ(t.age_frames, 1);
      EXPECT_NEAR(t.ellipse.cx, 260, 1e-9);
    }
  }
  EXPECT_EQ(tracker.counters().track_losses, 1);
  EXPECT_EQ(tracker.counters().acquisitions, 2);
}

TEST(DeckTracker, DeterministicOutput) {
  auto run = []() {
    ScriptedSource src;
    for (int k = 0; k < 30; ++k)
      src.script.push_back(k % 7 == 3 ? DeckDetection()
                                      : Det(100 + 5 * k + (k % 3), 100 + 2 * k, 40 + 0.3 * k));
    DeckTracker tracker(ScriptParams(), &src);
    Blank img;
    std::vector<double> v;
    for (int k = 0; k < 30; ++k) {
      src.frame = k;
      const TrackedDeck t = tracker.Track(img.view(), k * kDt);
      v.push_back(static_cast<double>(t.status));
      v.push_back(t.ellipse.cx);
      v.push_back(t.ellipse.a);
      v.push_back(t.ellipse.theta_rad);
      v.push_back(t.covariance[0]);
    }
    return v;
  };
  EXPECT_EQ(run(), run());
}

TEST(DeckTracker, EmptyImageGivesLostWithoutCrash) {
  DeckTracker tracker;
  const TrackedDeck t = tracker.Track(ImageView(), 0.0);
  EXPECT_EQ(t.status, TrackStatus::kLost);
}

// ---- close range: the cross carries the track when the ring leaves the view -------------

struct DescentScore {
  int no_ring = 0;             // frames with the deck centre in view and no ring detection
  int alive = 0;               // ... of which the track is not lost
  int updates = 0;             // close-range centres taken by the filter
  std::vector<double> err_px;  // centre error on the no-ring frames with a centre
};

DescentScore RunDescents(const DeckTrackerParams& p) {
  DescentScore s;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    synth::SynthParams sp;
    sp.seed = seed;
    sp.frames = 60;
    sp.close_range = true;
    synth::Synthesizer synth(sp);
    DeckTracker tracker(p);
    synth::SynthFrame f;
    for (int i = 0; i < sp.frames; ++i) {
      if (!synth.Render(i, &f)) break;
      const ImageView v(f.image.data, f.image.cols, f.image.rows, f.image.step);
      const TrackedDeck t = tracker.Track(v, i / 10.0);
      s.updates += t.close_range_updated;
      const bool centre_in_view = f.truth.center_valid && f.truth.center_x_px >= 0 &&
                                  f.truth.center_y_px >= 0 && f.truth.center_x_px < v.width &&
                                  f.truth.center_y_px < v.height;
      if (!centre_in_view || t.status == TrackStatus::kDetected) continue;
      ++s.no_ring;
      s.alive += t.status != TrackStatus::kLost;
      if (t.center_valid)
        s.err_px.push_back(
            std::hypot(t.center_x_px - f.truth.center_x_px, t.center_y_px - f.truth.center_y_px));
    }
  }
  std::sort(s.err_px.begin(), s.err_px.end());
  return s;
}

TEST(DeckTracker, CloseRangeCentreKeepsTheTrackWhenTheRingLeaves) {
  DeckTrackerParams with;
  DeckTrackerParams without;
  without.close_range_update = false;
  const DescentScore a = RunDescents(with), b = RunDescents(without);
  auto median = [](const std::vector<double>& e) { return e.empty() ? 1e9 : e[e.size() / 2]; };
  auto p90 = [](const std::vector<double>& e) { return e.empty() ? 1e9 : e[e.size() * 9 / 10]; };
  std::printf(
      "no-ring frames: %d (with update) / %d (without); track alive %d / %d; filter updates %d; "
      "centre error median %.2f / %.2f px, p90 %.2f / %.2f px\n",
      a.no_ring, b.no_ring, a.alive, b.alive, a.updates, median(a.err_px), median(b.err_px),
      p90(a.err_px), p90(b.err_px));
  ASSERT_GT(a.no_ring, 20);
  EXPECT_GT(a.updates, 20);
  EXPECT_EQ(b.updates, 0);
  EXPECT_GE(a.alive, 0.9 * a.no_ring);
  EXPECT_GT(a.alive, b.alive);
  EXPECT_LE(median(a.err_px), 2.0);
}

// ---- sequence regression on the real frames ---------------------------------------------

struct SeqScore {
  int positives = 0, tp_detect = 0, tp_track = 0, fp_detect = 0, fp_track = 0;
  int miss_detect = 0, miss_track = 0;  // positive frames with no output at all
  // Gap frames: positive frames without a per-frame detection after the deck was detected in
  // the same pass (no negative frame in between): the frames a tracker can coast through.
  // A miss on a deck's first frames (entering the view) is not a gap.
  int gap_frames = 0, gap_miss_track = 0;
};

SeqScore ScoreSequence(const Sequence& seq, bool refine) {
  DeckDetector detector;
  DeckTrackerParams p;
  p.refine = refine;
  DeckTracker tracker(p);
  SeqScore s;
  int k = 0;
  bool seen = false;  // the deck was detected since the last negative frame
  for (const FrameEntry& f : seq.frames) {
    const cv::Mat gray = cv::imread(f.path, cv::IMREAD_GRAYSCALE);
    if (gray.empty()) continue;
    const ImageView v(gray.data, gray.cols, gray.rows, gray.step);
    const DeckDetection d = detector.Detect(v);
    const TrackedDeck t = tracker.Track(v, 0.1 * k++);
    const bool tracked = t.status != TrackStatus::kLost;
    if (f.truth == Truth::kPositive) {
      ++s.positives;
      const bool md = d.found && MatchEllipses(ToAnnotation(d.ellipse), f.ellipse).match;
      const bool mt = tracked && MatchEllipses(ToAnnotation(t.ellipse), f.ellipse).match;
      s.tp_detect += md;
      s.tp_track += mt;
      s.fp_detect += d.found && !md;
      s.fp_track += tracked && !mt;
      s.miss_detect += !d.found;
      s.miss_track += !tracked;
      if (!d.found && seen) {
        ++s.gap_frames;
        s.gap_miss_track += !tracked;
      }
    } else if (f.truth == Truth::kNegative) {
      s.fp_detect += d.found;
      s.fp_track += tracked;
      seen = false;
    }
    if (d.found && f.truth != Truth::kNegative) seen = true;
  }
  return s;
}

double F1(int tp, int fp, int positives) {
  const int fn = positives - tp;
  return tp == 0 ? 0.0 : 2.0 * tp / (2.0 * tp + fp + fn);
}

TEST(DeckTrackerData, TrackingNotWorseThanPerFrameDetection) {
  DECK_REQUIRE_DATASET();
  // Two short sequences with gaps in the per-frame detections.
  for (const char* name : {"dji_2017-03-14-04-45-03_0-01", "dji_2017-02-28-17-42-26"}) {
    const std::string dir = (std::filesystem::path(test::DatasetDir()) / name).string();
    Sequence seq;
    std::vector<Problem> problems;
    ASSERT_TRUE(LoadSequence(dir, &seq, &problems).ok()) << dir;
    const SeqScore s = ScoreSequence(seq, false);
    ASSERT_GT(s.positives, 0);
    const double f1_d = F1(s.tp_detect, s.fp_detect, s.positives);
    const double f1_t = F1(s.tp_track, s.fp_track, s.positives);
    std::printf("%s: positives %d, F1 detect %.3f track %.3f, misses detect %d track %d\n", name,
                s.positives, f1_d, f1_t, s.miss_detect, s.miss_track);
    EXPECT_GE(f1_t, f1_d - 1e-9) << name;
    EXPECT_LE(s.miss_track, s.miss_detect) << name;
  }
}

// All the shared sequences: overall F1 in track mode not below per-frame detection; no
// sequence with more frames left without any output than per-frame detection leaves, and
// strictly fewer on every sequence with gaps (see SeqScore).
TEST(DeckTrackerData, AllSequencesOverallF1AndMisses) {
  DECK_REQUIRE_DATASET();
  Dataset data;
  ASSERT_TRUE(LoadDataset({test::DatasetDir()}, &data).ok());
  SeqScore all;
  int sequences_with_gaps = 0;
  for (const Sequence& seq : data.sequences) {
    if (!seq.annotated) continue;
    const SeqScore s = ScoreSequence(seq, false);
    std::printf(
        "%-30s positives %3d  F1 detect %.3f track %.3f  misses detect %d track %d  gap frames %d "
        "(track misses %d)\n",
        seq.name.c_str(), s.positives, F1(s.tp_detect, s.fp_detect, s.positives),
        F1(s.tp_track, s.fp_track, s.positives), s.miss_detect, s.miss_track, s.gap_frames,
        s.gap_miss_track);
    EXPECT_LE(s.miss_track, s.miss_detect) << seq.name;
    if (s.gap_frames > 0) {
      EXPECT_LT(s.miss_track, s.miss_detect) << seq.name;
      ++sequences_with_gaps;
    }
    all.positives += s.positives;
    all.tp_detect += s.tp_detect;
    all.tp_track += s.tp_track;
    all.fp_detect += s.fp_detect;
    all.fp_track += s.fp_track;
  }
  const double f1_d = F1(all.tp_detect, all.fp_detect, all.positives);
  const double f1_t = F1(all.tp_track, all.fp_track, all.positives);
  std::printf("overall: F1 detect %.4f track %.4f; %d sequences with gaps\n", f1_d, f1_t,
              sequences_with_gaps);
  EXPECT_GE(f1_t, f1_d - 1e-9);
}

}  // namespace
}  // namespace deck

namespace deck {
namespace {

// The tracker with its Ceres refinement on (off by default: Ceres allocates per call): F1 not
// below per-frame detection on any sequence, nor overall.
TEST(DeckTrackerData, WithRefinementF1NotBelowPerFrameOnAnySequence) {
  DECK_REQUIRE_DATASET();
  Dataset data;
  ASSERT_TRUE(LoadDataset({test::DatasetDir()}, &data).ok());
  SeqScore all;
  for (const Sequence& seq : data.sequences) {
    if (!seq.annotated) continue;
    const SeqScore s = ScoreSequence(seq, true);
    const double f1_d = F1(s.tp_detect, s.fp_detect, s.positives);
    const double f1_t = F1(s.tp_track, s.fp_track, s.positives);
    std::printf("%-30s refine on: F1 detect %.4f track %.4f\n", seq.name.c_str(), f1_d, f1_t);
    EXPECT_GE(f1_t, f1_d - 1e-9) << seq.name;
    all.positives += s.positives;
    all.tp_detect += s.tp_detect;
    all.tp_track += s.tp_track;
    all.fp_detect += s.fp_detect;
    all.fp_track += s.fp_track;
  }
  EXPECT_GE(F1(all.tp_track, all.fp_track, all.positives),
            F1(all.tp_detect, all.fp_detect, all.positives) - 1e-9);
}

// The Ceres refinement on the real frames: each per-frame detection refined on the image
// (the tracker's rule: shifts above 4 px are discarded) must not lower F1.
TEST(EllipseRefinerData, RefinementDoesNotLowerF1OnRealFrames) {
  DECK_REQUIRE_DATASET();
  Dataset data;
  ASSERT_TRUE(LoadDataset({test::DatasetDir()}, &data).ok());
  DeckDetector detector;
  EllipseRefiner refiner;
  RefineSummary summary;
  int positives = 0, tp_raw = 0, fp_raw = 0, tp_ref = 0, fp_ref = 0, refined = 0;
  for (const Sequence& seq : data.sequences)
    for (const FrameEntry& f : seq.frames) {
      if (f.truth != Truth::kPositive && f.truth != Truth::kNegative) continue;
      const cv::Mat gray = cv::imread(f.path, cv::IMREAD_GRAYSCALE);
      if (gray.empty()) continue;
      const ImageView v(gray.data, gray.cols, gray.rows, gray.step);
      const DeckDetection d = detector.Detect(v);
      Ellipse e = d.ellipse, r;
      if (d.found && refiner.RefineOnImage(v, d.ellipse, &r, &summary) &&
          std::hypot(r.cx - e.cx, r.cy - e.cy) <= DeckTrackerParams().refine_max_shift_px) {
        e = r;
        ++refined;
      }
      if (f.truth == Truth::kNegative) {
        fp_raw += d.found;
        fp_ref += d.found;
        continue;
      }
      ++positives;
      const bool m_raw = d.found && MatchEllipses(ToAnnotation(d.ellipse), f.ellipse).match;
      const bool m_ref = d.found && MatchEllipses(ToAnnotation(e), f.ellipse).match;
      tp_raw += m_raw;
      tp_ref += m_ref;
      fp_raw += d.found && !m_raw;
      fp_ref += d.found && !m_ref;
    }
  const double f1_raw = F1(tp_raw, fp_raw, positives), f1_ref = F1(tp_ref, fp_ref, positives);
  std::printf("refinement on %d of %d positive frames: F1 %.4f -> %.4f (TP %d -> %d)\n", refined,
              positives, f1_raw, f1_ref, tp_raw, tp_ref);
  ASSERT_GT(refined, positives / 2);
  EXPECT_GE(f1_ref, f1_raw - 1e-9);
}

}  // namespace
}  // namespace deck
