add_library(hullscope_core
  big_memory.cpp
  compact_hull.cpp
  conflict_lists.cpp
  editable_hull.cpp
  vertex_removal.cpp
  events.cpp
  face_merging.cpp
  initial_simplex.cpp
  greedy_stop.cpp
  hull_properties.cpp
  hull_queries.cpp
  lower_dimension.cpp
  mesh_surgery.cpp
  planes.cpp
  mesh_to_hull.cpp
  narration.cpp
  point_distribution.cpp
  quickhull.cpp
  quickhull2d.cpp
  validate.cpp
)
add_library(hullscope::core ALIAS hullscope_core)
target_include_directories(hullscope_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
hullscope_warnings(hullscope_core)
# Same bits on every machine: no multiply-add is fused unless the code asks for it.
target_compile_options(hullscope_core PRIVATE -ffp-contract=off)
set_target_properties(hullscope_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)

install(TARGETS hullscope_core EXPORT hullscopeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/hullscope DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hullscopeTargets NAMESPACE hullscope::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hullscope)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hullscopeConfig.cmake
     "include(\${CMAKE_CURRENT_LIST_DIR}/hullscopeTargets.cmake)\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hullscopeConfig.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hullscope)
