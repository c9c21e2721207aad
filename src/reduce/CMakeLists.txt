# The reduction itself (ddmin, digits, duplicates): knows points, not hulls, files or processes.
add_library(hullscope_reduce STATIC ddmin.cpp reduce.cpp)
target_include_directories(hullscope_reduce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hullscope_reduce PUBLIC hullscope_core)
hullscope_warnings(hullscope_reduce)
