# solvers: QCQP, DMP fit, LM, L-BFGS, hybrid loop (depends on residuals and core).
file(GLOB DEFORMPLAN_SOLVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(DEFORMPLAN_SOLVERS_SOURCES)
  add_library(deformplan_solvers ${DEFORMPLAN_SOLVERS_SOURCES})
  target_link_libraries(deformplan_solvers PUBLIC deformplan_residuals PRIVATE deformplan_warnings)
else()
  add_library(deformplan_solvers INTERFACE)
  target_link_libraries(deformplan_solvers INTERFACE deformplan_residuals)
endif()

# The report page's player: three.js and tools/report/viewer.js bundled by `npm run build` in
# tools/report (tools/install_deps.sh runs it). report.html inlines this file.
set(DEFORMPLAN_REPORT_VIEWER_JS "${PROJECT_SOURCE_DIR}/tools/report/dist/report_viewer.js"
    CACHE FILEPATH "The bundled report player (tools/report/dist/report_viewer.js)")
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/plan_export.cc APPEND PROPERTY
             COMPILE_DEFINITIONS DEFORMPLAN_REPORT_VIEWER_JS="${DEFORMPLAN_REPORT_VIEWER_JS}")
