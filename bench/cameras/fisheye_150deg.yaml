# Equidistant fisheye with a 150 degree horizontal field of view for the distortion bench
# (issue 16), in ROS camera_info layout (camera_calibration_parsers). theta_d = theta (1 +
# 0.03 theta^2 - 0.005 theta^4); the frame's left and right edges (319.5 px from the centre)
# are 75.0 deg off axis with f = 235.43 px.
image_width: 640
image_height: 360
camera_name: fisheye_150deg
camera_matrix:
  rows: 3
  cols: 3
  data: [235.43, 0, 319.5, 0, 235.43, 179.5, 0, 0, 1]
distortion_model: equidistant
distortion_coefficients:
  rows: 1
  cols: 4
  data: [0.03, -0.005, 0, 0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [235.43, 0, 319.5, 0, 0, 235.43, 179.5, 0, 0, 0, 1, 0]
