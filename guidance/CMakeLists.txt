# guidance: UAV model, NMPC (objective, adjoint gradient, solvers), LVFG baseline. Eigen only.
add_library(guidance STATIC
  uav_model.cpp
  nmpc_options.cpp
  prediction_model.cpp
  nmpc_objective.cpp
  nmpc_controller.cpp
  lvfg.cpp
)
target_include_directories(guidance PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(guidance PUBLIC Eigen3::Eigen)
