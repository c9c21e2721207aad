# The reduction itself (ddmin, digits, duplicates): knows points, not hulls, files or processes.
add_library(hullscope_reduce STATIC ddmin.cpp reduce.cpp)
target_include_directories(hullscope_reduce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hullscope_reduce PUBLIC hullscope_core)
hullscope_warnings(hullscope_reduce)

# What "still fails" means: hullscope's own build, Qhull as an oracle, a command of the user's.
add_library(hullscope_reduce_predicates STATIC hull_predicates.cpp qhull_predicate.cpp command_predicate.cpp
            predicates.cpp)
target_link_libraries(hullscope_reduce_predicates PUBLIC hullscope_reduce hullscope_core hullscope_io
                      PRIVATE hullscope_qhull)
hullscope_warnings(hullscope_reduce_predicates)
