# The interactive viewer. Two layers: the model (timeline, breakpoints, inspector reports,
# camera control, picking, background runs), which needs no window and is unit-tested; and the
# window itself (GLFW + Dear ImGui), which only draws the model's state and the renderer's view.
find_package(Threads REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

add_library(hullscope_viewer_model STATIC timeline.cpp inspect.cpp view_control.cpp run_loader.cpp query_tool.cpp
            run_export.cpp input_reducer.cpp hull_editor.cpp)
target_include_directories(hullscope_viewer_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hullscope_viewer_model
  PUBLIC hullscope_core hullscope_gen hullscope_io hullscope_replay hullscope_render hullscope_reduce_predicates
         Threads::Threads)
hullscope_warnings(hullscope_viewer_model)

# GLFW is not linked: glfw_api.cpp opens it when the window opens, so that the commands that
# draw nothing never load it (nor X11). Dear ImGui's GLFW backend is therefore compiled here from
# the sources libimgui-dev ships, its glfw* calls mapped to the same table (glfw_loader.h), in
# place of the prebuilt one in libimgui.a, which calls GLFW directly.
add_library(hullscope_imgui_glfw STATIC ${HULLSCOPE_IMGUI_BACKENDS}/imgui_impl_glfw.cpp)
target_include_directories(hullscope_imgui_glfw SYSTEM PUBLIC ${GLFW_INCLUDE_DIRS} ${HULLSCOPE_IMGUI_BACKEND_HEADERS})
# -w: third-party code, kept out of our warnings.
target_compile_options(hullscope_imgui_glfw PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/glfw_loader.h -w)
target_link_libraries(hullscope_imgui_glfw PUBLIC PkgConfig::IMGUI)

add_library(hullscope_viewer STATIC viewer.cpp session.cpp timeline_panel.cpp event_list.cpp inspector_panel.cpp
            run_panel.cpp query_panel.cpp edit_panel.cpp scene_view.cpp compare_view.cpp saving.cpp presentation.cpp file_dialog.cpp
            glfw_api.cpp)
target_link_libraries(hullscope_viewer
  PUBLIC hullscope_viewer_model
  PRIVATE hullscope_imgui_glfw PkgConfig::IMGUI nlohmann_json::nlohmann_json)
hullscope_warnings(hullscope_viewer)
