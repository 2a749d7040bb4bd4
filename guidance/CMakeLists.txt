# guidance: UAV model, NMPC (objective, adjoint gradient, solvers), LVFG baseline. Eigen only.
add_library(guidance STATIC
  uav_model.cpp
  nmpc_options.cpp
  prediction_model.cpp
  nmpc_objective.cpp
  riccati_step.cpp
  control_box.cpp
  levenberg_marquardt.cpp
  dense_step_model.cpp
  nmpc_controller.cpp
  lvfg.cpp
  dryden.cpp
  wind_estimator.cpp
  section_options.cpp
)
add_library(standoff::guidance ALIAS guidance)
target_include_directories(guidance PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:include/standoff>)
target_link_libraries(guidance PUBLIC Eigen3::Eigen options)
