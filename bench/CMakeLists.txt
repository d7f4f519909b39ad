# Google Benchmark suite: BM_<Stage>_<Variant>. Results recorded under bench/results/.
find_package(benchmark REQUIRED)

# --- refine (owned by the refine module) ---------------------------------------------------
add_executable(bench_refine bench_refine.cpp)
target_link_libraries(bench_refine PRIVATE deck::refine benchmark::benchmark)
deck_set_warnings(bench_refine)

# --- detector (owned by the detector module) -----------------------------------------------
# Real frames from DECK_DATASET_DIR (environment at run time, else this default).
get_filename_component(_deck_bench_data "${PROJECT_SOURCE_DIR}/../shared/datasets/mbzirc" ABSOLUTE)
add_executable(bench_detector bench_detector.cpp)
target_link_libraries(bench_detector PRIVATE deck::detector deck::io benchmark::benchmark
                      opencv_core opencv_imgcodecs)
target_compile_definitions(bench_detector PRIVATE DECK_BENCH_DATASET_DIR="${_deck_bench_data}")
deck_set_warnings(bench_detector)
# Accuracy (not time) on synthesized border-cut frames, per visible fraction of the ring.
add_executable(bench_border_cut border_cut_accuracy.cpp)
target_link_libraries(bench_border_cut PRIVATE deck::detector deck::io deck::synth opencv_core
                      opencv_imgcodecs opencv_imgproc)
deck_set_warnings(bench_border_cut)
# Accuracy on synthesized frames against the fraction of the ring hidden, per occluder kind.
add_executable(bench_occlusion occlusion_accuracy.cpp)
target_link_libraries(bench_occlusion PRIVATE deck::detector deck::io deck::synth opencv_imgproc)
deck_set_warnings(bench_occlusion)

# --- track (owned by the tracker module) ---------------------------------------------------
get_filename_component(_deck_bench_track_data "${PROJECT_SOURCE_DIR}/../shared/datasets/mbzirc"
                       ABSOLUTE)
add_executable(bench_track bench_track.cpp)
target_link_libraries(bench_track PRIVATE deck::track deck::io deck::synth benchmark::benchmark
                      opencv_core opencv_imgcodecs)
target_compile_definitions(bench_track PRIVATE DECK_BENCH_DATASET_DIR="${_deck_bench_track_data}")
deck_set_warnings(bench_track)

# --- lens (issue 16): detection through a distortion, edge points vs a remapped image -------
add_executable(bench_lens bench_lens.cpp)
target_link_libraries(bench_lens PRIVATE deck::detector deck::io deck::synth benchmark::benchmark
                      opencv_core opencv_imgproc)
target_include_directories(bench_lens PRIVATE ${PROJECT_SOURCE_DIR}/libdeck/src)
target_compile_definitions(bench_lens PRIVATE DECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
deck_set_warnings(bench_lens)

# --- io: decoding (libjpeg with deck's error manager vs cv::imdecode) ----------------------
get_filename_component(_deck_bench_io_data "${PROJECT_SOURCE_DIR}/../shared/datasets/mbzirc"
                       ABSOLUTE)
add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE deck::io benchmark::benchmark opencv_core opencv_imgcodecs
                      opencv_imgproc)
target_compile_definitions(bench_io PRIVATE DECK_BENCH_DATASET_DIR="${_deck_bench_io_data}")
deck_set_warnings(bench_io)

# --- control (owned by the control module): servo, estimator, guidance per-frame cost ------
add_executable(bench_control bench_control.cpp)
target_link_libraries(bench_control PRIVATE deck::servo deck::estimate deck::guidance
                      benchmark::benchmark visp_vs
                      visp_visual_features visp_core)
target_include_directories(bench_control SYSTEM PRIVATE ${VISP_INCLUDE_DIRS})
deck_set_warnings(bench_control)
