# The source tree's path, for the programs and tests that read its scenes
# (source_tree/source_tree.h says why it is a generated file).
configure_file(source_tree/source_tree.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/source_tree.cpp @ONLY)
add_library(wisp_source_tree STATIC ${CMAKE_CURRENT_BINARY_DIR}/source_tree.cpp)
target_include_directories(wisp_source_tree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/source_tree)

add_executable(wisp_cli
  wisp/main.cpp
  wisp/bench_report.cpp
  wisp/cmd_bench.cpp
  wisp/cmd_export.cpp
  wisp/cmd_render.cpp
  wisp/cmd_view.cpp
  wisp/frame_range.cpp
  wisp/cmd_presets.cpp
  wisp/cmd_run.cpp
  wisp/cmd_validate.cpp
  wisp/progress.cpp
)
set_target_properties(wisp_cli PROPERTIES OUTPUT_NAME wisp RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(wisp_cli PRIVATE wisp wisp_warnings CLI11::CLI11 fmt::fmt)

add_executable(wisp_validation_cli validation/main.cpp)
set_target_properties(wisp_validation_cli PROPERTIES OUTPUT_NAME wisp-validation RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(wisp_validation_cli PRIVATE wisp_source_tree wisp_validation wisp_warnings CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)

# mpirun -np N wisp run, when Open MPI is found.
if(TARGET wisp_mpi)
  target_link_libraries(wisp_cli PRIVATE wisp_mpi)
endif()

# wisp view, when the viewer is built (without it the command says so).
if(TARGET wisp_viewer)
  target_link_libraries(wisp_cli PRIVATE wisp_viewer)
  target_compile_definitions(wisp_cli PRIVATE WISP_HAS_VIEWER=1)
endif()

# The scene schema and the key tables of docs/scene-format.md, from the
# parameter tables (src/scene/params_*.cpp): `schema` writes them into the
# build folder (generated/), `update-schema` over the committed copies.
add_executable(wisp_schema schema/main.cpp)
set_target_properties(wisp_schema PROPERTIES OUTPUT_NAME wisp-schema RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(wisp_schema PRIVATE wisp wisp_warnings)
add_custom_target(schema
  COMMAND wisp_schema ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated
  COMMENT "Writing generated/schema/scene.schema.json and generated/docs/scene-format.md")
add_custom_target(update-schema
  COMMAND wisp_schema ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}
  COMMENT "Updating schema/scene.schema.json and the key tables of docs/scene-format.md")
