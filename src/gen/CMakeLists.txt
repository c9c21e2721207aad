add_library(hullscope_gen generators.cpp catalogue.cpp)
target_include_directories(hullscope_gen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hullscope_gen PUBLIC hullscope_core)
hullscope_warnings(hullscope_gen)
