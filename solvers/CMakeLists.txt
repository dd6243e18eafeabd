# solvers: QCQP, DMP fit, LM, L-BFGS, hybrid loop (depends on residuals and core).
file(GLOB DEFORMPLAN_SOLVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(DEFORMPLAN_SOLVERS_SOURCES)
  add_library(deformplan_solvers ${DEFORMPLAN_SOLVERS_SOURCES})
  target_link_libraries(deformplan_solvers PUBLIC deformplan_residuals PRIVATE deformplan_warnings)
else()
  add_library(deformplan_solvers INTERFACE)
  target_link_libraries(deformplan_solvers INTERFACE deformplan_residuals)
endif()
