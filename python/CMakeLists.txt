# The `wisp` Python module: a compiled part (_wisp, src/*.cpp) over the
# public wisp library, and the pure-Python package around it (wisp/). The
# build tree's build/python/ holds the package whole, so
#   PYTHONPATH=build/python python3 -c "import wisp"
# uses it without installing; `cmake --install` puts it in the interpreter's
# site-packages. docs/python.md documents it.

# The sanitizers' runtimes must be loaded before the interpreter starts, so
# those builds leave the module out (their presets turn it off too).
if(WISP_SANITIZE OR WISP_TSAN OR WISP_FUZZ)
  message(STATUS "wisp: the Python module is not built with the sanitizers")
  return()
endif()

# Debian's interpreter, whose python3-numpy and pybind11-dev the module is
# built against, unless another one is named with -DPython_EXECUTABLE=...
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the wisp module is built for")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "wisp: the Python module is not built (it needs pybind11-dev, python3-dev and python3-numpy)")
  return()
endif()

# The module is a shared object, and the libraries it links are static.
set_target_properties(wisp wisp_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(WISP_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/wisp)
# NO_EXTRAS: no link-time optimisation (whose flags clang-tidy refuses) and no strip.
pybind11_add_module(wisp_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/scene.cpp
  src/world.cpp
  src/particles.cpp
  src/run.cpp
)
set_target_properties(wisp_python PROPERTIES
  OUTPUT_NAME _wisp
  LIBRARY_OUTPUT_DIRECTORY ${WISP_PYTHON_DIR})
target_link_libraries(wisp_python PRIVATE wisp wisp_warnings)

# The pure-Python files beside the compiled module, copied whenever they change.
set(WISP_PYTHON_FILES __init__.py errors.py scene.py read_run.py __init__.pyi py.typed)
set(copied "")
foreach(f ${WISP_PYTHON_FILES})
  add_custom_command(OUTPUT ${WISP_PYTHON_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/wisp/${f} ${WISP_PYTHON_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wisp/${f})
  list(APPEND copied ${WISP_PYTHON_DIR}/${f})
endforeach()
add_custom_target(wisp_python_files ALL DEPENDS ${copied})
add_dependencies(wisp_python wisp_python_files)

set(WISP_PYTHON_INSTALL_DIR ${Python_SITEARCH} CACHE PATH "Where cmake --install puts the wisp Python package")
install(TARGETS wisp_python LIBRARY DESTINATION ${WISP_PYTHON_INSTALL_DIR}/wisp)
list(TRANSFORM WISP_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/wisp/)
install(FILES ${WISP_PYTHON_FILES} DESTINATION ${WISP_PYTHON_INSTALL_DIR}/wisp)

# The pytest files under ctest: one entry each, run by the interpreter the
# module was built for, against the build tree's package.
if(WISP_BUILD_TESTS)
  file(GLOB WISP_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${WISP_PYTHON_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME Python.${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
      WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(Python.${name} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;WISP_SOURCE_DIR=${PROJECT_SOURCE_DIR};WISP_CLI=$<TARGET_FILE:wisp_cli>;MPLBACKEND=Agg;OMP_WAIT_POLICY=passive")
  endforeach()
endif()
