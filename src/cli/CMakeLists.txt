add_executable(hullscope main.cpp)
target_link_libraries(hullscope PRIVATE hullscope_core hullscope_io hullscope_gen hullscope_replay CLI11::CLI11)
hullscope_warnings(hullscope)
install(TARGETS hullscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
