# The OpenGL 3.3 core renderer, headless through OSMesa (see include/hullscope/renderer.hpp).

# The GLSL of shaders/ and the caption font, embedded in the library so that nothing has to be
# found at run time, in the build tree or after install.
set(HULLSCOPE_SHADERS
  ${PROJECT_SOURCE_DIR}/shaders/points.vert ${PROJECT_SOURCE_DIR}/shaders/points.frag
  ${PROJECT_SOURCE_DIR}/shaders/segments.vert ${PROJECT_SOURCE_DIR}/shaders/segments.frag
  ${PROJECT_SOURCE_DIR}/shaders/faces.vert ${PROJECT_SOURCE_DIR}/shaders/faces.frag)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
  COMMAND ${CMAKE_COMMAND} "-DSHADERS=${HULLSCOPE_SHADERS}"
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${HULLSCOPE_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "Embedding shaders/" VERBATIM)
# DejaVu Sans (fonts-dejavu-core) reads better than ImGui's 13-pixel bitmap font; without it
# the renderer falls back to that font, and the goldens will differ.
find_file(HULLSCOPE_FONT DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH)
if(NOT HULLSCOPE_FONT)
  message(WARNING "DejaVuSans.ttf not found (fonts-dejavu-core): captions use ImGui's default font")
  set(HULLSCOPE_FONT "")
endif()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_font.cpp
  COMMAND ${CMAKE_COMMAND} -DFONT=${HULLSCOPE_FONT}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/embedded_font.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${HULLSCOPE_FONT} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "Embedding the caption font" VERBATIM)

# Dear ImGui's OpenGL 3 backend, compiled from the sources libimgui-dev ships, against our GL
# table instead of the prebuilt one in libimgui.a: that one loads GL from libGL.so.1 through
# GLX, which cannot reach an OSMesa context. imgui_gl_loader.h maps its gl* calls to the table.
set(HULLSCOPE_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "Dear ImGui backend sources (libimgui-dev)")
# The table the backend calls through, ours, with our warnings.
add_library(hullscope_imgui_gl_table OBJECT imgui_gl.cpp)
target_include_directories(hullscope_imgui_gl_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/include)
hullscope_warnings(hullscope_imgui_gl_table)
add_library(hullscope_imgui_gl3 STATIC ${HULLSCOPE_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp
            $<TARGET_OBJECTS:hullscope_imgui_gl_table>)
target_include_directories(hullscope_imgui_gl3 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_path(HULLSCOPE_IMGUI_BACKEND_HEADERS imgui_impl_opengl3.h PATH_SUFFIXES imgui/backends REQUIRED)
target_include_directories(hullscope_imgui_gl3 SYSTEM PUBLIC ${HULLSCOPE_IMGUI_BACKEND_HEADERS})
target_compile_definitions(hullscope_imgui_gl3 PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
# -w: third-party code, kept out of our warnings.
target_compile_options(hullscope_imgui_gl3 PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/imgui_gl_loader.h -w)
target_link_libraries(hullscope_imgui_gl3 PUBLIC PkgConfig::IMGUI)

add_library(hullscope_render
  gl_api.cpp
  runtime_library.cpp
  osmesa_context.cpp
  image.cpp
  gif_animation.cpp
  camera.cpp
  renderer.cpp
  overlay.cpp
  replay_scene.cpp
  frame.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_font.cpp)
target_include_directories(hullscope_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# OSMesa's header only: the library is opened at run time, when the first context is made
# (osmesa_context.cpp), so that commands which draw nothing never load it and LLVM with it.
target_include_directories(hullscope_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(hullscope_render
  PUBLIC hullscope_core hullscope_replay glm::glm hullscope_imgui_gl3
  PRIVATE PkgConfig::LIBPNG GIF::GIF nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# LeakSanitizer reads every thread's dynamic TLS when it checks for leaks at exit, and with
# libOSMesa opened at run time it crashed there, on a slot not yet set (Mesa and LLVM keep
# much in thread-locals), in test_render under ctest. Sanitizer builds therefore load it at
# start-up as well, where its TLS is static; the code still opens it by name and finds it loaded.
if(HULLSCOPE_SANITIZE)
  target_link_libraries(hullscope_render PUBLIC "-Wl,--push-state,--no-as-needed" PkgConfig::OSMESA "-Wl,--pop-state")
endif()
hullscope_warnings(hullscope_render)
