# Google Benchmark suite: BM_<Stage>_<Variant>. Results recorded under bench/results/.
find_package(benchmark REQUIRED)
