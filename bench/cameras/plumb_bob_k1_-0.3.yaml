%YAML:1.0
---
# Strong barrel distortion for the distortion bench (issue 16): plumb_bob with k1 = -0.3 alone.
# f = 560 px keeps the model one-to-one out to the corners of 640x360 (k1 = -0.3 folds back at
# r_d = 0.70 in normalised units; the corner is at 0.66), where it moves a point by ~90 px.
image_width: 640
image_height: 360
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 560., 0., 319.5, 0., 560., 179.5, 0., 0., 1. ]
distortion_model: plumb_bob
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.3, 0., 0., 0., 0. ]
