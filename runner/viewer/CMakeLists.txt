# The live viewer: a GLFW window (its own GlContext) over the core's renderer.
add_library(toyrun_viewer STATIC
  controls.cpp
  event_log.cpp
  file_watcher.cpp
  glfw_context.cpp
  scene_session.cpp
  viewer.cpp)
target_include_directories(toyrun_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(toyrun_viewer PUBLIC toyrun_core PRIVATE glfw nlohmann_json::nlohmann_json)
