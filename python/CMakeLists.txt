# The private extension module deck._deck (built only through scikit-build-core).
# pybind11 comes from the build environment (pip's pybind11 package) or the system.
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_deck MODULE
  src/module.cpp
  src/bind_core.cpp
  src/bind_detector.cpp
  src/bind_io.cpp
  src/bind_eval.cpp
  src/bind_refine.cpp
  src/bind_track.cpp
  src/bind_servo.cpp
  src/bind_mission.cpp
  src/bind_estimate.cpp
  src/bind_guidance.cpp
  src/bind_synth.cpp
  src/bind_sim.cpp
)
target_link_libraries(_deck PRIVATE deck::core deck::detector deck::io deck::refine deck::track deck::servo
                                    deck::mission deck::estimate deck::guidance deck::synth deck::sim opencv_core opencv_imgproc)
target_compile_definitions(_deck PRIVATE DECK_VERSION_STRING="${PROJECT_VERSION}")
deck_set_warnings(_deck)
install(TARGETS _deck LIBRARY DESTINATION .)
