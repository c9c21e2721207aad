# libFuzzer targets (tests/fuzz/README.md): configure with clang and -DHULLSCOPE_FUZZ=ON.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HULLSCOPE_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

# The code under test is instrumented for coverage and checked by ASan and UBSan (any UB is a
# crash, not a message); the fuzz targets also link libFuzzer's main. Programs that link these
# libraries in this build (the tests, the CLI) get the sanitizer runtimes through the
# interface link options, so the whole fuzz build still links.
set(HULLSCOPE_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
foreach(lib hullscope_core hullscope_io hullscope_gen hullscope_replay)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${HULLSCOPE_FUZZ_SANITIZERS})
  target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
endforeach()

function(hullscope_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hullscope_core hullscope_io)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${HULLSCOPE_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  hullscope_warnings(${name})
endfunction()

hullscope_fuzz_target(fuzz_point_io fuzz_point_io.cpp)  # parse_points, every PointFormat
hullscope_fuzz_target(fuzz_hull fuzz_hull.cpp)          # QuickHull3D::build, then validate
hullscope_fuzz_target(fuzz_trace fuzz_trace.cpp)        # decode_trace, then replay every step
target_link_libraries(fuzz_trace PRIVATE hullscope_replay)

# The seed corpora: `fuzz_seeds tests/data OUT` (README.md), or the fuzz_corpus target, which
# writes them to fuzz-corpus/ in the build folder.
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE hullscope_gen hullscope_core hullscope_io)
hullscope_warnings(fuzz_seeds)
add_custom_target(fuzz_corpus
  COMMAND fuzz_seeds ${PROJECT_SOURCE_DIR}/tests/data ${CMAKE_BINARY_DIR}/fuzz-corpus
  DEPENDS fuzz_seeds
  COMMENT "Writing the fuzz seed corpora to ${CMAKE_BINARY_DIR}/fuzz-corpus")
