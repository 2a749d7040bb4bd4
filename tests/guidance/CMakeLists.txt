standoff_test(guidance_nmpc_objective_test SOURCES nmpc_objective_test.cpp LIBS guidance)
standoff_test(guidance_nmpc_controller_test SOURCES nmpc_controller_test.cpp
              partner_prediction_test.cpp LIBS guidance)
standoff_test(guidance_riccati_test SOURCES riccati_step_test.cpp riccati_solver_test.cpp
              LIBS guidance)
standoff_test(guidance_levenberg_marquardt_test SOURCES levenberg_marquardt_test.cpp LIBS guidance)
standoff_test(guidance_nmpc_allocation_test SOURCES nmpc_allocation_test.cpp LIBS guidance)
standoff_test(guidance_lvfg_test SOURCES lvfg_test.cpp LIBS guidance)
standoff_test(guidance_uav_model_test SOURCES uav_model_test.cpp LIBS guidance)
standoff_test(guidance_closed_loop_test SOURCES closed_loop_test.cpp excursion_test.cpp
              closed_loop_wind_test.cpp closed_loop_harness.cpp
              LIBS guidance)
standoff_test(guidance_section_options_test SOURCES section_options_test.cpp LIBS guidance)
standoff_test(guidance_wind_test SOURCES wind_test.cpp dryden_test.cpp wind_estimator_test.cpp
              LIBS guidance)
