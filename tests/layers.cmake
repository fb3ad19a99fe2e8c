# The library layers (src/CMakeLists.txt): each folder may include headers
# from its own layer and those below, never from above. Run by ctest as
# Layers.NoFileIncludesALayerAboveItsOwn: cmake -DSOURCE_DIR=... -P layers.cmake
set(engine_dirs core physics colliders sim)
set(wisp_dirs scene io run render export mpi)
# What a folder's files must not include: the layers above it, and for the
# engine the file-format libraries.
# The public headers of the wisp layer (include/wisp/ holds both layers').
set(wisp_headers "wisp/(scene_load|run|run_folder|io|frames|render|export|volume|presets|params|param_docs|estimate|bench|folder_lock|threads)\\.h")
set(above_engine "scene/|io/|run/|render/|export/|mpi/|mpi\\.h|viewer/|validation/|nlohmann/|png\\.h|openvdb/|CLI/|${wisp_headers}")
set(above_wisp "viewer/|validation/|CLI/")

set(failures "")
function(check dir forbidden)
  file(GLOB_RECURSE files "${SOURCE_DIR}/src/${dir}/*.h" "${SOURCE_DIR}/src/${dir}/*.cpp")
  foreach(f ${files})
    file(STRINGS "${f}" includes REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${includes})
      if(line MATCHES "#[ \t]*include[ \t]*[<\"](${forbidden})")
        file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
        string(STRIP "${line}" line)
        list(APPEND failures "${rel}: ${line}")
      endif()
    endforeach()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

foreach(d ${engine_dirs})
  check(${d} "${above_engine}")
endforeach()
foreach(d ${wisp_dirs})
  check(${d} "${above_wisp}")
endforeach()
# The Python module (python/src/) sits above the wisp library and uses only
# its public headers (include/wisp/), none of src/'s.
check(../python/src "scene/|io/|run/|render/|export/|sim/|core/|physics/|colliders/|viewer/|validation/|nlohmann/|CLI/")
# The public headers are the engine's and the library's: none includes the viewer.
check(../include "viewer/|validation/|nlohmann/|png\\.h|openvdb/")

if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "a file includes a header from a layer above its own:\n  ${text}")
endif()
message(STATUS "every include stays within its layer or below")
