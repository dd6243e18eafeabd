# tools: the gflags command-line programs; each deformplan_<name>.cc is one executable.
file(GLOB DEFORMPLAN_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/deformplan_*.cc)
foreach(source ${DEFORMPLAN_TOOL_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE deformplan_solvers gflags deformplan_warnings)
endforeach()
