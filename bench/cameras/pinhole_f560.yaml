%YAML:1.0
---
# The intrinsics of plumb_bob_k1_-0.3.yaml without its distortion: the pinhole reference for
# the simulator's lens runs (docs/sim.md, "Lens").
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
   data: [ 0., 0., 0., 0., 0. ]
