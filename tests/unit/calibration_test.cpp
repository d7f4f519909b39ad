// Calibration files as OpenCV's calibration sample and ROS's camera_calibration_parsers write
// them, and the errors that name the field.
#include "deck/io/calibration.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/core.hpp>

namespace fs = std::filesystem;

namespace {

class Calibration : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("deck_calib_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  // What OpenCV's calibration sample (samples/cpp/calibration.cpp) writes, via FileStorage.
  std::string OpenCvSample(const std::string& name, const cv::Mat& D, bool fisheye = false) {
    const std::string p = (dir_ / name).string();
    cv::FileStorage f(p, cv::FileStorage::WRITE);
    f << "calibration_time"
      << "Tue Dec 15 2026";
    f << "nr_of_frames" << 25 << "image_width" << 640 << "image_height" << 360;
    f << "board_width" << 9 << "board_height" << 6 << "square_size" << 0.025;
    f << "flags" << 0;
    if (fisheye) f << "fisheye_model" << 1;
    f << "camera_matrix" << (cv::Mat_<double>(3, 3) << 410.5, 0, 321.2, 0, 412.0, 178.9, 0, 0, 1);
    f << "distortion_coefficients" << D;
    f << "avg_reprojection_error" << 0.21;
    return p;
  }
  fs::path dir_;
};

const char* kRosYaml = R"(image_width: 640
image_height: 360
camera_name: downward
camera_matrix:
  rows: 3
  cols: 3
  data: [430.2, 0.0, 306.6, 0.0, 430.5, 177.2, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.2875, 0.0811, -0.000185, -0.000014, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [336.2, 0.0, 306.0, 0.0, 0.0, 383.0, 225.9, 0.0, 0.0, 0.0, 1.0, 0.0]
)";

}  // namespace

TEST_F(Calibration, ReadsOpenCvSampleYamlAndXml) {
  for (const char* name : {"cam.yaml", "cam.xml"}) {
    const std::string p =
        OpenCvSample(name, (cv::Mat_<double>(5, 1) << -0.3, 0.09, 0.001, -0.002, 0.0));
    deck::CameraModel c;
    const deck::Status s = deck::LoadCameraModel(p, &c);
    ASSERT_TRUE(s.ok()) << s.message();
    EXPECT_EQ(c.model, deck::DistortionModel::kPlumbBob);
    EXPECT_DOUBLE_EQ(c.K.fx, 410.5);
    EXPECT_DOUBLE_EQ(c.K.fy, 412.0);
    EXPECT_DOUBLE_EQ(c.K.cx, 321.2);
    EXPECT_DOUBLE_EQ(c.K.cy, 178.9);
    EXPECT_EQ(c.K.width, 640);
    EXPECT_EQ(c.K.height, 360);
    EXPECT_DOUBLE_EQ(c.coeffs[0], -0.3);
    EXPECT_DOUBLE_EQ(c.coeffs[3], -0.002);
  }
}

TEST_F(Calibration, ReadsRationalAndFisheye) {
  deck::CameraModel c;
  std::string p = OpenCvSample(
      "rat.yaml", (cv::Mat_<double>(1, 8) << 0.5, -0.1, 0.0005, 0.001, 0.002, 0.8, -0.05, 0.01));
  const deck::Status sr = deck::LoadCameraModel(p, &c);
  ASSERT_TRUE(sr.ok()) << sr.message();
  EXPECT_EQ(c.model, deck::DistortionModel::kRationalPolynomial);
  EXPECT_DOUBLE_EQ(c.coeffs[5], 0.8);
  p = OpenCvSample("fish.yaml", (cv::Mat_<double>(4, 1) << 0.02, -0.01, 0.003, -0.0005), true);
  const deck::Status s = deck::LoadCameraModel(p, &c);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(c.model, deck::DistortionModel::kEquidistant);
  EXPECT_DOUBLE_EQ(c.coeffs[3], -0.0005);
  // 14 OpenCV coefficients whose thin-prism and tilt terms are zero are plumb_bob.
  cv::Mat d14 = cv::Mat::zeros(1, 14, CV_64F);
  d14.at<double>(0) = -0.1;
  p = OpenCvSample("d14.yaml", d14);
  ASSERT_TRUE(deck::LoadCameraModel(p, &c).ok());
  EXPECT_EQ(c.model, deck::DistortionModel::kPlumbBob);
  d14.at<double>(9) = 0.01;
  p = OpenCvSample("d14b.yaml", d14);
  const deck::Status s2 = deck::LoadCameraModel(p, &c);
  EXPECT_FALSE(s2.ok());
  EXPECT_NE(s2.message().find("distortion_coefficients[9]"), std::string::npos) << s2.message();
}

TEST_F(Calibration, ReadsRosCameraInfoYaml) {
  const std::string p = Write("ros.yaml", kRosYaml);
  deck::CameraModel c;
  const deck::Status s = deck::LoadCameraModel(p, &c);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(c.model, deck::DistortionModel::kPlumbBob);
  EXPECT_DOUBLE_EQ(c.K.fx, 430.2);
  EXPECT_DOUBLE_EQ(c.K.cy, 177.2);
  EXPECT_DOUBLE_EQ(c.coeffs[1], 0.0811);
  // What deck writes, both layouts, reads back the same.
  for (const std::string& q : {(dir_ / "saved.yaml").string(), (dir_ / "saved.xml").string()}) {
    ASSERT_TRUE(deck::SaveCameraModel(q, c).ok());
    deck::CameraModel d;
    ASSERT_TRUE(deck::LoadCameraModel(q, &d).ok()) << q;
    EXPECT_EQ(d.model, c.model);
    EXPECT_DOUBLE_EQ(d.K.fx, c.K.fx);
    EXPECT_DOUBLE_EQ(d.coeffs[1], c.coeffs[1]);
  }
  deck::CameraModel e;
  ASSERT_TRUE(deck::LoadCameraModel(Write("info.yaml", deck::CameraInfoYaml(c)), &e).ok());
  EXPECT_DOUBLE_EQ(e.coeffs[0], c.coeffs[0]);
  EXPECT_DOUBLE_EQ(e.K.cx, c.K.cx);
}

TEST_F(Calibration, ErrorsNameTheFileAndTheField) {
  struct Case {
    std::string text, expect;
  };
  std::string no_k = kRosYaml;
  no_k.replace(no_k.find("camera_matrix"), 13, "camera_matrx");
  std::string k23 = kRosYaml;
  k23.replace(k23.find("rows: 3"), 7, "rows: 2");
  std::string d3 = kRosYaml;
  const std::string d5 = "cols: 5\n  data: [-0.2875, 0.0811, -0.000185, -0.000014, 0.0]";
  d3.replace(d3.find(d5), d5.size(), "cols: 3\n  data: [-0.2875, 0.0811, -0.000185]");
  std::string model = kRosYaml;
  model.replace(model.find("plumb_bob"), 9, "double_sphere");
  std::string pp = kRosYaml;
  pp.replace(pp.find("306.6"), 5, "906.6");
  std::string nowidth = kRosYaml;
  nowidth.replace(0, nowidth.find('\n') + 1, "");
  std::string fold = kRosYaml;
  fold.replace(fold.find("-0.2875, 0.0811"), 15, "-0.9000, 0.0000");
  const std::vector<Case> cases = {
      {no_k, "camera_matrix"},
      {k23, "camera_matrix"},
      {d3, "distortion_coefficients: the plumb_bob model takes 5"},
      {model, "distortion_model 'double_sphere'"},
      {pp, "principal point"},
      {nowidth, "image_width"},
      {fold, "distortion_coefficients: the plumb_bob distortion"},
      {"camera_matrix: [1, 2\n", "not a readable"},
      {"", "empty"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const std::string p = Write("bad" + std::to_string(i) + ".yaml", cases[i].text);
    deck::CameraModel c;
    const deck::Status s = deck::LoadCameraModel(p, &c);
    ASSERT_FALSE(s.ok()) << "case " << i;
    EXPECT_NE(s.message().find(p), std::string::npos) << s.message();
    EXPECT_NE(s.message().find(cases[i].expect), std::string::npos)
        << "case " << i << ": " << s.message();
  }
  deck::CameraModel c;
  const deck::Status s = deck::LoadCameraModel((dir_ / "missing.yaml").string(), &c);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("cannot open"), std::string::npos);
}

TEST(CameraInfo, MessageFieldsAndErrors) {
  deck::CameraModel c;
  const std::vector<double> K = {400, 0, 320, 0, 400, 180, 0, 0, 1};
  ASSERT_TRUE(deck::CameraModelFromCameraInfo(640, 360, "equidistant", K, {0.01, 0.0, 0.0, 0.0},
                                              "bag:/cam/info", &c)
                  .ok());
  EXPECT_EQ(c.model, deck::DistortionModel::kEquidistant);
  deck::Status s =
      deck::CameraModelFromCameraInfo(640, 360, "plumb_bob", K, {0.1, 0.2}, "bag:/cam/info", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("bag:/cam/info: D"), std::string::npos) << s.message();
  s = deck::CameraModelFromCameraInfo(640, 360, "plumb_bob", std::vector<double>(9, 0.0), {},
                                      "info", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not calibrated"), std::string::npos) << s.message();
  s = deck::CameraModelFromCameraInfo(0, 360, "plumb_bob", K, {}, "info", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("image_width"), std::string::npos) << s.message();
  // An empty model with an empty D is a pinhole camera.
  ASSERT_TRUE(deck::CameraModelFromCameraInfo(640, 360, "", K, {}, "info", &c).ok());
  EXPECT_FALSE(c.HasDistortion());
}
