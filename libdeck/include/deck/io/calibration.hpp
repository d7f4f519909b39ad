/// \file
/// \brief Camera calibration files: OpenCV YAML/XML (`cv::FileStorage`, as the OpenCV
/// calibration samples write them) and ROS `camera_info` YAML (camera_calibration_parsers),
/// plus the fields of a `sensor_msgs/CameraInfo` message.
///
/// Accepted layouts (the format is recognised from the keys, not the extension):
/// - OpenCV: `camera_matrix` (3x3 `!!opencv-matrix`), `distortion_coefficients` (4, 5 or 8
///   values: plumb_bob for 4/5, rational polynomial for 8; 12 or 14 only when the thin-prism
///   and tilt terms are zero), `image_width`, `image_height`; the fisheye model when
///   `fisheye_model` is non-zero or `distortion_model` is "fisheye"/"equidistant" (4 values).
///   Spellings `cameraMatrix`/`K`, `dist_coeffs`/`distCoeffs`/`D` and `image_size` are read too.
/// - ROS: `image_width`, `image_height`, `camera_matrix: {rows: 3, cols: 3, data: [...]}`,
///   `distortion_model` (plumb_bob, rational_polynomial, equidistant) and
///   `distortion_coefficients: {rows, cols, data}`; `rectification_matrix` and
///   `projection_matrix` are for stereo rectification and are ignored (a monocular camera
///   uses K and D).
///
/// Every error names the file and the field: "cam.yaml: camera_matrix must be 3x3 (got 2x3)".
///
/// \code
///   deck::CameraModel cam;
///   deck::Status s = deck::LoadCameraModel("calib.yaml", &cam);
///   if (!s.ok()) std::cerr << s.message() << "\n";
/// \endcode
#pragma once

#include <string>
#include <vector>

#include "deck/core/camera_model.hpp"
#include "deck/core/status.hpp"

namespace deck {

/// Reads a calibration file (either layout above) into *out and validates it
/// (`CameraModel::IsValid`).
Status LoadCameraModel(const std::string& path, CameraModel* out);

/// Builds a camera from the fields of a ROS `sensor_msgs/CameraInfo` message (ROS 1 names
/// `K`, `D` or ROS 2 names `k`, `d` hold the same values): row-major 3x3 `K`, coefficients `D`
/// in the order of `distortion_model`. `what` names the source in errors (e.g. the bag and
/// topic). An empty model name with an empty D means no distortion.
Status CameraModelFromCameraInfo(int width, int height, const std::string& distortion_model,
                                 const std::vector<double>& K, const std::vector<double>& D,
                                 const std::string& what, CameraModel* out);

/// Writes the camera as an OpenCV YAML file readable by LoadCameraModel (and by
/// `cv::FileStorage`).
Status SaveCameraModel(const std::string& path, const CameraModel& cam);

/// The camera as a ROS camera_info YAML text (camera_calibration_parsers layout).
std::string CameraInfoYaml(const CameraModel& cam, const std::string& camera_name = "camera");

}  // namespace deck
