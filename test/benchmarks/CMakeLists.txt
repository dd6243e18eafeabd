# Google Benchmark programs, one per file: <unit>_benchmark.cc -> deformplan_<unit>_benchmark.
# Not part of ctest: heavy runs belong here, not in the test suite.
file(GLOB DEFORMPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_benchmark.cc)
foreach(source ${DEFORMPLAN_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(deformplan_${name} ${source})
  target_link_libraries(deformplan_${name} PRIVATE deformplan_solvers deformplan_bench_suites
                                                   benchmark::benchmark deformplan_warnings)
  target_compile_definitions(deformplan_${name} PRIVATE
    DEFORMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DEFORMPLAN_ASSIMP_MODELS="/usr/share/assimp/models")
endforeach()
