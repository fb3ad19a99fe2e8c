# The live viewer (wisp view): its own library, linked into the wisp program only.
# GLFW opens the window, libepoxy loads OpenGL 3.3, Dear ImGui draws the panel.
find_package(Threads REQUIRED)
find_package(glfw3 3.3 QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(WISP_EPOXY QUIET IMPORTED_TARGET epoxy)
  pkg_check_modules(WISP_IMGUI QUIET IMPORTED_TARGET imgui)
endif()
if(NOT glfw3_FOUND OR NOT WISP_EPOXY_FOUND OR NOT WISP_IMGUI_FOUND)
  message(FATAL_ERROR "the viewer needs GLFW 3.3 (found: ${glfw3_FOUND}), libepoxy (${WISP_EPOXY_FOUND}) and "
                      "Dear ImGui (${WISP_IMGUI_FOUND}) with pkg-config: install libglfw3-dev, libepoxy-dev and "
                      "libimgui-dev, or configure with -DWISP_BUILD_VIEWER=OFF")
endif()

# The distribution's Dear ImGui ships its GLFW and OpenGL 3 backends as
# sources only (possibly compressed): they are compiled here, as third-party
# code, without the project's warnings.
set(WISP_IMGUI_BACKENDS_DIR "/usr/share/doc/libimgui-dev/examples/backends"
    CACHE PATH "Folder holding Dear ImGui's imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp")
set(wisp_imgui_backend_sources)
foreach(backend imgui_impl_glfw imgui_impl_opengl3)
  set(src "${WISP_IMGUI_BACKENDS_DIR}/${backend}.cpp")
  if(EXISTS "${src}")
    list(APPEND wisp_imgui_backend_sources "${src}")
  elseif(EXISTS "${src}.gz")
    set(out "${CMAKE_CURRENT_BINARY_DIR}/imgui_backends/${backend}.cpp")
    file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/imgui_backends")
    execute_process(COMMAND gzip -dc "${src}.gz" OUTPUT_FILE "${out}" RESULT_VARIABLE gz_result)
    if(NOT gz_result EQUAL 0)
      message(FATAL_ERROR "cannot decompress ${src}.gz (gzip: ${gz_result})")
    endif()
    list(APPEND wisp_imgui_backend_sources "${out}")
  else()
    message(FATAL_ERROR "Dear ImGui's ${backend}.cpp is not in ${WISP_IMGUI_BACKENDS_DIR}: install libimgui-dev, "
                        "set WISP_IMGUI_BACKENDS_DIR to the folder of its backend sources, or configure with "
                        "-DWISP_BUILD_VIEWER=OFF")
  endif()
endforeach()

add_library(wisp_imgui_backends STATIC ${wisp_imgui_backend_sources})
set_target_properties(wisp_imgui_backends PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The OpenGL 3 backend loads GL through libepoxy, like the viewer, instead
# of its own loader: one set of function pointers for the one context.
target_compile_definitions(wisp_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
set_source_files_properties(${wisp_imgui_backend_sources} PROPERTIES COMPILE_OPTIONS "-w")
foreach(src ${wisp_imgui_backend_sources})
  if(src MATCHES "opengl3")
    set_source_files_properties(${src} PROPERTIES COMPILE_OPTIONS "-w;-include;epoxy/gl.h")
  endif()
endforeach()
find_path(WISP_IMGUI_BACKEND_HEADERS imgui_impl_glfw.h PATHS ${WISP_IMGUI_INCLUDE_DIRS} PATH_SUFFIXES backends REQUIRED)
target_include_directories(wisp_imgui_backends SYSTEM PUBLIC ${WISP_IMGUI_BACKEND_HEADERS})
target_link_libraries(wisp_imgui_backends PUBLIC PkgConfig::WISP_IMGUI PkgConfig::WISP_EPOXY glfw)

add_library(wisp_viewer STATIC
  app.cpp
  box_renderer.cpp
  controls.cpp
  depth_sort.cpp
  edit_items.cpp
  edit_params.cpp
  edit_solver.cpp
  gl_util.cpp
  gui.cpp
  legend.cpp
  panel.cpp
  particle_colors.cpp
  particle_renderer.cpp
  playback.cpp
  screenshot.cpp
  settings.cpp
  shaders.cpp
  sim_thread.cpp
  snapshot.cpp
  surface_renderer.cpp
  viewer.cpp
  widgets.cpp
  window.cpp
)
target_link_libraries(wisp_viewer
  PUBLIC wisp wisp_internal
  PRIVATE wisp_warnings wisp_imgui_backends PkgConfig::WISP_IMGUI PkgConfig::WISP_EPOXY glfw Threads::Threads
          fmt::fmt)
