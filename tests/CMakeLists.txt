find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per module test file, so a failure names its module.
file(GLOB WISP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The wisp program's path (paths.h says why it is a generated file).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/paths.cpp INPUT ${CMAKE_CURRENT_SOURCE_DIR}/paths.cpp.in)
add_library(wisp_test_paths STATIC ${CMAKE_CURRENT_BINARY_DIR}/paths.cpp)
target_include_directories(wisp_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wisp_test_paths PUBLIC wisp_source_tree)

foreach(src ${WISP_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE wisp wisp_internal wisp_validation wisp_test_paths wisp_warnings
    GTest::gtest GTest::gtest_main)
  add_dependencies(${name} wisp_cli)
  # Listed when ctest runs rather than after linking, so that a build whose
  # programs cannot start here (a sanitizer runtime) still links.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# No source includes a header from a library layer above its own.
add_test(NAME Layers.NoFileIncludesALayerAboveItsOwn
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)

# The exporters' test reads the volumes back with OpenVDB itself.
target_link_libraries(test_export PRIVATE OpenVDB::openvdb)

# The viewer's test also checks its simulation thread, snapshots and settings directly.
if(TARGET wisp_viewer)
  target_link_libraries(test_viewer PRIVATE wisp_viewer)
  target_compile_definitions(test_viewer PRIVATE WISP_HAS_VIEWER=1)
endif()

# The Blender add-on (blender/wisp_import), headless: a small run made and
# exported once, then imported as a volume (and rendered) and as particles;
# and the packaged zip installed and enabled. scripts/install-deps.sh
# installs Blender; without it these tests are not registered.
find_program(BLENDER blender)
if(BLENDER)
  set(WISP_BLENDER_RUN ${CMAKE_CURRENT_BINARY_DIR}/blender_run)
  add_test(NAME Blender.MakeRun
    COMMAND ${CMAKE_COMMAND} -DWISP=$<TARGET_FILE:wisp_cli> -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/scenes/blender_smoke.json
            -DOUT=${WISP_BLENDER_RUN} -P ${CMAKE_CURRENT_SOURCE_DIR}/blender/make_run.cmake)
  set_tests_properties(Blender.MakeRun PROPERTIES FIXTURES_SETUP wisp_blender_run TIMEOUT 120)
  foreach(case volume points)
    add_test(NAME Blender.Import.${case}
      COMMAND ${BLENDER} -b --factory-startup --python-exit-code 1
              --python ${CMAKE_CURRENT_SOURCE_DIR}/blender/test_import.py -- ${case} ${WISP_BLENDER_RUN} ${PROJECT_SOURCE_DIR})
    set_tests_properties(Blender.Import.${case} PROPERTIES FIXTURES_REQUIRED wisp_blender_run TIMEOUT 120)
  endforeach()
  add_test(NAME Blender.PackagedAddonInstalls
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBLENDER=${BLENDER}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/blender_package -P ${CMAKE_CURRENT_SOURCE_DIR}/blender/install_package.cmake)
  set_tests_properties(Blender.PackagedAddonInstalls PROPERTIES TIMEOUT 120)
else()
  message(STATUS "wisp: blender not found; the Blender add-on's tests are left out (scripts/install-deps.sh installs it)")
endif()

# Runs spread over processes (src/mpi/), when Open MPI was found: the
# command's tests spawn mpirun themselves; the partition's run under mpirun
# with 2 and 3 processes (oversubscribed on 2 cores; as root, allowed).
if(TARGET wisp_mpi)
  add_executable(test_spread_cli spread/test_spread_cli.cpp)
  target_link_libraries(test_spread_cli PRIVATE wisp wisp_internal wisp_test_paths wisp_warnings
    GTest::gtest GTest::gtest_main)
  add_dependencies(test_spread_cli wisp_cli)
  gtest_discover_tests(test_spread_cli DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

  add_executable(test_spread_mpi spread/test_spread_mpi.cpp)
  target_link_libraries(test_spread_mpi PRIVATE wisp_mpi wisp_internal wisp_test_paths wisp_warnings GTest::gtest)
  foreach(n 2 3)
    add_test(NAME SpreadMpi.Processes${n}
      COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root ${MPIEXEC_NUMPROC_FLAG} ${n}
              $<TARGET_FILE:test_spread_mpi>)
    set_tests_properties(SpreadMpi.Processes${n} PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
  endforeach()
else()
  message(STATUS "wisp: Open MPI not found; runs spread over processes and their tests are left out")
endif()
