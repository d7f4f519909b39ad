find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(deckbench
  deckbench/main.cpp
  deckbench/common.cpp
  deckbench/cmd_eval.cpp
  deckbench/cmd_run.cpp
  deckbench/cmd_synth.cpp
  deckbench/pose_eval.cpp
  deckbench/cmd_sim.cpp
)
# deckbench eval --resize (frames and truth at another size)
target_sources(deckbench PRIVATE deckbench/resize.cpp)
target_link_libraries(deckbench PRIVATE deck::detector deck::io deck::synth deck::pose CLI11::CLI11
                      nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs
                      opencv_videoio Threads::Threads)
# --track in deckbench eval (tracker module)
target_link_libraries(deckbench PRIVATE deck::track)
# deckbench eval --track --overlays: track pictures and timelines
target_sources(deckbench PRIVATE deckbench/track_pictures.cpp)
# deckbench sim (sim module)
target_link_libraries(deckbench PRIVATE deck::sim)
target_compile_definitions(deckbench PRIVATE DECK_VERSION="${PROJECT_VERSION}")
deck_set_warnings(deckbench)
find_package(Threads REQUIRED)
# deckbench sim --mavlink (flight module: the companion and the autopilot emulator in lockstep)
if(TARGET deck_sim_mavlink)
  target_link_libraries(deckbench PRIVATE deck::sim_mavlink)
  target_compile_definitions(deckbench PRIVATE DECK_HAVE_MAVLINK=1)
endif()
if(DECK_INSTALL)
  install(TARGETS deckbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# deck_companion (the program for the companion computer) and deck_autopilot_sim (the vehicle
# side as a process), flight module.
if(TARGET deck_flight)
  add_executable(deck_companion deck_companion/main.cpp)
  target_link_libraries(deck_companion PRIVATE deck::flight deck::io CLI11::CLI11
                        nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_videoio)
  deck_set_warnings(deck_companion)
  add_executable(deck_autopilot_sim deck_autopilot_sim/main.cpp)
  target_link_libraries(deck_autopilot_sim PRIVATE deck::autopilot_emulator deck::synth deck::servo
                        CLI11::CLI11 nlohmann_json::nlohmann_json opencv_core)
  deck_set_warnings(deck_autopilot_sim)
  if(DECK_INSTALL)
    install(TARGETS deck_companion deck_autopilot_sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()
