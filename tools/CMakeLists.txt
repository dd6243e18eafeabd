# tools: the gflags command-line programs; each deformplan_<name>.cc is one executable. Their
# shared start-up (tool_flags: logging, flag parsing, --help) is one small library.
add_library(deformplan_tool_flags STATIC tool_flags.cc)
target_include_directories(deformplan_tool_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(deformplan_tool_flags PUBLIC gflags glog::glog PRIVATE deformplan_warnings)

# The flags and loading steps of the tools that work on a scene's plan (tools/scene_flags.h);
# a static library, so only the tools that use it register its flags.
add_library(deformplan_scene_flags STATIC scene_flags.cc)
target_link_libraries(deformplan_scene_flags PUBLIC deformplan_solvers gflags
                                             PRIVATE deformplan_warnings)

file(GLOB DEFORMPLAN_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/deformplan_*.cc)
foreach(source ${DEFORMPLAN_TOOL_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE deformplan_solvers deformplan_scene_flags
                                        deformplan_tool_flags gflags deformplan_warnings)
endforeach()
