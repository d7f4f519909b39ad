# Google Benchmark suite: BM_<Stage>_<Variant>. Results recorded under bench/results/.
find_package(benchmark REQUIRED)

# --- refine (owned by the refine module) ---------------------------------------------------
add_executable(bench_refine bench_refine.cpp)
target_link_libraries(bench_refine PRIVATE deck::refine benchmark::benchmark)
deck_set_warnings(bench_refine)
