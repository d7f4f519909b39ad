// Circle pose: the truth is one of the two solutions, the cross picks it on rendered decks,
// gravity picks it for a level deck, and the covariance matches Monte-Carlo scatter.
#include "deck/pose/deck_pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "deck/ellipses/ellipse_fit.hpp"
#include "deck/synth/deck_pattern_render.hpp"

namespace ds = deck::synth;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct View {
  Eigen::Vector3d t, n;  // deck centre, normal towards the camera (camera frame)
  ds::Homography H;
};

// A deck at `dist` m along the ray to pixel (u, v), tilted by `tilt_deg` about an axis at
// `axis_deg`, in-plane rotation `psi`.
View MakeView(const deck::CameraIntrinsics& K, double u, double v, double dist, double tilt_deg,
              double axis_deg, double psi) {
  const Eigen::Vector3d ray = Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1).normalized();
  const Eigen::Vector3d n0 = -ray;
  Eigen::Vector3d a1 = ray.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d a2 = ray.cross(a1);
  const double ax = axis_deg * kPi / 180;
  const Eigen::Vector3d axis = std::cos(ax) * a1 + std::sin(ax) * a2;
  const Eigen::Vector3d n = Eigen::AngleAxisd(tilt_deg * kPi / 180, axis) * n0;
  Eigen::Vector3d e1 = n.cross(axis).normalized();
  e1 = Eigen::AngleAxisd(psi, n) * e1;
  // Deck x, y axes with z = x cross y pointing away from the camera side: r3 = -n.
  const Eigen::Vector3d e2 = (-n).cross(e1);
  View w;
  w.t = dist * ray;
  w.n = n;
  w.H = ds::HomographyFromPose(K.fx, K.fy, K.cx, K.cy, {e1.x(), e1.y(), e1.z()},
                               {e2.x(), e2.y(), e2.z()}, {w.t.x(), w.t.y(), w.t.z()});
  return w;
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / kPi;
}

const deck::CameraIntrinsics kK{420, 420, 319.5, 179.5, 640, 360};

}  // namespace

TEST(CirclePose, TruthIsOneOfTheTwoSolutions) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 200; ++i) {
    const View w = MakeView(kK, 60 + 520 * U(rng), 40 + 280 * U(rng), 2 + 6 * U(rng), 70 * U(rng),
                            360 * U(rng), 6.28 * U(rng));
    deck::Ellipse e;
    ASSERT_TRUE(ds::ProjectCircle(w.H, 0.525, &e));
    deck::CirclePoseSolution s[2];
    ASSERT_EQ(deck::SolveCirclePose(e, kK, 0.525, s), 2);
    double best_p = 1e9, best_n = 1e9;
    for (const auto& q : s) {
      const Eigen::Vector3d p(q.p_cam_m[0], q.p_cam_m[1], q.p_cam_m[2]);
      const Eigen::Vector3d n(q.n_cam[0], q.n_cam[1], q.n_cam[2]);
      EXPECT_NEAR(n.norm(), 1.0, 1e-9);
      EXPECT_LT(n.dot(p), 0.0);  // faces the camera
      if (AngleDeg(n, w.n) < best_n) {
        best_n = AngleDeg(n, w.n);
        best_p = (p - w.t).norm();
      }
    }
    EXPECT_LT(best_n, 1e-4) << "view " << i;
    EXPECT_LT(best_p, 1e-6 * w.t.norm()) << "view " << i;
  }
}

TEST(DeckPose, CrossResolvesTheAmbiguityOnRenderedDecks) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  deck::CameraModel cam = deck::CameraModel::Pinhole(kK);
  deck::DeckPoseParams pp;
  int right = 0, decided = 0, n = 0;
  for (int i = 0; i < 60; ++i) {
    const View w = MakeView(kK, 150 + 340 * U(rng), 100 + 160 * U(rng), 2 + 4 * U(rng),
                            15 + 45 * U(rng), 360 * U(rng), 6.28 * U(rng));
    cv::Mat img(360, 640, CV_8UC1, cv::Scalar(90));
    ASSERT_TRUE(ds::RenderDeck(ds::DeckPatternSpec{}, w.H, ds::DeckShading{}, &img));
    deck::Ellipse e;
    ASSERT_TRUE(ds::ProjectCircle(w.H, 0.525, &e));
    const deck::ImageView view(img.data, img.cols, img.rows, img.step);
    const deck::DeckPose p = deck::EstimateDeckPose(view, e, cam, pp);
    ASSERT_TRUE(p.valid);
    ++n;
    if (p.resolved_by == deck::PoseAmbiguity::kCross) ++decided;
    const Eigen::Vector3d nn(p.n_cam_deck[0], p.n_cam_deck[1], p.n_cam_deck[2]);
    if (AngleDeg(nn, w.n) < 0.01) ++right;
  }
  EXPECT_EQ(right, n);
  EXPECT_EQ(decided, n);
}

TEST(DeckPose, GravityResolvesALevelDeckWithoutTheImage) {
  deck::CameraModel cam = deck::CameraModel::Pinhole(kK);
  // Camera pitched down 60 deg: gravity in the camera frame.
  const double pitch = 60 * kPi / 180;
  const Eigen::Vector3d g_cam(0, std::cos(pitch), std::sin(pitch));
  // A level deck: its normal is -g.
  const Eigen::Vector3d n = -g_cam;
  const Eigen::Vector3d t(0.4, 0.3, 5.0);
  Eigen::Vector3d e1 = n.cross(Eigen::Vector3d::UnitX()).normalized();
  const Eigen::Vector3d e2 = (-n).cross(e1);
  const ds::Homography H =
      ds::HomographyFromPose(kK.fx, kK.fy, kK.cx, kK.cy, {e1.x(), e1.y(), e1.z()},
                             {e2.x(), e2.y(), e2.z()}, {t.x(), t.y(), t.z()});
  deck::Ellipse e;
  ASSERT_TRUE(ds::ProjectCircle(H, 0.525, &e));
  const deck::Vec3d g{g_cam.x(), g_cam.y(), g_cam.z()};
  const deck::DeckPose p = deck::EstimateDeckPose(deck::ImageView(), e, cam, {}, &g);
  ASSERT_TRUE(p.valid);
  EXPECT_EQ(p.resolved_by, deck::PoseAmbiguity::kGravity);
  EXPECT_LT(AngleDeg(Eigen::Vector3d(p.n_cam_deck[0], p.n_cam_deck[1], p.n_cam_deck[2]), n), 1e-4);
  const deck::DeckPose q = deck::EstimateDeckPose(deck::ImageView(), e, cam, {});
  EXPECT_EQ(q.resolved_by, deck::PoseAmbiguity::kUnresolved);
}

TEST(DeckPose, CovarianceMatchesMonteCarloScatter) {
  // Edge points with Gaussian normal noise -> fitted ellipse -> pose; the scatter of the
  // position matches the predicted covariance (ratio of traces within 0.6..1.6).
  deck::CameraModel cam = deck::CameraModel::Pinhole(kK);
  const View w = MakeView(kK, 300, 200, 4.0, 35, 20, 0.3);
  deck::Ellipse e;
  ASSERT_TRUE(ds::ProjectCircle(w.H, 0.525, &e));
  deck::DeckPoseParams pp;
  pp.edge_noise_px = 0.5;
  const deck::DeckPose p0 = deck::EstimateDeckPose(deck::ImageView(), e, cam, pp);
  ASSERT_TRUE(p0.valid);
  const Eigen::Vector3d n0(p0.n_cam_deck[0], p0.n_cam_deck[1], p0.n_cam_deck[2]);
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0, pp.edge_noise_px);
  // One edge point per pixel of perimeter, as EllipseCovariance assumes.
  const int npts = static_cast<int>(2 * kPi * std::sqrt(0.5 * (e.a * e.a + e.b * e.b)));
  std::vector<deck::Point2f> pts(npts);
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  const int trials = 400;
  for (int k = 0; k < trials; ++k) {
    for (int i = 0; i < npts; ++i) {
      const double t = 2 * kPi * i / npts;
      const auto q = e.PointAt(t);
      const double c = std::cos(e.theta_rad), s = std::sin(e.theta_rad);
      double nx = c * std::cos(t) / e.a - s * std::sin(t) / e.b;
      double ny = s * std::cos(t) / e.a + c * std::sin(t) / e.b;
      const double nl = std::hypot(nx, ny);
      const double d = N(rng);
      pts[i] = {static_cast<float>(q[0] + d * nx / nl), static_cast<float>(q[1] + d * ny / nl)};
    }
    deck::Ellipse f;
    ASSERT_TRUE(deck::FitEllipse(pts.data(), npts, &f));
    deck::CirclePoseSolution s[2];
    ASSERT_EQ(deck::SolveCirclePose(f, kK, 0.525, s), 2);
    const int j = Eigen::Vector3d(s[0].n_cam[0], s[0].n_cam[1], s[0].n_cam[2]).dot(n0) >
                          Eigen::Vector3d(s[1].n_cam[0], s[1].n_cam[1], s[1].n_cam[2]).dot(n0)
                      ? 0
                      : 1;
    const Eigen::Vector3d d(s[j].p_cam_m[0] - p0.p_cam_deck_m[0],
                            s[j].p_cam_m[1] - p0.p_cam_deck_m[1],
                            s[j].p_cam_m[2] - p0.p_cam_deck_m[2]);
    S += d * d.transpose() / trials;
  }
  const double pred = p0.cov_p_m2[0] + p0.cov_p_m2[4] + p0.cov_p_m2[8];
  const double ratio = S.trace() / pred;
  EXPECT_GT(ratio, 0.6) << "scatter " << S.trace() << " predicted " << pred;
  EXPECT_LT(ratio, 1.6) << "scatter " << S.trace() << " predicted " << pred;
}
