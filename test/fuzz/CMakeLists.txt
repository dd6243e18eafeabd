# One fuzz target per reader of user files: test/fuzz/<name>_fuzzer.cc defines
# LLVMFuzzerTestOneInput over that reader's entry point. With DEFORMPLAN_FUZZ (clang) they
# link libFuzzer (tools/fuzz.sh runs them); otherwise replay_main.cc drives them over
# test/fuzz/corpus/<name>/, and ctest runs that replay, so CI exercises every corpus file.
if(DEFORMPLAN_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DEFORMPLAN_FUZZ needs clang (CXX=clang++; tools/fuzz.sh)")
endif()
if(NOT DEFORMPLAN_FUZZ AND NOT DEFORMPLAN_BUILD_TESTS)
  return()
endif()
if(NOT DEFORMPLAN_FUZZ)
  add_library(deformplan_fuzz_replay STATIC replay_main.cc)
endif()

# deformplan_add_fuzzer(<name> <libraries...>)
function(deformplan_add_fuzzer name)
  add_executable(${name}_fuzzer ${name}_fuzzer.cc)
  target_link_libraries(${name}_fuzzer PRIVATE ${ARGN} deformplan_warnings)
  target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})  # test/testing/
  if(DEFORMPLAN_FUZZ)
    target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(${name}_fuzzer PRIVATE deformplan_fuzz_replay)
    add_test(NAME fuzz/${name}_corpus
             COMMAND ${name}_fuzzer ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz/${name}_corpus PROPERTIES TIMEOUT 120)
  endif()
endfunction()

deformplan_add_fuzzer(scene deformplan_core_scene)
deformplan_add_fuzzer(body deformplan_core_body)
deformplan_add_fuzzer(controller deformplan_solvers)
deformplan_add_fuzzer(trajectory deformplan_solvers)
deformplan_add_fuzzer(checkpoint deformplan_solvers)
deformplan_add_fuzzer(mesh deformplan_core_mesh)
