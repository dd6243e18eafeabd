# One gtest executable per source folder: test/<folder>/<unit>_test.cc tests <folder>/<unit>.{h,cc}
# and is linked into <folder>'s binary (core's sub-folders each have their own, e.g.
# core_mesh_tests); gtest_discover_tests lists every case to ctest as <folder>/<Suite>.<Case>.
include(GoogleTest)
add_library(deformplan_test_main STATIC test_main.cc)
target_link_libraries(deformplan_test_main PUBLIC GTest::gtest GTest::gmock glog::glog)

# Test data: assimp-testmodels' folder and the project's own source tree.
set(DEFORMPLAN_ASSIMP_MODELS "/usr/share/assimp/models" CACHE PATH "assimp-testmodels folder")

# Tests named *_ipopt_test.cc compare against Ipopt (test-only dependency, pkg-config `ipopt`);
# they are skipped when Ipopt is not installed.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(NOT TARGET PkgConfig::IPOPT)
  message(STATUS "deformplan: Ipopt not found; skipping the *_ipopt_test.cc reference tests")
endif()

# deformplan_add_tests(<folder relative to test/> <libraries...>)
function(deformplan_add_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT TARGET PkgConfig::IPOPT)
    list(FILTER sources EXCLUDE REGEX "_ipopt_test\\.cc$")
  endif()
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" target "${folder}_tests")
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE deformplan_test_main ${ARGN} deformplan_warnings)
  if(TARGET PkgConfig::IPOPT AND sources MATCHES "_ipopt_test\\.cc")
    target_link_libraries(${target} PRIVATE PkgConfig::IPOPT)
  endif()
  target_compile_definitions(${target} PRIVATE
    DEFORMPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEFORMPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}"
    DEFORMPLAN_ASSIMP_MODELS="${DEFORMPLAN_ASSIMP_MODELS}")
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${folder}/"
                       PROPERTIES TIMEOUT 600)
endfunction()

# Core's tests link the whole of core (fixtures in test/testing/ build bodies end to end) and
# Ceres, which the derivative checker of test/testing/ uses.
foreach(folder base math control mesh fem model world cubature body scene export render plot study)
  deformplan_add_tests(core/${folder} deformplan_core Ceres::ceres)
endforeach()
# fluid_drag_test checks the drag's Jacobians with Ceres' cost-function fixture
# (test/testing/generalized_force_cost.h).
target_link_libraries(core_world_tests PRIVATE Ceres::ceres)
deformplan_add_tests(residuals deformplan_residuals)
deformplan_add_tests(solvers deformplan_solvers)
deformplan_add_tests(tools deformplan_solvers)
deformplan_add_tests(layering deformplan_core_base)
