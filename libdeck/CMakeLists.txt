# The library, one target per stage group. Each section is owned by one module; keep the
# sections apart so that modules can grow independently.

# --- core: typed geometry, image views, status (no heavy dependencies) ---------------------
# The control frames (deck/servo/frames.hpp) are plain geometry shared by the servo, the
# estimator and the guidance; they live here so that the ViSP-free modules need not link ViSP.
deck_add_library(core
  SOURCES
    src/core/camera_model.cpp
    src/core/ellipse.cpp
    src/core/homography.cpp
    src/core/status.cpp
    src/core/undistort_map.cpp
    src/servo/frames.cpp
  PRIVATE_DEPS Eigen3::Eigen
)

# --- detector: edges -> arcs -> ellipses -> verified deck ----------------------------------
# Hand-written stages (no OpenCV at run time): Eigen for the 3x3 eigenproblem of the fit.
deck_add_library(detector
  SOURCES
    src/edges/edge_extractor.cpp
    src/arcs/arc_extractor.cpp
    src/arcs/arc_grouper.cpp
    src/ellipses/ellipse_fit.cpp
    src/ellipses/ellipse_detector.cpp
    src/verify/deck_pattern.cpp
    src/internal/ring_refine.cpp
    src/internal/pattern_fit.cpp
    src/internal/edge_refit.cpp
    src/internal/image_reduce.cpp
    src/detector/detector.cpp
    src/detector/lens.cpp
  PUBLIC_DEPS deck::core
  PRIVATE_DEPS Eigen3::Eigen
)

# --- io + eval: dataset readers, image/video loading, matching rule, metrics ---------------
# JPEG through libjpeg(-turbo) with deck's error manager (decoder warnings named and counted),
# video through FFmpeg directly (see libdeck/src/io/video_reader.cpp for why not cv::VideoCapture).
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DECK_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
deck_add_library(io
  SOURCES
    src/io/calibration.cpp
    src/io/dataset.cpp
    src/io/image_io.cpp
    src/io/jpeg_decoder.cpp
    src/io/video_reader.cpp
    src/io/natural_sort.cpp
    src/io/resize.cpp
    src/io/results.cpp
    src/eval/matching.cpp
    src/eval/metrics.cpp
  PUBLIC_DEPS deck::core opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs JPEG::JPEG PkgConfig::DECK_FFMPEG
)
set_property(GLOBAL APPEND PROPERTY DECK_EXTRA_FIND_DEPENDENCIES
  "find_dependency(JPEG)\nfind_dependency(PkgConfig)\npkg_check_modules(DECK_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)")

# --- pose: the deck in metres (circle pose from the ring's ellipse, ambiguity, covariance) ---
deck_add_library(pose
  SOURCES
    src/pose/deck_pose.cpp
  PUBLIC_DEPS deck::core
  PRIVATE_DEPS Eigen3::Eigen
)

# --- synth: deck pattern rendering and synthesized annotated sequences ----------------------
# (section owned by the synth module)
deck_add_library(synth
  SOURCES
    src/synth/deck_pattern_render.cpp
    src/synth/synthesizer.cpp
  PUBLIC_DEPS deck::core opencv_core Eigen3::Eigen
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs
)

# --- track: temporal tracking (owned by the tracker module) ---------------------------------
# Kalman filter from OpenCV's video module; AprilTag for the optional close-range fiducial.
find_package(apriltag REQUIRED)
deck_add_library(track
  SOURCES
    src/track/ellipse_filter.cpp
    src/track/deck_tracker.cpp
    src/track/ring_probe.cpp
    src/track/close_range.cpp
    src/track/apriltag_fiducial.cpp
    src/track/square_outline.cpp
    src/track/fusion_center.cpp
  PUBLIC_DEPS deck::detector deck::refine deck::core
  PRIVATE_DEPS opencv_video opencv_core apriltag::apriltag
)
set_property(GLOBAL APPEND PROPERTY DECK_EXTRA_FIND_DEPENDENCIES "find_dependency(apriltag)")

# --- refine: Ceres geometric refinement (owned by the refine module) ------------------------
find_package(Ceres REQUIRED)
deck_add_library(refine
  SOURCES
    src/refine/ellipse_refiner.cpp
  PUBLIC_DEPS deck::core
  PRIVATE_DEPS Ceres::ceres
)
set_property(GLOBAL APPEND PROPERTY DECK_EXTRA_FIND_DEPENDENCIES "find_dependency(Ceres)")

# --- servo + mission: IBVS, gimbal law, lasers, state machine (owned by the control module) -
# deck::servo links ViSP (GPL-2.0-or-later); ViSP types stay out of its public headers.
find_package(VISP REQUIRED)
deck_add_library(servo
  SOURCES
    src/servo/ibvs.cpp
    src/servo/gimbal.cpp
  PUBLIC_DEPS deck::core
  PRIVATE_DEPS visp_vs visp_visual_features visp_core Eigen3::Eigen
)
target_include_directories(deck_servo SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
set_property(GLOBAL APPEND PROPERTY DECK_EXTRA_FIND_DEPENDENCIES "find_dependency(VISP)")
# deck::mission: passing-vehicle sensing and the landing state machine (no ViSP).
deck_add_library(mission
  SOURCES
    src/mission/lasers.cpp
    src/mission/mission.cpp
  PUBLIC_DEPS deck::core
)

# --- estimate: deck motion estimator (owned by the control module) --------------------------
# The ring in a virtual level camera and a fixed-size Kalman filter; Eigen in the public API,
# no ViSP (usable without the GPL servo).
deck_add_library(estimate
  SOURCES
    src/estimate/level_view.cpp
    src/estimate/deck_estimator.cpp
  PUBLIC_DEPS deck::core Eigen3::Eigen
)

# --- guidance: rendezvous and landing on the deck estimate (owned by the control module) -----
# The gimbal-independent level-feature servo, the rendezvous/descent guidance and the
# estimator-driven mission ("ours"), apart from the paper's deck::mission; no ViSP.
deck_add_library(guidance
  SOURCES
    src/guidance/level_servo.cpp
    src/guidance/rendezvous.cpp
    src/guidance/landing_mission.cpp
  PUBLIC_DEPS deck::estimate deck::core Eigen3::Eigen
)

# --- sim: closed-loop truck pass (owned by the sim module) ----------------------------------
find_package(Threads REQUIRED)
# Renders the scene with OpenCV (deck via deck::synth) and runs tracker -> servo -> mission.
deck_add_library(sim
  SOURCES
    src/sim/world.cpp
    src/sim/vehicles.cpp
    src/sim/sensors.cpp
    src/sim/pipeline.cpp
    src/sim/ours_pipeline.cpp
    src/sim/scene_renderer.cpp
    src/sim/truck_pass.cpp
    src/sim/monte_carlo.cpp
  PUBLIC_DEPS deck::track deck::servo deck::mission deck::estimate deck::guidance deck::synth
    deck::core opencv_core Eigen3::Eigen
  PRIVATE_DEPS deck::detector opencv_imgproc opencv_imgcodecs Threads::Threads
)

# --- flight: the MAVLink companion core and the autopilot emulator (owned by the flight module)
# MAVLink packing is mavgen's C, generated at build time (cmake/DeckMavlink.cmake); the generated
# headers are private to these targets. deck::flight runs the paper controller (deck::sim's
# PaperPipeline); deck::autopilot_emulator flies a deck::sim::VehicleModel.
if(DECK_WITH_MAVLINK)
  deck_add_library(flight
    SOURCES
      src/flight/timesync.cpp
      src/flight/paper_controller.cpp
      src/flight/ours_controller.cpp
      src/flight/target_geometry.cpp
      src/flight/companion.cpp
      src/flight/transport.cpp
    PUBLIC_DEPS deck::sim deck::track deck::servo deck::mission deck::core
  )
  deck_mavlink_generate(deck_flight)
  deck_add_library(autopilot_emulator
    SOURCES
      src/sim/autopilot_emulator.cpp
    PUBLIC_DEPS deck::flight Eigen3::Eigen
  )
  deck_mavlink_generate(deck_autopilot_emulator)
  # The truck pass flown through MAVLink in lockstep (deckbench sim --mavlink).
  deck_add_library(sim_mavlink
    SOURCES
      src/sim/mavlink_loop.cpp
      src/sim/remote_companion.cpp
    PUBLIC_DEPS deck::sim
    PRIVATE_DEPS deck::flight deck::autopilot_emulator
  )
endif()
