add_executable(hullscope main.cpp command.cpp gen_command.cpp trace_command.cpp reduce_command.cpp check_command.cpp
               query_command.cpp validate_command.cpp diff_command.cpp edit_command.cpp)
target_sources(hullscope PRIVATE render_command.cpp view_command.cpp)
target_link_libraries(hullscope PRIVATE hullscope_render hullscope_viewer)
target_link_libraries(hullscope PRIVATE hullscope_core hullscope_io hullscope_gen hullscope_replay CLI11::CLI11)
target_link_libraries(hullscope PRIVATE hullscope_reduce_predicates)
hullscope_warnings(hullscope)
# At the top of the build folder, where the README's commands look for it.
set_target_properties(hullscope PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS hullscope RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
