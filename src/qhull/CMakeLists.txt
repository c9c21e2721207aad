# Qhull through libqhull_r: the reference hull the tests and `hullscope reduce` compare against.
add_library(hullscope_qhull STATIC qhull_reference.cpp)
target_include_directories(hullscope_qhull PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hullscope_qhull PUBLIC hullscope_core PRIVATE Qhull::qhull_r)
hullscope_warnings(hullscope_qhull)
