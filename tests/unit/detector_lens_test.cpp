// Detection through a lens: synthesized frames through strong barrel distortion and a
// 150-degree fisheye, exact truth in both pixel spaces; a pinhole camera changes nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "deck/detector.hpp"
#include "deck/io/calibration.hpp"
#include "deck/io/image_io.hpp"
#include "deck/synth/synthesizer.hpp"
#include "deck/track/deck_tracker.hpp"
#include "test_support.hpp"

namespace {

deck::CameraModel Camera(const std::string& name) {
  deck::CameraModel c;
  const std::string path = deck::test::SourceDir() + "/bench/cameras/" + name + ".yaml";
  const deck::Status s = deck::LoadCameraModel(path, &c);
  EXPECT_TRUE(s.ok()) << s.message();
  return c;
}

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Score {
  int positives = 0, found = 0;
  std::vector<double> undist_err, frame_err;
};

Score RunLens(const deck::CameraModel& cam, bool with_camera, std::uint64_t seed, int n) {
  deck::synth::SynthParams p;
  p.seed = seed;
  p.frames = n;
  p.camera = cam;
  p.width = cam.K.width;
  p.height = cam.K.height;
  p.negative_probability = 0;
  p.border_cut_probability = 0.1;
  p.partial_probability = 0;
  p.min_ring_radius_px = 15;
  deck::synth::Synthesizer synth(p);
  deck::synth::SynthFrame f;
  deck::DeckDetector det =
      with_camera ? deck::DeckDetector(deck::DeckDetectorParams(), cam) : deck::DeckDetector();
  Score s;
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(synth.Render(i, &f));
    if (!f.truth.annotated) continue;
    ++s.positives;
    const deck::DeckDetection d = det.Detect(deck::ViewOf(f.image));
    if (!d.found) continue;
    const double e =
        std::hypot(d.ellipse.cx - f.truth.ring_outer.cx, d.ellipse.cy - f.truth.ring_outer.cy);
    if (e > 0.1 * std::min(f.truth.annotation.width, f.truth.annotation.height)) continue;
    ++s.found;
    s.frame_err.push_back(e);
    s.undist_err.push_back(
        std::hypot(d.ellipse_undistorted.cx - f.truth.ring_outer_undistorted.cx,
                   d.ellipse_undistorted.cy - f.truth.ring_outer_undistorted.cy));
  }
  return s;
}

}  // namespace

TEST(DetectorLens, StrongBarrelAndFisheyeWithExactTruth) {
  for (const char* name : {"plumb_bob_k1_-0.3", "fisheye_150deg"}) {
    const deck::CameraModel cam = Camera(name);
    const Score s = RunLens(cam, true, 1611, 32);
    ASSERT_GT(s.positives, 24) << name;
    EXPECT_GE(s.found, 0.9 * s.positives) << name;
    // Exact ellipse in undistorted px, and the frame ellipse as the synthesizer defines it.
    EXPECT_LT(Median(s.undist_err), 0.15) << name;
    EXPECT_LT(Median(s.frame_err), 0.15) << name;
  }
}

TEST(DetectorLens, WithoutTheCalibrationTheUndistortedEllipseIsWrong) {
  // The frame ellipse alone is not the pinhole image of the ring: without the camera the
  // "undistorted" ellipse is just the frame one, several px off on this lens.
  const deck::CameraModel cam = Camera("plumb_bob_k1_-0.3");
  const Score with = RunLens(cam, true, 1612, 20), without = RunLens(cam, false, 1612, 20);
  ASSERT_GT(with.found, 14);
  ASSERT_GT(without.found, 14);
  EXPECT_GT(Median(without.undist_err), 10 * Median(with.undist_err));
}

TEST(DetectorLens, PinholeCameraChangesNothingAndWrongSizeIsRefused) {
  deck::synth::SynthParams p;
  p.seed = 5;
  p.frames = 12;
  deck::synth::Synthesizer synth(p);
  deck::synth::SynthFrame f;
  deck::CameraModel pin =
      deck::CameraModel::Pinhole({381.0, 381.0, 319.5, 179.5, p.width, p.height});
  deck::DeckDetector plain, with(deck::DeckDetectorParams(), pin);
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(synth.Render(i, &f));
    const deck::DeckDetection a = plain.Detect(deck::ViewOf(f.image));
    const deck::DeckDetection b = with.Detect(deck::ViewOf(f.image));
    ASSERT_EQ(a.found, b.found);
    EXPECT_EQ(a.ellipse.cx, b.ellipse.cx);
    EXPECT_EQ(b.ellipse_undistorted.cx, b.ellipse.cx);
  }
  cv::Mat small(240, 320, CV_8UC1, cv::Scalar(128));
  deck::DetectionStats st;
  const deck::DeckDetection d = with.Detect(deck::ViewOf(small), &st);
  EXPECT_FALSE(d.found);
  EXPECT_TRUE(st.frame_size_mismatch);
}

// Tracking through the fisheye: a descent rendered through the lens, tracked frame by frame
// with the calibration. The track follows the deck in frame px (ROI searches and the fast
// path, not a full-frame search per frame) and reports the ring in undistorted px as exactly
// as the detector does; without the calibration its undistorted ellipse is the frame's.
namespace {

struct TrackScore {
  int whole = 0, detected = 0;
  std::vector<double> undist_err;
  deck::TrackerCounters counters;
};

TrackScore TrackDescent(const deck::CameraModel& cam, bool with_camera) {
  deck::synth::SynthParams p;
  p.seed = 1613;
  p.frames = 40;
  p.camera = cam;
  p.width = cam.K.width;
  p.height = cam.K.height;
  p.close_range = true;
  p.close_range_params.start_distance_m = 8.0;
  p.close_range_params.end_distance_m = 2.0;
  deck::synth::Synthesizer synth(p);
  deck::synth::SynthFrame f;
  deck::DeckTracker tracker = with_camera ? deck::DeckTracker(deck::DeckTrackerParams(), cam)
                                          : deck::DeckTracker(deck::DeckTrackerParams());
  TrackScore s;
  for (int i = 0; i < p.frames; ++i) {
    EXPECT_TRUE(synth.Render(i, &f));
    const deck::TrackedDeck t = tracker.Track(deck::ViewOf(f.image), i / 30.0);
    if (!f.truth.annotated || f.truth.border_cut) continue;
    ++s.whole;
    if (t.status != deck::TrackStatus::kDetected) continue;
    ++s.detected;
    EXPECT_TRUE(t.undistorted_valid) << i;
    s.undist_err.push_back(
        std::hypot(t.ellipse_undistorted.cx - f.truth.ring_outer_undistorted.cx,
                   t.ellipse_undistorted.cy - f.truth.ring_outer_undistorted.cy));
  }
  s.counters = tracker.counters();
  return s;
}

}  // namespace

TEST(DetectorLens, TrackerThroughTheFisheyeReportsTheUndistortedRing) {
  const deck::CameraModel cam = Camera("fisheye_150deg");
  const TrackScore with = TrackDescent(cam, true);
  ASSERT_GE(with.whole, 20);
  EXPECT_GE(with.detected, 0.9 * with.whole);
  EXPECT_LT(Median(with.undist_err), 0.15);
  // Tracked, not re-detected: after the first acquisition the ROI or the fast path found it.
  EXPECT_EQ(with.counters.acquisitions, 1);
  EXPECT_GE(with.counters.fast_hits + with.counters.roi_searches, with.detected - 2);
  const TrackScore without = TrackDescent(cam, false);
  ASSERT_FALSE(without.undist_err.empty());
  EXPECT_GT(Median(without.undist_err), 10 * Median(with.undist_err));
}
