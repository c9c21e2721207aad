add_library(hullscope_replay hull_state.cpp iterations.cpp replay.cpp run_diff.cpp speaker_notes.cpp stream_check.cpp)
target_include_directories(hullscope_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# io: open_run reads point files and traces (and throws its ReadError).
target_link_libraries(hullscope_replay PUBLIC hullscope_core hullscope_io)
hullscope_warnings(hullscope_replay)
