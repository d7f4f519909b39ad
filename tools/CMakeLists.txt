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
if(DECK_INSTALL)
  install(TARGETS deckbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
