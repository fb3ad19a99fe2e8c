# Fuzz targets, each a LLVMFuzzerTestOneInput in fuzz_<name>.cpp, built two ways:
#  - replay_<name>, always with the tests: a plain program that feeds the
#    target its seeds and every input kept in regressions/<name>/, run by ctest
#    on any compiler;
#  - fuzz_<name>, with WISP_FUZZ=ON (clang): linked with libFuzzer, for
#    scripts/fuzz.sh.
set(WISP_FUZZ_TARGETS scene mesh checkpoint ply)
set(WISP_FUZZ_SEEDS_scene ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/tests/scenes)
set(WISP_FUZZ_SEEDS_mesh ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh)
set(WISP_FUZZ_SEEDS_checkpoint)  # made by the target itself (replay_checkpoint --write-seeds)
set(WISP_FUZZ_SEEDS_ply)         # made by the target itself, as for checkpoints

foreach(name ${WISP_FUZZ_TARGETS})
  add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(replay_${name} PRIVATE wisp wisp_warnings)
  if(WISP_BUILD_TESTS)
    set(inputs ${WISP_FUZZ_SEEDS_${name}})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz_replay.${name} COMMAND replay_${name} ${inputs})
  endif()
  if(WISP_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE wisp wisp_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
