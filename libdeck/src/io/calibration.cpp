#include "deck/io/calibration.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include <opencv2/core.hpp>

namespace deck {
namespace {

std::string Num(double v) {
  char b[64];
  std::snprintf(b, sizeof(b), "%.10g", v);
  return b;
}

// Reads a matrix node: an `!!opencv-matrix` or ROS {rows, cols, data} map, or a plain sequence.
// Returns an error message (empty on success).
std::string ReadMatrix(const cv::FileNode& n, const char* name, std::vector<double>* values,
                       int* rows, int* cols) {
  values->clear();
  cv::FileNode data = n;
  *rows = *cols = -1;
  if (n.isMap()) {
    data = n["data"];
    if (data.empty() || !data.isSeq()) return std::string(name) + " has no 'data' sequence";
    if (!n["rows"].empty()) *rows = static_cast<int>(n["rows"].real());
    if (!n["cols"].empty()) *cols = static_cast<int>(n["cols"].real());
  } else if (!n.isSeq()) {
    return std::string(name) + " must be a matrix or a list of numbers";
  }
  for (cv::FileNodeIterator it = data.begin(); it != data.end(); ++it) {
    const cv::FileNode v = *it;
    if (!(v.isReal() || v.isInt()))
      return std::string(name) + " holds a value that is not a number";
    values->push_back(v.real());
  }
  const int n_vals = static_cast<int>(values->size());
  if (*rows < 0 && *cols < 0) {
    *rows = 1;
    *cols = n_vals;
  } else if (*rows < 0) {
    *rows = *cols > 0 ? n_vals / *cols : 0;
  } else if (*cols < 0) {
    *cols = *rows > 0 ? n_vals / *rows : 0;
  }
  if (*rows * *cols != n_vals)
    return std::string(name) + " declares " + std::to_string(*rows) + "x" + std::to_string(*cols) +
           " but holds " + std::to_string(n_vals) + " values";
  return "";
}

// Common checks of K and the coefficient count; fills *out (not yet IsValid-checked).
std::string Assemble(int width, int height, DistortionModel model, const std::vector<double>& K,
                     std::vector<double> D, const char* k_name, const char* d_name,
                     CameraModel* out) {
  if (K.size() != 9)
    return std::string(k_name) + " must be 3x3 (9 values, got " + std::to_string(K.size()) + ")";
  for (int i = 0; i < 9; ++i)
    if (!std::isfinite(K[i])) return std::string(k_name) + " holds a value that is not finite";
  if (K[3] != 0 || K[6] != 0 || K[7] != 0 || std::abs(K[8] - 1.0) > 1e-9)
    return std::string(k_name) + " must have the form [fx 0 cx; 0 fy cy; 0 0 1] (got last row " +
           Num(K[6]) + " " + Num(K[7]) + " " + Num(K[8]) + ", K[1][0] " + Num(K[3]) + ")";
  if (std::abs(K[1]) > 1e-9 * std::max(1.0, std::abs(K[0])))
    return std::string(k_name) + "[0][1] (skew " + Num(K[1]) +
           ") must be 0: skewed pixels are not supported";
  if (!(K[0] > 0) || !(K[4] > 0))
    return std::string(k_name) + ": focal lengths fx = " + Num(K[0]) + ", fy = " + Num(K[4]) +
           " must be > 0";
  if (width <= 0) return "image_width must be > 0 (got " + std::to_string(width) + ")";
  if (height <= 0) return "image_height must be > 0 (got " + std::to_string(height) + ")";
  if (K[2] < 0 || K[2] > width || K[5] < 0 || K[5] > height)
    return std::string(k_name) + ": the principal point (" + Num(K[2]) + ", " + Num(K[5]) +
           ") lies outside the " + std::to_string(width) + "x" + std::to_string(height) +
           " image (image_width/image_height or the matrix is wrong)";
  for (double d : D)
    if (!std::isfinite(d)) return std::string(d_name) + " holds a value that is not finite";
  // Trailing terms that deck does not model must be zero.
  const int want = DistortionCoefficientCount(model);
  if (model == DistortionModel::kPlumbBob && D.size() == 4) D.push_back(0.0);
  if ((model == DistortionModel::kPlumbBob || model == DistortionModel::kRationalPolynomial) &&
      (D.size() == 12 || D.size() == 14)) {
    for (size_t i = 8; i < D.size(); ++i)
      if (D[i] != 0.0)
        return std::string(d_name) + "[" + std::to_string(i) +
               "] is a thin-prism or tilt term, which deck does not model (must be 0)";
    D.resize(8);
    bool rational = false;
    for (int i = 5; i < 8; ++i) rational = rational || D[i] != 0.0;
    model = rational ? DistortionModel::kRationalPolynomial : DistortionModel::kPlumbBob;
    if (!rational) D.resize(5);
  }
  const int have = static_cast<int>(D.size());
  if (model == DistortionModel::kNone && have > 0) {
    for (double d : D)
      if (d != 0.0) return std::string(d_name) + " holds non-zero values but the model is 'none'";
    D.clear();
  } else if (have != DistortionCoefficientCount(model)) {
    return std::string(d_name) + ": the " + DistortionModelName(model) + " model takes " +
           std::to_string(want) + " coefficients (" +
           (model == DistortionModel::kPlumbBob             ? "k1 k2 p1 p2 k3"
            : model == DistortionModel::kRationalPolynomial ? "k1 k2 p1 p2 k3 k4 k5 k6"
                                                            : "k1 k2 k3 k4") +
           "), got " + std::to_string(have);
  }
  out->K = CameraIntrinsics{K[0], K[4], K[2], K[5], width, height};
  out->model = model;
  out->coeffs.fill(0.0);
  for (size_t i = 0; i < D.size() && i < 8; ++i) out->coeffs[i] = D[i];
  return "";
}

// OpenCV names the line of a parse error; we may have prepended a %YAML line.
std::string ParseError(const std::string& what, int shift) {
  std::smatch m;
  static const std::regex line_re("\\((\\d+)\\)");
  if (shift != 0 && std::regex_search(what, m, line_re)) {
    const int line = std::stoi(m[1]) - shift;
    return m.prefix().str() + "(line " + std::to_string(line) + ")" + m.suffix().str();
  }
  return what;
}

// CameraModel::IsValid names its own fields; say them as the file does.
std::string FieldName(const std::string& why, const char* d_name) {
  const std::string prefix = "CameraModel.coeffs";
  if (why.compare(0, prefix.size(), prefix) == 0)
    return std::string(d_name ? d_name : "distortion_coefficients") + why.substr(prefix.size());
  return why;
}

cv::FileNode First(const cv::FileStorage& fs, std::initializer_list<const char*> names,
                   const char** found) {
  for (const char* n : names) {
    cv::FileNode node = fs[n];
    if (!node.empty()) {
      *found = n;
      return node;
    }
  }
  *found = *names.begin();
  return cv::FileNode();
}

}  // namespace

Status CameraModelFromCameraInfo(int width, int height, const std::string& distortion_model,
                                 const std::vector<double>& K, const std::vector<double>& D,
                                 const std::string& what, CameraModel* out) {
  DistortionModel model = DistortionModel::kNone;
  if (distortion_model.empty() && !D.empty()) {
    bool any = false;
    for (double d : D) any = any || d != 0.0;
    if (any) return Status::Error(what + ": distortion_model is empty but D holds coefficients");
  } else if (!ParseDistortionModel(distortion_model, &model)) {
    return Status::Error(what + ": distortion_model '" + distortion_model +
                         "' is not supported (plumb_bob, rational_polynomial or equidistant)");
  }
  bool allzero = true;
  for (double k : K) allzero = allzero && k == 0.0;
  if (K.size() == 9 && allzero)
    return Status::Error(what + ": K is all zero (the camera is not calibrated)");
  CameraModel cam;
  const std::string err = Assemble(width, height, model, K, D, "K", "D", &cam);
  if (!err.empty()) return Status::Error(what + ": " + err);
  std::string why;
  if (!cam.IsValid(&why)) return Status::Error(what + ": " + FieldName(why, "D"));
  *out = cam;
  return Status::Ok();
}

Status LoadCameraModel(const std::string& path, CameraModel* out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::Error(path + ": cannot open calibration file");
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  if (text.empty()) return Status::Error(path + ": empty calibration file");
  // Format from the content: XML starts with '<'; OpenCV's YAML needs a %YAML directive,
  // which ROS files (camera_calibration_parsers) lack, so one is prepended.
  size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return Status::Error(path + ": empty calibration file");
  int shift = 0, format = cv::FileStorage::FORMAT_YAML;
  if (text[first] == '<') {
    format = cv::FileStorage::FORMAT_XML;
  } else if (text[first] == '{') {
    format = cv::FileStorage::FORMAT_JSON;
  } else if (text.compare(first, 5, "%YAML") != 0) {
    text = "%YAML:1.0\n" + text;
    shift = 1;
  } else if (text.compare(first, 6, "%YAML ") == 0) {
    // "%YAML 1.2" (space) is not understood by OpenCV 4.6: normalise the directive.
    const size_t eol = text.find('\n', first);
    text = "%YAML:1.0" + text.substr(eol == std::string::npos ? text.size() : eol);
  }
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | format);
  } catch (const cv::Exception& e) {
    return Status::Error(path + ": not a readable YAML/XML calibration file (" +
                         ParseError(e.msg, shift) + ")");
  }
  if (!fs.isOpened()) return Status::Error(path + ": not a readable YAML/XML calibration file");
  try {
    const char* k_name = nullptr;
    const char* d_name = nullptr;
    const cv::FileNode kn = First(fs, {"camera_matrix", "cameraMatrix", "K", "k"}, &k_name);
    if (kn.empty())
      return Status::Error(path + ": no camera_matrix (the 3x3 intrinsic matrix) in the file");
    std::vector<double> K, D;
    int rows = 0, cols = 0;
    std::string err = ReadMatrix(kn, k_name, &K, &rows, &cols);
    if (err.empty() && (rows != 3 || cols != 3))
      err = std::string(k_name) + " must be 3x3 (got " + std::to_string(rows) + "x" +
            std::to_string(cols) + ")";
    if (!err.empty()) return Status::Error(path + ": " + err);
    const cv::FileNode dn =
        First(fs, {"distortion_coefficients", "dist_coeffs", "distCoeffs", "distortion", "D", "d"},
              &d_name);
    if (!dn.empty()) {
      err = ReadMatrix(dn, d_name, &D, &rows, &cols);
      if (err.empty() && rows != 1 && cols != 1)
        err = std::string(d_name) + " must be a vector (got " + std::to_string(rows) + "x" +
              std::to_string(cols) + ")";
      if (!err.empty()) return Status::Error(path + ": " + err);
    }
    int width = 0, height = 0;
    const cv::FileNode wn = fs["image_width"], hn = fs["image_height"];
    if (!wn.empty() || !hn.empty()) {
      if (wn.empty() || !(wn.isInt() || wn.isReal()))
        return Status::Error(path + ": image_width is missing or not a number");
      if (hn.empty() || !(hn.isInt() || hn.isReal()))
        return Status::Error(path + ": image_height is missing or not a number");
      width = static_cast<int>(wn.real());
      height = static_cast<int>(hn.real());
    } else if (!fs["image_size"].empty()) {
      std::vector<double> sz;
      err = ReadMatrix(fs["image_size"], "image_size", &sz, &rows, &cols);
      if (!err.empty() || sz.size() != 2)
        return Status::Error(path + ": image_size must be [width, height]");
      width = static_cast<int>(sz[0]);
      height = static_cast<int>(sz[1]);
    } else {
      return Status::Error(path +
                           ": image_width and image_height are missing (the calibration is "
                           "only valid for the frame size it was made with)");
    }
    // The model: an explicit name, OpenCV's fisheye flag, or the number of coefficients.
    DistortionModel model = DistortionModel::kPlumbBob;
    const cv::FileNode mn = fs["distortion_model"];
    const cv::FileNode fish = fs["fisheye_model"];
    if (!mn.empty()) {
      if (!mn.isString())
        return Status::Error(path +
                             ": distortion_model must be a string (plumb_bob, "
                             "rational_polynomial or equidistant)");
      if (!ParseDistortionModel(mn.string(), &model))
        return Status::Error(path + ": distortion_model '" + mn.string() +
                             "' is not supported (plumb_bob, rational_polynomial or "
                             "equidistant)");
    } else if (!fish.empty() && fish.real() != 0.0) {
      model = DistortionModel::kEquidistant;
    } else if (D.size() == 8) {
      model = DistortionModel::kRationalPolynomial;
    } else if (D.empty()) {
      model = DistortionModel::kNone;
    }
    CameraModel cam;
    err = Assemble(width, height, model, K, D, k_name, d_name ? d_name : "distortion_coefficients",
                   &cam);
    if (!err.empty()) return Status::Error(path + ": " + err);
    std::string why;
    if (!cam.IsValid(&why)) return Status::Error(path + ": " + FieldName(why, d_name));
    *out = cam;
    return Status::Ok();
  } catch (const cv::Exception& e) {
    return Status::Error(path + ": unreadable calibration field (" + e.msg + ")");
  }
}

Status SaveCameraModel(const std::string& path, const CameraModel& cam) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) return Status::Error(path + ": cannot write calibration file");
    fs << "image_width" << cam.K.width << "image_height" << cam.K.height;
    cv::Mat K = (cv::Mat_<double>(3, 3) << cam.K.fx, 0, cam.K.cx, 0, cam.K.fy, cam.K.cy, 0, 0, 1);
    fs << "camera_matrix" << K;
    fs << "distortion_model" << DistortionModelName(cam.model);
    const int n = DistortionCoefficientCount(cam.model);
    cv::Mat D(1, n, CV_64F);
    for (int i = 0; i < n; ++i) D.at<double>(0, i) = cam.coeffs[i];
    if (n > 0) fs << "distortion_coefficients" << D;
    fs.release();
  } catch (const cv::Exception& e) {
    return Status::Error(path + ": cannot write calibration file (" + e.msg + ")");
  }
  return Status::Ok();
}

std::string CameraInfoYaml(const CameraModel& cam, const std::string& camera_name) {
  std::ostringstream o;
  const auto& K = cam.K;
  o << "image_width: " << K.width << "\nimage_height: " << K.height
    << "\ncamera_name: " << camera_name << "\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: ["
    << Num(K.fx) << ", 0, " << Num(K.cx) << ", 0, " << Num(K.fy) << ", " << Num(K.cy)
    << ", 0, 0, 1]\n";
  const int n = DistortionCoefficientCount(cam.model);
  o << "distortion_model: "
    << (cam.model == DistortionModel::kNone ? "plumb_bob" : DistortionModelName(cam.model))
    << "\ndistortion_coefficients:\n  rows: 1\n  cols: " << (n == 0 ? 5 : n) << "\n  data: [";
  for (int i = 0; i < (n == 0 ? 5 : n); ++i) o << (i ? ", " : "") << Num(n ? cam.coeffs[i] : 0.0);
  o << "]\nrectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
    << "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [" << Num(K.fx) << ", 0, " << Num(K.cx)
    << ", 0, 0, " << Num(K.fy) << ", " << Num(K.cy) << ", 0, 0, 0, 1, 0]\n";
  return o.str();
}

}  // namespace deck
