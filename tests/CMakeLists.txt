find_package(GTest REQUIRED)
include(GoogleTest)

# One setting for the real data: DECK_DATASET_DIR (environment at test time, or this cache
# variable at configure time). Default: ../shared/datasets/mbzirc next to the repo root.
if(DEFINED ENV{DECK_DATASET_DIR})
  set(_deck_dataset_default "$ENV{DECK_DATASET_DIR}")
else()
  get_filename_component(_deck_dataset_default "${PROJECT_SOURCE_DIR}/../shared/datasets/mbzirc"
                         ABSOLUTE)
endif()
set(DECK_DATASET_DIR "${_deck_dataset_default}" CACHE PATH "MBZIRC annotated frames")

add_library(deck_test_support STATIC support/test_support.cpp)
# The analytic truck pass (exact ring projection, quadrotor-like tilt, pitch-only gimbal) for the
# estimator and guidance tests.
add_library(deck_analytic_pass STATIC support/analytic_pass.cpp)
target_include_directories(deck_analytic_pass PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(deck_analytic_pass PUBLIC deck::estimate deck::servo Eigen3::Eigen)
deck_set_warnings(deck_analytic_pass)
target_include_directories(deck_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(deck_test_support PUBLIC GTest::gtest)
target_compile_definitions(deck_test_support PRIVATE
  DECK_DEFAULT_DATASET_DIR="${DECK_DATASET_DIR}"
  DECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# --- foundation ----------------------------------------------------------------------------
deck_test(ellipse LIBS deck::core)
deck_test(homography LIBS deck::core)
deck_test(camera_model LIBS deck::core opencv_calib3d)
deck_test(calibration LIBS deck::io)
deck_test(deck_pose LIBS deck::pose deck::synth deck::detector Eigen3::Eigen)
deck_test(natural_sort LIBS deck::io)
deck_test(dataset LIBS deck::io)
deck_test(image_io LIBS deck::io deck::synth opencv_imgcodecs opencv_imgproc opencv_videoio LABELS data)
target_include_directories(image_io_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/robustness)
deck_test(results LIBS deck::io)
deck_test(matching LIBS deck::io)
deck_test(metrics LIBS deck::io)
deck_test(annotation_convention LIBS deck::io opencv_imgproc LABELS data)

# --- detector (owned by the detector module) -----------------------------------------------
deck_test(ellipse_fit LIBS deck::detector)
deck_test(edge_extractor LIBS deck::detector opencv_imgproc)
deck_test(arc_extractor LIBS deck::detector opencv_imgproc)
deck_test(arc_grouper LIBS deck::detector)
deck_test(ellipse_detector LIBS deck::detector opencv_imgproc)
deck_test(deck_pattern LIBS deck::detector opencv_imgproc)
deck_test(detector LIBS deck::detector opencv_imgproc)
deck_test(detector_data LIBS deck::detector opencv_imgcodecs LABELS data)
# Accuracy floor on synthesized border-cut frames (exact truth; about 3 s).
deck_test(detector_border_cut LIBS deck::detector deck::io deck::synth)
# The planar pattern fit alone, started from the truth (synthesized frames; under a second).
deck_test(pattern_fit LIBS deck::detector deck::synth)
target_include_directories(pattern_fit_test PRIVATE ${PROJECT_SOURCE_DIR}/libdeck/src)
# The detector at x0.5 .. x3 (synthesized frames resized; reaches the internal box reduction).
deck_test(detector_resolution LIBS deck::detector deck::io deck::synth)
target_include_directories(detector_resolution_test PRIVATE ${PROJECT_SOURCE_DIR}/libdeck/src)
# Detection through a lens (issue 16): synthesized barrel and fisheye frames, exact truth.
deck_test(detector_lens LIBS deck::detector deck::track deck::io deck::synth)

# --- synth ---------------------------------------------------------------------------------
deck_test(deck_pattern_render LIBS deck::synth)
deck_test(synthesizer LIBS deck::synth deck::io opencv_imgproc)

# --- track / refine -----------------------------------------------------------------------
deck_test(ellipse_filter LIBS deck::track)
deck_test(deck_tracker LIBS deck::track deck::io deck::synth opencv_imgcodecs opencv_imgproc LABELS data)
deck_test(close_range LIBS deck::track deck::synth apriltag::apriltag opencv_imgproc)
# Fusion of the close-range centres: the (uninstalled) helper in libdeck/src/track.
deck_test(fusion_center LIBS deck::track)
target_include_directories(fusion_center_test PRIVATE ${PROJECT_SOURCE_DIR}/libdeck/src)
deck_test(ellipse_refiner LIBS deck::refine deck::synth Ceres::ceres)
# The Jacobian test reaches the (uninstalled) cost function in libdeck/src/refine.
target_include_directories(ellipse_refiner_test PRIVATE ${PROJECT_SOURCE_DIR}/libdeck/src)

# --- servo / mission -----------------------------------------------------------------------
deck_test(frames LIBS deck::servo Eigen3::Eigen)
deck_test(ibvs LIBS deck::servo Eigen3::Eigen visp_vs visp_visual_features visp_core)
target_include_directories(ibvs_test SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})  # ViSP as a reference
deck_test(gimbal LIBS deck::servo)
deck_test(lasers LIBS deck::mission)
deck_test(deck_estimator LIBS deck::estimate deck_analytic_pass)
deck_test(guidance LIBS deck::guidance deck::estimate)
deck_test(landing_closed_loop LIBS deck::guidance deck::estimate deck_analytic_pass)
deck_test(servo_compare LIBS deck::guidance deck::estimate deck::servo deck::mission deck_analytic_pass)
deck_test(mission LIBS deck::mission)

# --- robustness: bad-input catalogue, control safety, determinism, zero allocation ---------
# (owned by the robustness work; see docs/robustness.md)
deck_test(robustness_inputs LIBS deck::detector deck::io deck::synth opencv_imgcodecs
          opencv_videoio)
deck_test(robustness_control LIBS deck::servo deck::mission)
deck_test(robustness_determinism LIBS deck::detector deck::track deck::io deck::synth)
deck_test(robustness_memory LIBS deck::detector deck::track deck::io deck::synth)
# The alloc tests replace global operator new (and malloc outside ASan) in their executable;
# exported symbols make the allocation stacks they print readable.
deck_test(alloc_detector LIBS deck::detector deck::io deck::synth)
deck_test(alloc_tracker LIBS deck::track deck::io deck::synth)
deck_test(alloc_servo LIBS deck::servo)
deck_test(alloc_control LIBS deck::guidance deck::estimate deck_analytic_pass)
deck_test(alloc_ours_pipeline LIBS deck::sim LABELS sim)
foreach(_t robustness_inputs robustness_determinism robustness_memory alloc_detector
           alloc_tracker alloc_servo alloc_control alloc_ours_pipeline)
  target_include_directories(${_t}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/robustness)
endforeach()
set_target_properties(alloc_detector_test alloc_tracker_test alloc_servo_test alloc_control_test
                      alloc_ours_pipeline_test PROPERTIES ENABLE_EXPORTS ON)
if(TARGET deckbench)
  add_test(NAME robustness_deckbench
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/robustness/deckbench_robustness.sh
                   $<TARGET_FILE:deckbench> ${CMAKE_CURRENT_BINARY_DIR}/e2e/robustness)
  set_tests_properties(robustness_deckbench PROPERTIES LABELS "e2e;robustness")
endif()

# --- sim (owned by the sim module) ---------------------------------------------------------
# Closed-loop regression on three fixed seeds (about 15 s on two busy cores).
deck_test(truck_pass LIBS deck::sim LABELS sim)
# Ours (issue 15) lands softly at 30 km/h on three development seeds (about 15 s).
deck_test(ours_pipeline LIBS deck::sim LABELS sim)
deck_test(vehicles LIBS deck::sim LABELS sim)
deck_test(world LIBS deck::sim LABELS sim)
deck_test(sensors LIBS deck::sim LABELS sim)
# The lens (issue 16): barrel k1 = -0.3 at 15 km/h on two seeds, with and without the
# calibration (about 15 s).
deck_test(sim_lens LIBS deck::sim LABELS sim)

# --- end-to-end: deckbench and the installed package ---------------------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/e2e.cmake)

# --- flight: the MAVLink companion and the autopilot emulator (owned by the flight module) ---
if(TARGET deck_flight)
  deck_test(companion LIBS deck::flight deck::autopilot_emulator)
  deck_test(autopilot_emulator LIBS deck::autopilot_emulator)
  deck_mavlink_generate(autopilot_emulator_test)
  target_include_directories(autopilot_emulator_test PRIVATE ${PROJECT_SOURCE_DIR}/libdeck/src)
  # The truck pass through MAVLink in lockstep, and PaperController == PaperPipeline (~10 s).
  deck_test(mavlink_loop LIBS deck::sim_mavlink deck::flight LABELS sim)
  # deckbench sim --compare-mavlink on a few seeds: the same seeds in-process and through
  # MAVLink must agree (the full 100-seed figures are in docs/flight-stack.md).
  if(TARGET deckbench)
    add_test(NAME deckbench_sim_mavlink
             COMMAND $<TARGET_FILE:deckbench> sim --compare-mavlink --runs 3 --seed 1 --jobs 2
                     --max-landed-diff-pts 0 --max-error-median-diff-m 0.1
                     --json ${CMAKE_CURRENT_BINARY_DIR}/sim_mavlink.json)
    set_tests_properties(deckbench_sim_mavlink PROPERTIES LABELS "e2e;sim")
    # The companion as its own process on loopback UDP (--mavlink-udp), two seeds: the same
    # runs as in-process, and a dying, stalling or missing companion gives a clear error.
    add_test(NAME deckbench_sim_mavlink_udp
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/sim_mavlink_udp.sh $<TARGET_FILE:deckbench>
                     $<TARGET_FILE:deck_companion> ${CMAKE_CURRENT_BINARY_DIR}/e2e/mavlink_udp)
    set_tests_properties(deckbench_sim_mavlink_udp PROPERTIES LABELS "e2e;sim" TIMEOUT 900)
    # Our controller through MAVLink (--controller ours), two seeds: direct, in-process MAVLink
    # and the companion process agree (the 100-seed figures are in docs/flight-stack.md).
    add_test(NAME deckbench_sim_mavlink_ours
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/sim_mavlink_ours.sh $<TARGET_FILE:deckbench>
                     $<TARGET_FILE:deck_companion> ${CMAKE_CURRENT_BINARY_DIR}/e2e/mavlink_ours)
    set_tests_properties(deckbench_sim_mavlink_ours PROPERTIES LABELS "e2e;sim" TIMEOUT 900)
  endif()
endif()
