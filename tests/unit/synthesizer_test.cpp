#include "deck/synth/synthesizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "deck/io/dataset.hpp"

namespace ds = deck::synth;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t Fnv1a(const cv::Mat& m) {
  std::uint64_t h = 1469598103934665603ULL;
  for (int y = 0; y < m.rows; ++y) {
    const std::uint8_t* p = m.ptr<std::uint8_t>(y);
    for (size_t x = 0; x < m.cols * m.elemSize(); ++x) h = (h ^ p[x]) * 1099511628211ULL;
  }
  return h;
}

std::vector<std::uint64_t> Hashes(const ds::SynthParams& p, int n) {
  ds::Synthesizer s(p);
  ds::SynthFrame f;
  std::vector<std::uint64_t> out;
  for (int i = 0; i < n; ++i) {
    EXPECT_TRUE(s.Render(i, &f));
    out.push_back(Fnv1a(f.image));
  }
  return out;
}

}  // namespace

TEST(SynthParams, DefaultsValidBadValuesNamed) {
  std::string why;
  ds::SynthParams p;
  EXPECT_TRUE(p.IsValid(&why)) << why;
  p.negative_probability = 1.5;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("negative_probability"), std::string::npos);
  p = {};
  p.frames = 0;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("frames"), std::string::npos);
  p = {};
  p.max_ring_radius_px = 5;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("max_ring_radius_px"), std::string::npos);
  p = {};
  p.close_range = true;
  p.close_range_params.end_distance_m = 20;
  EXPECT_FALSE(p.IsValid(&why));
  EXPECT_NE(why.find("start_distance_m"), std::string::npos);
  ds::Synthesizer bad(p);
  ds::SynthFrame f;
  EXPECT_FALSE(bad.Render(0, &f));
}

TEST(Synthesizer, SameSeedSameBytesDifferentSeedsDiffer) {
  ds::SynthParams p;
  p.seed = 42;
  p.frames = 8;
  const auto a = Hashes(p, 8), b = Hashes(p, 8);
  EXPECT_EQ(a, b);
  p.seed = 43;
  const auto c = Hashes(p, 8);
  int same = 0;
  for (int i = 0; i < 8; ++i) same += a[i] == c[i];
  EXPECT_EQ(same, 0);
}

TEST(Synthesizer, FramesAreRandomAccess) {
  ds::SynthParams p;
  p.seed = 5;
  p.frames = 6;
  const auto all = Hashes(p, 6);
  ds::Synthesizer s(p);
  ds::SynthFrame f;
  ASSERT_TRUE(s.Render(4, &f));
  EXPECT_EQ(Fnv1a(f.image), all[4]);
  EXPECT_FALSE(s.Render(6, &f));
  EXPECT_FALSE(s.Render(-1, &f));
}

// The truth ellipse lies on the rendered ring's outer edge: just inside is dark (the ring), just
// outside bright (the white margin), for visible, non-occluded points of positives.
TEST(Synthesizer, TruthEllipseMatchesTheRenderedRing) {
  ds::SynthParams p;
  p.seed = 11;
  p.frames = 80;
  ds::Synthesizer s(p);
  ds::SynthFrame f;
  int checked_frames = 0, pairs = 0, good = 0;
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(s.Render(i, &f));
    const ds::FrameTruth& t = f.truth;
    if (!t.has_target || !t.annotated) continue;
    const double s_in = t.thin_pattern ? 0.975 : 0.95, s_out = t.thin_pattern ? 1.025 : 1.05;
    if (t.ring_outer.b < (t.thin_pattern ? 60 : 15)) continue;
    cv::Mat mask;
    cv::dilate(f.occlusion_mask, mask, cv::Mat(), cv::Point(-1, -1), 3);
    int frame_pairs = 0, frame_good = 0;
    for (int k = 0; k < 90; ++k) {
      const double a = 2 * kPi * k / 90;
      const auto in = t.ring_outer.Scaled(s_in).PointAt(a);
      const auto out = t.ring_outer.Scaled(s_out).PointAt(a);
      auto usable = [&](const std::array<double, 2>& q) {
        const int x = cvRound(q[0]), y = cvRound(q[1]);
        return x >= 2 && y >= 2 && x < p.width - 2 && y < p.height - 2 &&
               mask.at<std::uint8_t>(y, x) == 0;
      };
      if (!usable(in) || !usable(out)) continue;
      const int vi = f.image.at<std::uint8_t>(cvRound(in[1]), cvRound(in[0]));
      const int vo = f.image.at<std::uint8_t>(cvRound(out[1]), cvRound(out[0]));
      ++frame_pairs;
      if (vo - vi > 25) ++frame_good;
    }
    if (frame_pairs < 10) continue;
    ++checked_frames;
    pairs += frame_pairs;
    good += frame_good;
    EXPECT_GT(frame_good, 0.85 * frame_pairs) << "frame " << i;
  }
  EXPECT_GT(checked_frames, 20);
  EXPECT_GT(good, 0.95 * pairs);
}

TEST(Synthesizer, NegativesContainNoDeckAndRatesFollowTheParams) {
  ds::SynthParams p;
  p.seed = 3;
  p.frames = 300;
  ds::Synthesizer s(p);
  ds::SynthFrame f;
  int neg = 0, pos = 0, cut = 0, centre_shift = 0;
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(s.Render(i, &f));
    const ds::FrameTruth& t = f.truth;
    if (!t.has_target) {
      ++neg;
      EXPECT_EQ(cv::countNonZero(f.deck_coverage), 0) << "frame " << i;
      continue;
    }
    ++pos;
    EXPECT_GT(cv::countNonZero(f.deck_coverage), 0);
    ASSERT_TRUE(t.annotated);
    EXPECT_EQ(t.border_cut, !deck::InsideImage(t.ring_outer, p.width, p.height));
    EXPECT_LE(t.annotation.width, t.annotation.height);
    if (t.border_cut) ++cut;
    ASSERT_TRUE(t.center_valid);
    double u, v;
    ASSERT_TRUE(ds::ProjectPoint(t.H_img_deck, 0, 0, &u, &v));
    EXPECT_DOUBLE_EQ(u, t.center_x_px);
    EXPECT_DOUBLE_EQ(v, t.center_y_px);
    if (std::hypot(u - t.ring_outer.cx, v - t.ring_outer.cy) > 0.5) ++centre_shift;
  }
  const double neg_rate = static_cast<double>(neg) / p.frames;
  const double cut_rate = static_cast<double>(cut) / pos;
  EXPECT_NEAR(neg_rate, p.negative_probability, 0.07);
  EXPECT_NEAR(cut_rate, p.border_cut_probability, 0.07);
  EXPECT_GT(cut, 0);
  EXPECT_GT(centre_shift, 0);  // the deck centre's image is not the ellipse centre
}

TEST(Synthesizer, CloseRangeDescentEndsWithTheDeckOverflowingTheView) {
  ds::SynthParams p;
  p.seed = 9;
  p.frames = 40;
  p.close_range = true;
  ds::Synthesizer s(p);
  ds::SynthFrame f;
  double last_distance = 1e9;
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(s.Render(i, &f));
    const ds::FrameTruth& t = f.truth;
    EXPECT_TRUE(t.has_target) << i;
    ASSERT_TRUE(t.center_valid);
    EXPECT_LT(t.distance_m, last_distance);
    last_distance = t.distance_m;
    if (i == 0) {
      ASSERT_TRUE(t.annotated);
      EXPECT_FALSE(t.border_cut);
    }
    if (i == p.frames - 1) {
      ASSERT_TRUE(t.annotated);
      EXPECT_TRUE(t.border_cut);
      EXPECT_GT(2 * t.ring_outer.b, p.height);  // the ring is larger than the image
      EXPECT_GT(t.center_x_px, 0);
      EXPECT_LT(t.center_x_px, p.width);
    }
  }
}

TEST(WriteSynthSet, WritesFramesAndBothTruthFiles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "deck_synth_test_out";
  fs::remove_all(dir);
  ds::SynthParams p;
  p.seed = 2;
  p.frames = 5;
  int pos = -1, cut = -1;
  const deck::Status st = ds::WriteSynthSet(p, dir.string(), &pos, &cut);
  ASSERT_TRUE(st.ok()) << st.message();
  EXPECT_TRUE(fs::exists(dir / "frame0000.jpg"));
  EXPECT_TRUE(fs::exists(dir / "frame0004.jpg"));
  std::ifstream gt(dir / "ground_truth.txt");
  std::string line;
  std::getline(gt, line);
  EXPECT_EQ(line,
            "Filename\tHasTarget\tTargetCenterX\tTargetCenterY\tTargetWidth\tTargetHeight\t"
            "TargetAngle");
  int rows = 0;
  while (std::getline(gt, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), '\t'), 6) << line;
  }
  EXPECT_EQ(rows, 5);
  EXPECT_TRUE(fs::exists(dir / "deck_centers.txt"));
  EXPECT_GE(pos, 0);
  fs::remove_all(dir);
}

TEST(WriteSynthSet, UnwritableFolderIsNamed) {
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / "deck_synth_test_file";
  { std::ofstream(file) << "x"; }
  const std::string bad = (file / "sub").string();
  ds::SynthParams p;
  p.frames = 1;
  const deck::Status st = ds::WriteSynthSet(p, bad);
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find(bad), std::string::npos) << st.message();
  fs::remove(file);
}

// What WriteSynthSet writes is what deck::io reads back, row for row.
TEST(WriteSynthSet, RoundTripsThroughTheDatasetReader) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "deck_synth_test_roundtrip";
  fs::remove_all(dir);
  ds::SynthParams p;
  p.seed = 21;
  p.frames = 12;
  ASSERT_TRUE(ds::WriteSynthSet(p, dir.string()).ok());
  deck::Sequence seq;
  std::vector<deck::Problem> problems;
  ASSERT_TRUE(deck::LoadSequence(dir.string(), &seq, &problems).ok());
  for (const auto& pr : problems) ADD_FAILURE() << pr.ToString();
  ASSERT_EQ(seq.frames.size(), 12u);
  ds::Synthesizer s(p);
  ds::SynthFrame f;
  for (int i = 0; i < p.frames; ++i) {
    ASSERT_TRUE(s.Render(i, &f));
    const deck::FrameEntry& e = seq.frames[i];
    if (!f.truth.has_target) {
      EXPECT_EQ(e.truth, deck::Truth::kNegative) << e.name;
      continue;
    }
    ASSERT_EQ(e.truth, deck::Truth::kPositive) << e.name;
    EXPECT_NEAR(e.ellipse.cx, f.truth.annotation.cx, 6e-4);
    EXPECT_NEAR(e.ellipse.cy, f.truth.annotation.cy, 6e-4);
    EXPECT_NEAR(e.ellipse.width, f.truth.annotation.width, 6e-4);
    EXPECT_NEAR(e.ellipse.height, f.truth.annotation.height, 6e-4);
    EXPECT_NEAR(e.ellipse.angle_deg, f.truth.annotation.angle_deg, 6e-4);
  }
  fs::remove_all(dir);
}

namespace {

// A clean set (no noise, blur, lighting or occluders): only geometry.
ds::SynthParams CleanParams(const deck::CameraModel& cam, std::uint64_t seed, int frames) {
  ds::SynthParams p;
  p.seed = seed;
  p.frames = frames;
  p.camera = cam;
  p.negative_probability = 0;
  p.partial_probability = 0;
  p.thin_pattern_probability = 0;
  p.noise_sigma_min = p.noise_sigma_max = 0;
  p.blur_sigma_max = 0;
  p.motion_blur_probability = 0;
  p.glare_probability = 0;
  p.shadow_probability = 0;
  p.brightness_min = p.brightness_max = 0;
  p.contrast_min = p.contrast_max = 1;
  p.min_ring_radius_px = 25;
  return p;
}

deck::CameraModel Lens(deck::DistortionModel m, double f, std::array<double, 4> k) {
  deck::CameraModel c;
  c.K = {f, f, 319.5, 179.5, 640, 360};
  c.model = m;
  for (int i = 0; i < 4; ++i) c.coeffs[i] = k[i];
  return c;
}

}  // namespace

// Through a lens the ring's outer edge lies on the distorted image of the exact circle: along
// the outline's normal, the half-way level between ring and white is crossed within 0.2 px.
TEST(Synthesizer, DistortedRingEdgeLiesOnTheDistortedCircle) {
  for (const deck::CameraModel& cam :
       {Lens(deck::DistortionModel::kPlumbBob, 560, {-0.3, 0, 0, 0}),
        Lens(deck::DistortionModel::kEquidistant, 245, {0.0, 0.0, 0.0, 0.0})}) {
    ds::Synthesizer s(CleanParams(cam, 21, 12));
    ds::SynthFrame f;
    int n = 0, good = 0;
    for (int i = 0; i < 12; ++i) {
      ASSERT_TRUE(s.Render(i, &f));
      const ds::FrameTruth& t = f.truth;
      if (!t.annotated || t.ring_outer.b < 20) continue;
      const deck::Ellipse& e = t.ring_outer_undistorted;
      for (int k = 0; k < 48; ++k) {
        // Outline point and its normal in frame px (distort a short normal segment).
        const double a = 2 * kPi * k / 48;
        const auto q = e.PointAt(a), q2 = e.Scaled(1.02).PointAt(a);
        double u, v, u2, v2;
        cam.DistortPixel(q[0], q[1], &u, &v);
        cam.DistortPixel(e.cx + (q2[0] - e.cx), e.cy + (q2[1] - e.cy), &u2, &v2);
        double nx = u2 - u, ny = v2 - v;
        const double nl = std::hypot(nx, ny);
        nx /= nl, ny /= nl;
        if (u < 6 || v < 6 || u > 633 || v > 353) continue;
        // Profile from 3 px inside (ring) to 3 px outside (white), 0.05 px steps.
        auto at = [&](double d) {
          cv::Mat patch;
          cv::getRectSubPix(
              f.image, cv::Size(1, 1),
              cv::Point2f(static_cast<float>(u + d * nx), static_cast<float>(v + d * ny)), patch,
              CV_32F);
          return static_cast<double>(patch.at<float>(0, 0));
        };
        const double lo = at(-3), hi = at(3), mid = 0.5 * (lo + hi);
        if (hi - lo < 60) continue;
        double cross = 99;
        for (double d = -3; d < 3; d += 0.05)
          if (at(d) < mid && at(d + 0.05) >= mid) {
            cross = d + 0.05 * (mid - at(d)) / (at(d + 0.05) - at(d));
            break;
          }
        ++n;
        if (std::abs(cross) < 0.2) ++good;
      }
    }
    EXPECT_GT(n, 100) << deck::DistortionModelName(cam.model);
    EXPECT_GT(good, 0.97 * n) << deck::DistortionModelName(cam.model);
  }
}

// One seed, the same 3D scenes with and without the lens; the pose truth agrees with H.
TEST(Synthesizer, SameScenesWithAndWithoutDistortion) {
  const deck::CameraModel cam = Lens(deck::DistortionModel::kPlumbBob, 560, {-0.3, 0, 0, 0});
  ds::SynthParams p = CleanParams(cam, 4, 10);
  ds::SynthParams q = p;
  q.apply_distortion = false;
  ds::Synthesizer a(p), b(q);
  ds::SynthFrame fa, fb;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(a.Render(i, &fa));
    ASSERT_TRUE(b.Render(i, &fb));
    ASSERT_EQ(fa.truth.annotated, fb.truth.annotated);
    if (!fa.truth.annotated) continue;
    for (int j = 0; j < 3; ++j) {
      EXPECT_DOUBLE_EQ(fa.truth.p_cam_deck_m[j], fb.truth.p_cam_deck_m[j]);
      EXPECT_DOUBLE_EQ(fa.truth.n_cam_deck[j], fb.truth.n_cam_deck[j]);
    }
    EXPECT_DOUBLE_EQ(fa.truth.ring_outer_undistorted.cx, fb.truth.ring_outer_undistorted.cx);
    // Without the lens the frame's ellipse is the undistorted one.
    EXPECT_DOUBLE_EQ(fb.truth.ring_outer.cx, fb.truth.ring_outer_undistorted.cx);
    // Barrel distortion pulls the ring towards the principal point.
    const double ru = std::hypot(fa.truth.ring_outer_undistorted.cx - 319.5,
                                 fa.truth.ring_outer_undistorted.cy - 179.5);
    const double rd = std::hypot(fa.truth.ring_outer.cx - 319.5, fa.truth.ring_outer.cy - 179.5);
    EXPECT_LE(rd, ru + 1e-9);
    // The deck centre projects through K onto the undistorted deck-centre image.
    const auto& P = fb.truth.p_cam_deck_m;
    EXPECT_NEAR(cam.K.fx * P[0] / P[2] + cam.K.cx, fb.truth.center_x_px, 1e-6);
    EXPECT_NEAR(cam.K.fy * P[1] / P[2] + cam.K.cy, fb.truth.center_y_px, 1e-6);
    EXPECT_LT(fb.truth.n_cam_deck[0] * P[0] + fb.truth.n_cam_deck[1] * P[1] +
                  fb.truth.n_cam_deck[2] * P[2],
              0.0);
  }
  ds::SynthParams bad = p;
  bad.width = 800;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("camera"), std::string::npos) << why;
}
