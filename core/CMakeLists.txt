# core: mesh, FEM, reduced model, scene, environment, split by concern into one small library
# per sub-folder. Each folder's README.md says what it holds; the link lines below are the only
# allowed include directions inside core (test/layering_test.cc checks the #includes against
# them). Files that need TetGen end in _tetgen.cc and are built only with DEFORMPLAN_WITH_TETGEN.

# deformplan_core_add(<folder> [DEPENDS folder...] [PUBLIC target...] [PRIVATE target...])
# builds core/<folder>/*.cc into deformplan_core_<folder>.
function(deformplan_core_add folder)
  cmake_parse_arguments(ARG "" "" "DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cc)
  if(NOT DEFORMPLAN_WITH_TETGEN)
    list(FILTER sources EXCLUDE REGEX "_tetgen\\.cc$")
  endif()
  set(target deformplan_core_${folder})
  set(deps)
  foreach(dep ${ARG_DEPENDS})
    list(APPEND deps deformplan_core_${dep})
  endforeach()
  add_library(${target} ${sources})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target}
    PUBLIC Eigen3::Eigen glog::glog ${deps} ${ARG_PUBLIC}
    PRIVATE deformplan_warnings ${ARG_PRIVATE})
  list(JOIN ARG_DEPENDS " " allowed)
  set_property(GLOBAL APPEND PROPERTY DEFORMPLAN_CORE_LAYERS "${folder}: ${allowed}")
endfunction()

set(DEFORMPLAN_SPD_SOLVER_DEPS)
if(TARGET SuiteSparse::CHOLMOD)
  set(DEFORMPLAN_SPD_SOLVER_DEPS SuiteSparse::CHOLMOD)
endif()

deformplan_core_add(base)
deformplan_core_add(math DEPENDS base PRIVATE ${DEFORMPLAN_SPD_SOLVER_DEPS})
deformplan_core_add(control)
deformplan_core_add(plot DEPENDS base)
deformplan_core_add(mesh DEPENDS base math PUBLIC TBB::tbb PRIVATE assimp::assimp)
deformplan_core_add(fem DEPENDS base math mesh PUBLIC TBB::tbb Spectra::Spectra)
deformplan_core_add(model DEPENDS base math fem PUBLIC TBB::tbb)
deformplan_core_add(world DEPENDS base math mesh model PUBLIC TBB::tbb Embree::embree)
deformplan_core_add(cubature DEPENDS base math fem model world PUBLIC TBB::tbb)
deformplan_core_add(body DEPENDS base math mesh fem model cubature PRIVATE nlohmann_json::nlohmann_json)
deformplan_core_add(scene DEPENDS base math mesh fem world PUBLIC nlohmann_json::nlohmann_json)
deformplan_core_add(render DEPENDS base mesh world PUBLIC TBB::tbb PRIVATE PNG::PNG)
deformplan_core_add(export DEPENDS base mesh model world body
                    PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
deformplan_core_add(study DEPENDS base scene)

if(TARGET SuiteSparse::CHOLMOD)
  target_compile_definitions(deformplan_core_math PRIVATE DEFORMPLAN_HAVE_CHOLMOD)
endif()
if(DEFORMPLAN_WITH_TETGEN)
  target_link_libraries(deformplan_core_mesh PRIVATE TetGen::tet)
  target_compile_definitions(deformplan_core_mesh PUBLIC DEFORMPLAN_WITH_TETGEN)
endif()

# The whole of core, for residuals/ and the tools.
add_library(deformplan_core INTERFACE)
target_link_libraries(deformplan_core INTERFACE
  deformplan_core_base deformplan_core_math deformplan_core_control deformplan_core_mesh
  deformplan_core_fem deformplan_core_model deformplan_core_world deformplan_core_cubature
  deformplan_core_body deformplan_core_scene deformplan_core_export
  deformplan_core_render deformplan_core_plot deformplan_core_study)

# The allowed include directions, written for test/layering_test.cc: one line per layer,
# "<folder>: <folders it may include>". Top-level folders first, then core's sub-folders.
get_property(_core_layers GLOBAL PROPERTY DEFORMPLAN_CORE_LAYERS)
set(_layers "tools: solvers residuals core\nsolvers: residuals core\nresiduals: core\n")
foreach(_layer ${_core_layers})
  string(APPEND _layers "core/${_layer}\n")
endforeach()
file(WRITE ${PROJECT_BINARY_DIR}/layers.txt "${_layers}")
