add_executable(wisp_cli
  wisp/main.cpp
  wisp/bench_report.cpp
  wisp/cmd_bench.cpp
  wisp/cmd_presets.cpp
  wisp/cmd_run.cpp
  wisp/cmd_validate.cpp
  wisp/progress.cpp
)
set_target_properties(wisp_cli PROPERTIES OUTPUT_NAME wisp RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(wisp_cli PRIVATE wisp wisp_warnings CLI11::CLI11 fmt::fmt)
