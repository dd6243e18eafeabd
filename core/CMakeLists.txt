# core: mesh, FEM, reduced model, scene, environment. Every .cc in this folder belongs to the
# library; files that need TetGen end in _tetgen.cc and are built only with DEFORMPLAN_WITH_TETGEN.
file(GLOB DEFORMPLAN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(NOT DEFORMPLAN_WITH_TETGEN)
  list(FILTER DEFORMPLAN_CORE_SOURCES EXCLUDE REGEX "_tetgen\\.cc$")
endif()
add_library(deformplan_core ${DEFORMPLAN_CORE_SOURCES})
target_include_directories(deformplan_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(deformplan_core
  PUBLIC Eigen3::Eigen glog::glog TBB::tbb
  PRIVATE deformplan_warnings assimp::assimp Embree::embree Spectra::Spectra nlohmann_json::nlohmann_json)
if(TARGET SuiteSparse::CHOLMOD)
  target_link_libraries(deformplan_core PRIVATE SuiteSparse::CHOLMOD)
  target_compile_definitions(deformplan_core PRIVATE DEFORMPLAN_HAVE_CHOLMOD)
endif()
if(DEFORMPLAN_WITH_TETGEN)
  target_link_libraries(deformplan_core PRIVATE TetGen::tet)
  target_compile_definitions(deformplan_core PUBLIC DEFORMPLAN_WITH_TETGEN)
endif()
