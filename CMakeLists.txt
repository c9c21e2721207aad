cmake_minimum_required(VERSION 3.25)
project(hullscope VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HULLSCOPE_BUILD_TESTS "Build the tests and benchmarks" ON)
option(HULLSCOPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HULLSCOPE_WERROR "Treat warnings in our code as errors" OFF)
option(HULLSCOPE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; ASan + UBSan)" OFF)

# Warnings apply to our targets only, never to dependencies.
function(hullscope_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         $<$<BOOL:${HULLSCOPE_WERROR}>:-Werror>)
endfunction()

if(HULLSCOPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Qhull REQUIRED)

# The core geometry: QuickHull, its event stream and the validator. No GL, no UI.
add_subdirectory(src/core)
# Qhull (libqhull_r) as the reference hull: the tests compare with it, `reduce` can too.
add_subdirectory(src/qhull)
# Point-set generators shared by the CLI, the tests and the benchmarks.
add_subdirectory(src/gen)
# File formats: point readers, hull writers, event stream as JSON lines.
add_subdirectory(src/io)
# Rebuilding the hull's state at any step from the event stream alone.
add_subdirectory(src/replay)
# The OpenGL 3.3 core renderer, headless through OSMesa; ImGui draws its captions.
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(GIF 5 REQUIRED)  # giflib: render --animate
add_subdirectory(src/render)
# The interactive viewer: GLFW + Dear ImGui around the renderer.
add_subdirectory(ui)
# Delta debugging: a failing point set shrunk to a small one that still fails, and the
# predicates that say what failing means.
add_subdirectory(src/reduce)
# The hullscope command.
add_subdirectory(src/cli)

if(HULLSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
