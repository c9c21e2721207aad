# The interactive viewer. Two layers: the model (timeline, breakpoints, inspector reports,
# camera control, picking, background runs), which needs no window and is unit-tested; and the
# window itself (GLFW + Dear ImGui), which only draws the model's state and the renderer's view.
find_package(Threads REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

add_library(hullscope_viewer_model STATIC timeline.cpp inspect.cpp view_control.cpp run_loader.cpp)
target_include_directories(hullscope_viewer_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hullscope_viewer_model
  PUBLIC hullscope_core hullscope_gen hullscope_io hullscope_replay hullscope_render Threads::Threads)
hullscope_warnings(hullscope_viewer_model)

add_library(hullscope_viewer STATIC viewer.cpp file_dialog.cpp)
target_link_libraries(hullscope_viewer
  PUBLIC hullscope_viewer_model
  PRIVATE PkgConfig::GLFW PkgConfig::IMGUI nlohmann_json::nlohmann_json)
hullscope_warnings(hullscope_viewer)
