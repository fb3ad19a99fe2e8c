add_library(wisp
  colliders/collider.cpp
  colliders/geometry.cpp
  colliders/motion.cpp
  colliders/outline.cpp
  colliders/mesh_sdf.cpp
  colliders/quat.cpp
  colliders/solid.cpp
  io/atomic_file.cpp
  io/checkpoint.cpp
  io/folder_lock.cpp
  io/frames.cpp
  io/input_file.cpp
  io/mesh_file.cpp
  io/mesh_obj.cpp
  io/mesh_stl.cpp
  io/ply.cpp
  io/stats.cpp
  physics/turbulence.cpp
  render/volume.cpp
  run/bench.cpp
  run/bench_plume.cpp
  run/bench_search.cpp
  run/estimate.cpp
  run/resume_check.cpp
  run/run_folder.cpp
  run/runner.cpp
  scene/json_parse.cpp
  run/threads.cpp
  scene/json_reader.cpp
  scene/load.cpp
  scene/load_colliders.cpp
  scene/load_pictures.cpp
  scene/presets.cpp
  scene/resolve.cpp
  sim/cell_average.cpp
  sim/collide.cpp
  sim/collider_cells.cpp
  sim/boundary.cpp
  sim/deposits.cpp
  sim/density.cpp
  sim/emit.cpp
  sim/emitter_shapes.cpp
  sim/entrain.cpp
  sim/exchange.cpp
  sim/forces.cpp
  sim/grid.cpp
  sim/neighbour_gather.cpp
  sim/pressure_solve.cpp
  sim/grid_stage.cpp
  sim/integrate.cpp
  sim/mixture.cpp
  sim/particles.cpp
  sim/retire.cpp
  sim/state.cpp
  sim/timestep.cpp
  sim/world.cpp
)
target_include_directories(wisp
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wisp
  PUBLIC OpenMP::OpenMP_CXX
  PRIVATE wisp_warnings nlohmann_json::nlohmann_json fmt::fmt PNG::PNG)
target_compile_definitions(wisp PUBLIC WISP_VERSION="${PROJECT_VERSION}")
# The offline renderer (render/) and the exporters (io/vtk.cpp, io/vdb.cpp).
add_subdirectory(render)
add_subdirectory(export)

# Internal headers for white-box tests (kernel, grid, presets).
add_library(wisp_internal INTERFACE)
target_include_directories(wisp_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wisp_internal INTERFACE wisp nlohmann_json::nlohmann_json fmt::fmt)

if(WISP_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
