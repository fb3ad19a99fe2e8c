# Two layers, each a library that may use only what is below it:
#   wisp_engine  core, physics, colliders, sim: the simulation. It knows no
#                file format (no JSON, PNG or VDB): meshes reach it read.
#   wisp         scene, io, run, render, export: scene files, outputs, runs.
# The viewer (viewer/) and the programs (apps/) sit above them
# (docs/architecture.md, "Library layers"); tests/layers.cmake checks that no
# file includes a header from a layer above its own.
add_library(wisp_engine
  colliders/collider.cpp
  colliders/compiled_scene.cpp
  colliders/geometry.cpp
  colliders/mesh_sdf.cpp
  colliders/motion.cpp
  colliders/outline.cpp
  colliders/quat.cpp
  colliders/solid.cpp
  physics/lattice_walls.cpp
  physics/turbulence.cpp
  sim/air.cpp
  sim/air_band.cpp
  sim/boundary.cpp
  sim/cell_average.cpp
  sim/collide.cpp
  sim/collider_cells.cpp
  sim/density.cpp
  sim/deposits.cpp
  sim/emit.cpp
  sim/emitter_shapes.cpp
  sim/entrain.cpp
  sim/exchange.cpp
  sim/forces.cpp
  sim/grid.cpp
  sim/grid_stage.cpp
  sim/integrate.cpp
  sim/mixture.cpp
  sim/neighbour_gather.cpp
  sim/open_faces.cpp
  sim/particles.cpp
  sim/pressure_solve.cpp
  sim/solve_density.cpp
  sim/coarse_level.cpp
  sim/retire.cpp
  sim/state.cpp
  sim/timestep.cpp
  sim/world.cpp
)
target_include_directories(wisp_engine
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wisp_engine
  PUBLIC OpenMP::OpenMP_CXX
  PRIVATE wisp_warnings fmt::fmt)
target_compile_definitions(wisp_engine PUBLIC WISP_VERSION="${PROJECT_VERSION}")
# Linking fails if the engine calls anything of the layers above it. (The
# sanitizers' runtimes are linked into the programs, so their builds leave
# the check out.)
if(NOT WISP_SANITIZE AND NOT WISP_TSAN AND NOT WISP_FUZZ)
  target_link_options(wisp_engine PRIVATE -Wl,--no-undefined)
endif()

add_library(wisp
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
  render/volume.cpp
  run/bench.cpp
  run/bench_plume.cpp
  run/bench_search.cpp
  run/estimate.cpp
  run/outputs.cpp
  run/resume_check.cpp
  run/run_folder.cpp
  run/runner.cpp
  run/threads.cpp
  scene/compile.cpp
  scene/enclosure.cpp
  scene/json_parse.cpp
  scene/json_reader.cpp
  scene/load.cpp
  scene/load_air.cpp
  scene/load_colliders.cpp
  scene/load_pictures.cpp
  scene/param_docs.cpp
  scene/param_walk.cpp
  scene/params.cpp
  scene/params_items.cpp
  scene/params_shapes.cpp
  scene/params_output.cpp
  scene/params_solver.cpp
  scene/presets.cpp
  scene/resolve.cpp
  scene/schema_structure.cpp
  scene/set_value.cpp
)
target_include_directories(wisp
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wisp
  PUBLIC wisp_engine
  PRIVATE wisp_warnings nlohmann_json::nlohmann_json fmt::fmt PNG::PNG ZLIB::ZLIB)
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

# Runs spread over processes (mpi/, include/wisp/spread.h), with Open MPI.
if(WISP_HAS_MPI)
  add_library(wisp_mpi
    mpi/mpi_bench.cpp
    mpi/mpi_partition.cpp
    mpi/mpi_run.cpp
    mpi/spread_output.cpp
    mpi/spread_frame_files.cpp
  )
  target_include_directories(wisp_mpi
    PUBLIC ${PROJECT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(wisp_mpi
    PUBLIC wisp MPI::MPI_CXX
    PRIVATE wisp_warnings fmt::fmt)
  target_compile_definitions(wisp_mpi PUBLIC WISP_HAS_MPI=1)
endif()
