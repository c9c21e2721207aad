# A deliberately naive QuickHull from outside hullscope (float arithmetic, no face merging),
# instrumented with the one-header emitter src/emit/hullscope_emit.h; its streams are judged by
# `hullscope check` and drawn by `render` and the viewer (test_naive_hull.sh). It is C, to prove
# the header is C99; C is enabled here only, for this target.
enable_language(C)
cmake_path(GET CMAKE_CURRENT_SOURCE_DIR PARENT_PATH tests_dir)
cmake_path(GET tests_dir PARENT_PATH repo_dir)
add_executable(naive_quickhull naive_quickhull.c)
set_target_properties(naive_quickhull PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(naive_quickhull PRIVATE ${repo_dir}/src/emit)
target_link_libraries(naive_quickhull PRIVATE m)
hullscope_warnings(naive_quickhull)

# Its streams through check, trace, render and the viewer (under Xvfb, one X server at a time).
add_test(NAME naive_hull COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_naive_hull.sh $<TARGET_FILE:hullscope>
                                 $<TARGET_FILE:naive_quickhull> ${repo_dir}/src/io/event_stream.schema.json)
set_tests_properties(naive_hull PROPERTIES RUN_SERIAL TRUE TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=2")

# The emitter compiled as C++ and read back by hullscope's reader, every event type.
hullscope_test(test_emit test_emit.cpp)
target_include_directories(test_emit PRIVATE ${repo_dir}/src/emit)
