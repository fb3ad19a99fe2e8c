find_package(benchmark REQUIRED)

add_executable(wisp_bench bench_step.cpp)
target_link_libraries(wisp_bench PRIVATE wisp wisp_warnings benchmark::benchmark benchmark::benchmark_main)

# Runs the default scene in both neighbour modes and prints how far apart
# they end up and how long each took (docs/validation.md).
add_executable(wisp_compare_modes compare_modes.cpp)
target_link_libraries(wisp_compare_modes PRIVATE wisp wisp_source_tree wisp_warnings fmt::fmt)
