# One gtest executable per test file; test/<folder>/<unit>_test.cc tests <folder>/<unit>.{h,cc}.
include(GoogleTest)
add_library(deformplan_test_main STATIC test_main.cc)
target_link_libraries(deformplan_test_main PUBLIC GTest::gtest GTest::gmock glog::glog)

# Test data: assimp-testmodels' folder and the project's own source tree.
set(DEFORMPLAN_ASSIMP_MODELS "/usr/share/assimp/models" CACHE PATH "assimp-testmodels folder")

function(add_project_test source)
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(dir ${source} DIRECTORY)
  get_filename_component(folder ${dir} NAME)
  set(target ${folder}_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE deformplan_test_main deformplan_solvers deformplan_warnings)
  target_compile_definitions(${target} PRIVATE
    DEFORMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEFORMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}"
    DEFORMPLAN_ASSIMP_MODELS="${DEFORMPLAN_ASSIMP_MODELS}")
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${folder}/" PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB DEFORMPLAN_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/residuals/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/solvers/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/tools/*_test.cc)
# Tests named *_ipopt_test.cc compare against Ipopt (test-only dependency, pkg-config `ipopt`);
# they are skipped when Ipopt is not installed.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(NOT TARGET PkgConfig::IPOPT)
  message(STATUS "deformplan: Ipopt not found; skipping the *_ipopt_test.cc reference tests")
  list(FILTER DEFORMPLAN_TEST_SOURCES EXCLUDE REGEX "_ipopt_test\\.cc$")
endif()
foreach(source ${DEFORMPLAN_TEST_SOURCES})
  add_project_test(${source})
  if(source MATCHES "_ipopt_test\\.cc$")
    get_filename_component(name ${source} NAME_WE)
    get_filename_component(dir ${source} DIRECTORY)
    get_filename_component(folder ${dir} NAME)
    target_link_libraries(${folder}_${name} PRIVATE PkgConfig::IPOPT)
  endif()
endforeach()
