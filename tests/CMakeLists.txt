find_package(GTest REQUIRED)
include(GoogleTest)

# The corpus beside the checkout (../shared/corpus); tests skip with a message when it is absent.
set(HULLSCOPE_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "Shared test corpus")

# The independent hull checks (support/) and Qhull, the reference every hull is compared against.
add_library(hullscope_test_support INTERFACE)
target_include_directories(hullscope_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(hullscope_test_support INTERFACE hullscope_core hullscope_qhull)

function(hullscope_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hullscope_core hullscope_gen hullscope_io hullscope_replay
                        hullscope_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HULLSCOPE_CORPUS_DIR="${HULLSCOPE_CORPUS_DIR}"
    HULLSCOPE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  hullscope_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

hullscope_test(test_quickhull test_quickhull.cpp)      # builder, events, validator, replay
hullscope_test(test_greedy test_greedy.cpp)            # greedy hulls of K vertices
hullscope_test(test_compact_hull test_compact_hull.cpp)  # the compact hull, queries, hull properties
hullscope_test(test_shapes test_shapes.cpp)            # exact hulls of lattices, cubes, ...
hullscope_test(test_qhull_compare test_qhull_compare.cpp)  # same extreme points as Qhull
hullscope_test(test_flat test_flat.cpp)                # 2-D, coplanar, collinear, duplicates
hullscope_test(test_fuzz_cases test_fuzz_cases.cpp)    # what the hull fuzzer found
hullscope_test(test_event_goldens test_event_goldens.cpp)  # event streams, exactly as committed
hullscope_test(test_corpus test_corpus.cpp)            # ../shared/corpus cases and Jolt clouds
hullscope_test(test_io test_io.cpp)                    # readers, writers, event JSON
hullscope_test(test_event_schema test_event_schema.cpp)  # the JSON Schema against the field tables
target_compile_definitions(test_event_schema PRIVATE
  HULLSCOPE_EVENT_SCHEMA="${PROJECT_SOURCE_DIR}/src/io/event_stream.schema.json")
hullscope_test(test_point_writer test_point_writer.cpp)  # point files as `reduce` writes them
hullscope_test(test_reduce test_reduce.cpp)            # ddmin and the point-set reduction
target_link_libraries(test_reduce PRIVATE hullscope_reduce)
hullscope_test(test_reduce_predicates test_reduce_predicates.cpp)  # what "still fails" means to reduce
target_link_libraries(test_reduce_predicates PRIVATE hullscope_reduce_predicates)
hullscope_test(test_run_diff test_run_diff.cpp)      # two runs compared step by step
hullscope_test(test_gen test_gen.cpp)                  # the generators behind `hullscope gen`
hullscope_test(test_farthest_plane test_farthest_plane.cpp)  # the core's SSE2 plane test
target_include_directories(test_farthest_plane PRIVATE ${PROJECT_SOURCE_DIR}/src/core)

# The command line, run as a user would (exit codes, messages, output files).
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:hullscope>
                          ${CMAKE_CURRENT_SOURCE_DIR}/data)
# `hullscope reduce`: the open needle case and planted failures reduced and checked.
add_test(NAME cli_reduce COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_reduce.sh $<TARGET_FILE:hullscope>
                                 ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Speed against Qhull: built here, run by hand (README "Benchmarks"); a quick pass in ctest
# only proves it still runs.
add_executable(bench_hull bench_hull.cpp)
target_link_libraries(bench_hull PRIVATE hullscope_core hullscope_gen hullscope_test_support)
hullscope_warnings(bench_hull)
add_test(NAME bench_smoke COMMAND bench_hull --quick)
# Greedy hulls of K vertices against the full build and Jolt's vertex limit.
add_executable(bench_greedy bench_greedy.cpp)
target_link_libraries(bench_greedy PRIVATE hullscope_core hullscope_gen hullscope_test_support)
hullscope_warnings(bench_greedy)
add_test(NAME bench_greedy_smoke COMMAND bench_greedy --quick)
# Edits of a hull (add, remove, move) against a full rebuild (README "Editing a hull").
add_executable(bench_edit bench_edit.cpp)
target_link_libraries(bench_edit PRIVATE hullscope_core hullscope_test_support)
hullscope_warnings(bench_edit)
add_test(NAME bench_edit_smoke COMMAND bench_edit --quick)
# CGAL's dynamic hull (a Delaunay_triangulation_3) for bench_edit's other columns: libcgal-dev,
# header-only since 5.0. Only support/cgal_dynamic_hull.cpp includes it, so no other file pays
# its compile time; without it bench_edit says so and leaves those columns out.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_library(hullscope_cgal_hull STATIC support/cgal_dynamic_hull.cpp)
  target_link_libraries(hullscope_cgal_hull PUBLIC hullscope_core PRIVATE CGAL::CGAL)
  hullscope_warnings(hullscope_cgal_hull)
  target_link_libraries(bench_edit PRIVATE hullscope_cgal_hull)
  target_compile_definitions(bench_edit PRIVATE HULLSCOPE_HAVE_CGAL)
else()
  message(STATUS "bench_edit: no CGAL (libcgal-dev); its columns are left out")
endif()
# Point and ray queries on the compact hull against a Hull's faces.
add_executable(bench_queries bench_queries.cpp)
target_link_libraries(bench_queries PRIVATE hullscope_core hullscope_gen hullscope_test_support)
hullscope_warnings(bench_queries)
add_test(NAME bench_queries_smoke COMMAND bench_queries --quick)
# akuukka's quickhull and Jolt's ConvexHullBuilder beside the checkout (../shared/peers), for
# the benchmark's other columns; without them it says so and leaves those columns out.
set(HULLSCOPE_PEERS_DIR "${PROJECT_SOURCE_DIR}/../shared/peers" CACHE PATH "Other hull libraries, for bench_hull")
set(HULLSCOPE_PEER_SOURCES
  ${HULLSCOPE_PEERS_DIR}/akuukka/QuickHull.cpp
  ${HULLSCOPE_PEERS_DIR}/jolt/Jolt/Geometry/ConvexHullBuilder.cpp
  ${HULLSCOPE_PEERS_DIR}/jolt/Jolt/Geometry/ConvexHullBuilder2D.cpp
  ${HULLSCOPE_PEERS_DIR}/jolt/Jolt/Core/Memory.cpp
  ${HULLSCOPE_PEERS_DIR}/jolt/Jolt/Core/IssueReporting.cpp)
set(HULLSCOPE_HAVE_PEERS ON)
foreach(source ${HULLSCOPE_PEER_SOURCES})
  if(NOT EXISTS ${source})
    set(HULLSCOPE_HAVE_PEERS OFF)
  endif()
endforeach()
if(HULLSCOPE_HAVE_PEERS)
  # Their code, kept out of our warnings; Jolt wants SSE4.2 and NDEBUG.
  add_library(hullscope_peers STATIC ${HULLSCOPE_PEER_SOURCES})
  target_include_directories(hullscope_peers SYSTEM PUBLIC ${HULLSCOPE_PEERS_DIR}/akuukka ${HULLSCOPE_PEERS_DIR}/jolt)
  target_compile_options(hullscope_peers PUBLIC -msse4.2 PRIVATE -w)
  target_compile_definitions(hullscope_peers PUBLIC NDEBUG)
  add_library(hullscope_peer_hulls STATIC support/peer_hulls.cpp)
  target_link_libraries(hullscope_peer_hulls PUBLIC hullscope_core hullscope_peers)
  hullscope_warnings(hullscope_peer_hulls)
  foreach(bench bench_hull bench_greedy)
    target_link_libraries(${bench} PRIVATE hullscope_peer_hulls)
    target_compile_definitions(${bench} PRIVATE HULLSCOPE_HAVE_PEERS)
  endforeach()
else()
  message(STATUS "bench_hull: no akuukka/Jolt in ${HULLSCOPE_PEERS_DIR}; their columns are left out")
endif()

# A naive QuickHull from outside, instrumented with src/emit/hullscope_emit.h: its streams checked,
# traced, drawn and viewed.
add_subdirectory(naive_hull)

# libFuzzer targets (clang only): tests/fuzz/README.md.
if(HULLSCOPE_FUZZ)
  add_subdirectory(fuzz)
endif()

# The replay engine and trace files (src/replay, src/io/trace_io.cpp).
hullscope_test(test_replay test_replay.cpp)
hullscope_test(test_editable_hull test_editable_hull.cpp)  # edits: add, remove, move, merge, split
# Replay speed and memory on large runs (README "Replay and traces"); a quick pass in ctest.
add_executable(bench_replay bench_replay.cpp)
target_link_libraries(bench_replay PRIVATE hullscope_core hullscope_gen hullscope_io hullscope_replay)
hullscope_warnings(bench_replay)
add_test(NAME bench_replay_smoke COMMAND bench_replay --quick)

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE hullscope_core hullscope_gen hullscope_replay hullscope_render)
hullscope_warnings(bench_render)
add_test(NAME bench_render_smoke COMMAND bench_render --quick)
set_tests_properties(bench_render_smoke PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2" ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# The renderer, headless: golden screenshots in golden/ (see test_render.cpp for the tolerance
# and HULLSCOPE_UPDATE_GOLDENS=1). llvmpipe's pixels do not depend on its thread count (checked
# with 0, 1, 2 and 5); LP_NUM_THREADS is pinned all the same so every run does the same work,
# and DISPLAY is dropped to prove that none is needed.
add_executable(test_render test_render.cpp)
target_link_libraries(test_render PRIVATE hullscope_render hullscope_replay GTest::gtest_main)
target_compile_definitions(test_render PRIVATE
  HULLSCOPE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  HULLSCOPE_RENDER_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render-out")
hullscope_warnings(test_render)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60 TEST_PREFIX "test_render."
                     PROPERTIES ENVIRONMENT "LP_NUM_THREADS=2" ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

# The viewer's model (ui/): timeline, breakpoints, inspector reports, camera control, picking,
# the background loader and checker; no window.
add_executable(test_viewer_model test_viewer_model.cpp)
target_link_libraries(test_viewer_model PRIVATE hullscope_viewer_model GTest::gtest_main)
target_compile_definitions(test_viewer_model PRIVATE HULLSCOPE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
hullscope_warnings(test_viewer_model)
gtest_discover_tests(test_viewer_model DISCOVERY_TIMEOUT 60 TEST_PREFIX "test_viewer_model.")

# The viewer as a person uses it: a real window under Xvfb, keys and drags from xdotool,
# screenshots compared with ImageMagick (tests/ui/test_viewer_e2e.sh). One X server at a time.
add_test(NAME viewer_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/test_viewer_e2e.sh $<TARGET_FILE:hullscope>
                                 ${CMAKE_CURRENT_BINARY_DIR}/viewer-e2e)
set_tests_properties(viewer_e2e PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=2")
# Presentation mode on a 1920x1080 screen: the caption's size, Esc, the clicker, the glossary.
add_test(NAME presentation_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ui/test_presentation_e2e.sh $<TARGET_FILE:hullscope>
                                       ${CMAKE_CURRENT_BINARY_DIR}/presentation-e2e)
set_tests_properties(presentation_e2e PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=2")
