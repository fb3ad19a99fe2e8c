# The offline volume renderer and its cheap preset, the previews: part of the
# wisp library, so that `wisp run` renders frames and previews as it writes them.
target_sources(wisp PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/camera.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/lighting.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/medium.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/png.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/preview.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ray_march.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/settings.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/surfaces.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/video.cpp
)
