// The distortion models against OpenCV's own projection (the reference implementation of the
// calibrations deck reads), Newton's inverse, Jacobians, and the validity rules.
#include "deck/core/camera_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/calib3d.hpp>

namespace {

deck::CameraModel Cam(deck::DistortionModel m, std::vector<double> k, double f = 420.0) {
  deck::CameraModel c;
  c.K = {f, f * 1.01, 319.5, 179.5, 640, 360};
  c.model = m;
  for (size_t i = 0; i < k.size(); ++i) c.coeffs[i] = k[i];
  return c;
}

// OpenCV's projection of normalised points (x, y, 1) through K and D.
std::vector<cv::Point2d> OpenCvProject(const deck::CameraModel& c,
                                       const std::vector<cv::Point3d>& pts) {
  cv::Matx33d K(c.K.fx, 0, c.K.cx, 0, c.K.fy, c.K.cy, 0, 0, 1);
  std::vector<cv::Point2d> out;
  const int n = deck::DistortionCoefficientCount(c.model);
  std::vector<double> D(c.coeffs.begin(), c.coeffs.begin() + n);
  if (c.model == deck::DistortionModel::kEquidistant) {
    cv::fisheye::projectPoints(pts, out, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D);
  } else {
    cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, out);
  }
  return out;
}

std::vector<cv::Point3d> Grid(double half) {
  std::vector<cv::Point3d> pts;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) pts.emplace_back(half * i / 6.0, 0.6 * half * j / 6.0, 1.0);
  return pts;
}

}  // namespace

TEST(CameraModel, MatchesOpenCvProjection) {
  struct Case {
    deck::CameraModel cam;
    double half;  // extent of the normalised grid
  };
  const std::vector<Case> cases = {
      {Cam(deck::DistortionModel::kPlumbBob, {-0.3, 0.0, 0.0, 0.0, 0.0}, 560), 0.8},
      {Cam(deck::DistortionModel::kPlumbBob, {-0.28, 0.09, 0.001, -0.002, -0.01}), 0.8},
      {Cam(deck::DistortionModel::kRationalPolynomial,
           {0.5, -0.1, 0.0005, 0.001, 0.002, 0.8, -0.05, 0.01}),
       0.9},
      {Cam(deck::DistortionModel::kEquidistant, {0.02, -0.01, 0.003, -0.0005}, 250), 3.5},
  };
  for (const Case& c : cases) {
    const std::vector<cv::Point3d> pts = Grid(c.half);
    const std::vector<cv::Point2d> ref = OpenCvProject(c.cam, pts);
    for (size_t i = 0; i < pts.size(); ++i) {
      double u, v;
      c.cam.DistortPixel(c.cam.K.fx * pts[i].x + c.cam.K.cx, c.cam.K.fy * pts[i].y + c.cam.K.cy, &u,
                         &v);
      ASSERT_NEAR(u, ref[i].x, 1e-6) << deck::DistortionModelName(c.cam.model) << " pt " << i;
      ASSERT_NEAR(v, ref[i].y, 1e-6) << deck::DistortionModelName(c.cam.model) << " pt " << i;
    }
  }
}

TEST(CameraModel, UndistortInvertsDistortAndMatchesOpenCv) {
  const std::vector<deck::CameraModel> cams = {
      Cam(deck::DistortionModel::kPlumbBob, {-0.3, 0.0, 0.0, 0.0, 0.0}, 560),
      Cam(deck::DistortionModel::kPlumbBob, {-0.28, 0.09, 0.001, -0.002, -0.01}),
      Cam(deck::DistortionModel::kRationalPolynomial,
          {0.5, -0.1, 0.0005, 0.001, 0.002, 0.8, -0.05, 0.01}),
      Cam(deck::DistortionModel::kEquidistant, {0.02, -0.01, 0.003, -0.0005}, 250),
  };
  for (const deck::CameraModel& c : cams) {
    std::string why;
    ASSERT_TRUE(c.IsValid(&why)) << deck::DistortionModelName(c.model) << ": " << why;
    std::vector<cv::Point2d> px;
    for (int y = 0; y < 360; y += 37)
      for (int x = 0; x < 640; x += 41) px.emplace_back(x, y);
    px.emplace_back(0, 0);
    px.emplace_back(639, 359);
    cv::Matx33d K(c.K.fx, 0, c.K.cx, 0, c.K.fy, c.K.cy, 0, 0, 1);
    const int n = deck::DistortionCoefficientCount(c.model);
    std::vector<double> D(c.coeffs.begin(), c.coeffs.begin() + n);
    std::vector<cv::Point2d> ref;
    if (c.model == deck::DistortionModel::kEquidistant)
      cv::fisheye::undistortPoints(px, ref, K, D, cv::noArray(), K,
                                   cv::TermCriteria(cv::TermCriteria::COUNT, 50, 0));
    else
      cv::undistortPoints(px, ref, K, D, cv::noArray(), K,
                          cv::TermCriteria(cv::TermCriteria::COUNT, 200, 0));
    for (size_t i = 0; i < px.size(); ++i) {
      double uu, vu, u, v;
      ASSERT_TRUE(c.UndistortPixel(px[i].x, px[i].y, &uu, &vu));
      c.DistortPixel(uu, vu, &u, &v);
      EXPECT_NEAR(u, px[i].x, 1e-6);
      EXPECT_NEAR(v, px[i].y, 1e-6);
      // OpenCV's fixed-point iteration converges slowly near the corners: 0.05 px agreement.
      EXPECT_NEAR(uu, ref[i].x, 0.05) << deck::DistortionModelName(c.model) << " " << px[i];
      EXPECT_NEAR(vu, ref[i].y, 0.05) << deck::DistortionModelName(c.model) << " " << px[i];
    }
  }
}

TEST(CameraModel, JacobianMatchesNumeric) {
  const std::vector<deck::CameraModel> cams = {
      Cam(deck::DistortionModel::kRationalPolynomial,
          {0.5, -0.1, 0.0005, 0.001, 0.002, 0.8, -0.05, 0.01}),
      Cam(deck::DistortionModel::kEquidistant, {0.02, -0.01, 0.003, -0.0005}, 250),
  };
  for (const deck::CameraModel& c : cams) {
    for (double x : {-0.7, 0.0, 0.3}) {
      for (double y : {-0.4, 0.01, 0.5}) {
        double xd, yd, J[4];
        c.Distort(x, y, &xd, &yd, J);
        const double h = 1e-6;
        double a, b, a2, b2;
        c.Distort(x + h, y, &a, &b);
        c.Distort(x - h, y, &a2, &b2);
        EXPECT_NEAR(J[0], (a - a2) / (2 * h), 1e-6);
        EXPECT_NEAR(J[2], (b - b2) / (2 * h), 1e-6);
        c.Distort(x, y + h, &a, &b);
        c.Distort(x, y - h, &a2, &b2);
        EXPECT_NEAR(J[1], (a - a2) / (2 * h), 1e-6);
        EXPECT_NEAR(J[3], (b - b2) / (2 * h), 1e-6);
      }
    }
  }
}

TEST(CameraModel, RejectsFoldsUnusedCoefficientsAndBadIntrinsics) {
  std::string why;
  // k1 = -0.3 at f = 380 folds back before the corners of a 640x360 frame.
  deck::CameraModel c = Cam(deck::DistortionModel::kPlumbBob, {-0.3}, 380);
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("plumb_bob"), std::string::npos) << why;
  c = Cam(deck::DistortionModel::kEquidistant, {0.02, 0, 0, 0, 0.1}, 250);
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("coeffs[4]"), std::string::npos) << why;
  c = Cam(deck::DistortionModel::kNone, {});
  c.K.fx = -1;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("fx"), std::string::npos) << why;
  c = Cam(deck::DistortionModel::kPlumbBob, {});
  c.coeffs[1] = NAN;
  EXPECT_FALSE(c.IsValid(&why));
  EXPECT_NE(why.find("coeffs[1]"), std::string::npos) << why;
  EXPECT_FALSE(Cam(deck::DistortionModel::kPlumbBob, {}).HasDistortion());
  EXPECT_TRUE(Cam(deck::DistortionModel::kEquidistant, {}).HasDistortion());
}

TEST(CameraModel, ModelNamesRoundTrip) {
  for (auto m : {deck::DistortionModel::kNone, deck::DistortionModel::kPlumbBob,
                 deck::DistortionModel::kRationalPolynomial, deck::DistortionModel::kEquidistant}) {
    deck::DistortionModel back;
    ASSERT_TRUE(deck::ParseDistortionModel(deck::DistortionModelName(m), &back));
    EXPECT_EQ(back, m);
  }
  deck::DistortionModel m;
  EXPECT_TRUE(deck::ParseDistortionModel("fisheye", &m));
  EXPECT_EQ(m, deck::DistortionModel::kEquidistant);
  EXPECT_FALSE(deck::ParseDistortionModel("double_sphere", &m));
}
