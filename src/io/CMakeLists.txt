add_library(hullscope_io byte_input.cpp point_io.cpp point_writer.cpp hull_io.cpp event_json.cpp trace_io.cpp
            trace_legacy.cpp event_codec.cpp event_checks.cpp output_file.cpp numbers.cpp compact_hull_io.cpp
            polygon_mesh_io.cpp)
target_include_directories(hullscope_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hullscope_io PUBLIC hullscope_core nlohmann_json::nlohmann_json)
# Written into every trace file (trace_io.cpp).
target_compile_definitions(hullscope_io PRIVATE HULLSCOPE_VERSION="${PROJECT_VERSION}")
hullscope_warnings(hullscope_io)
set_source_files_properties(event_codec.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)  # a reader must predict what a writer did
