# tools: the gflags command-line programs; each deformplan_<name>.cc is one executable. Their
# shared start-up (tool_flags: logging, flag parsing, --help) is one small library.
add_library(deformplan_tool_flags STATIC tool_flags.cc)
target_include_directories(deformplan_tool_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(deformplan_tool_flags PUBLIC gflags glog::glog PRIVATE deformplan_warnings)

# deformplan_bench's suites (tools/bench): also linked by the QCQP Google Benchmark, which
# times the same synthetic contact frames.
file(GLOB DEFORMPLAN_BENCH_SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cc)
add_library(deformplan_bench_suites STATIC ${DEFORMPLAN_BENCH_SUITE_SOURCES})
target_include_directories(deformplan_bench_suites PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(deformplan_bench_suites PUBLIC deformplan_solvers PRIVATE deformplan_warnings)
# --max_memory_gb, for the tools that may precompute a body.
add_library(deformplan_memory_flags STATIC memory_flags.cc)
target_link_libraries(deformplan_memory_flags PUBLIC deformplan_tool_flags
                                              PRIVATE deformplan_core_base deformplan_warnings)
# --body and --model, only for the tools that run a scene's body.
add_library(deformplan_scene_body_flags STATIC scene_body_flags.cc)
target_link_libraries(deformplan_scene_body_flags PUBLIC deformplan_solvers deformplan_memory_flags
                                                  PRIVATE deformplan_warnings)
# The flags and loading steps of the tools that work on a scene's plan (tools/scene_flags.h);
# a static library, so only the tools that use it register its flags.
add_library(deformplan_scene_flags STATIC scene_flags.cc)
target_link_libraries(deformplan_scene_flags PUBLIC deformplan_scene_body_flags gflags
                                             PRIVATE deformplan_warnings)

# deformplan_optimize's --checkpoint_every and --resume, and its SIGINT/SIGTERM stop request.
add_library(deformplan_checkpoint_flags STATIC checkpoint_flags.cc stop_signals.cc)
target_link_libraries(deformplan_checkpoint_flags PUBLIC deformplan_solvers deformplan_tool_flags
                                                  gflags PRIVATE deformplan_warnings)

file(GLOB DEFORMPLAN_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/deformplan_*.cc)
foreach(source ${DEFORMPLAN_TOOL_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE deformplan_solvers deformplan_tool_flags gflags
                                        deformplan_warnings)
endforeach()
target_link_libraries(deformplan_bench PRIVATE deformplan_bench_suites)
target_compile_definitions(deformplan_bench PRIVATE DEFORMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(deformplan_precompute PRIVATE deformplan_memory_flags)
foreach(tool deformplan_export deformplan_render)
  target_link_libraries(${tool} PRIVATE deformplan_scene_body_flags)
endforeach()
foreach(tool deformplan_optimize deformplan_simulate deformplan_stroke)
  target_link_libraries(${tool} PRIVATE deformplan_scene_flags)
endforeach()
target_link_libraries(deformplan_optimize PRIVATE deformplan_checkpoint_flags)
