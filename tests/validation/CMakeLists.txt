abrade_test(validation_body validation SOURCES test_paper_body.cpp
            LIBS abrade_viz nlohmann_json::nlohmann_json ${VTK_LIBRARIES} TIMEOUT 900)
vtk_module_autoinit(TARGETS validation_body MODULES ${VTK_LIBRARIES})
add_dependencies(validation_body abrade)
abrade_test(validation_thermal validation SOURCES test_paper_thermal.cpp
            LIBS abrade_thermal nlohmann_json::nlohmann_json TIMEOUT 900)
add_dependencies(validation_thermal abrade)
abrade_test(validation_wear validation SOURCES test_paper_wear.cpp
            LIBS nlohmann_json::nlohmann_json TIMEOUT 900)
add_dependencies(validation_wear abrade)
abrade_test(validation_bridge validation SOURCES test_bridge.cpp
            LIBS nlohmann_json::nlohmann_json TIMEOUT 1200)
add_dependencies(validation_bridge abrade)
abrade_test(validation_main_job validation SOURCES test_main_job.cpp
            LIBS nlohmann_json::nlohmann_json TIMEOUT 900 COST 500)
add_dependencies(validation_main_job abrade)
# Issue 18's mass-scaling target, two main-job runs of about 7 minutes on one thread:
# behind the label `study`, which CI skips (README).
abrade_test(validation_mass_scaling study SOURCES test_mass_scaling.cpp
            LIBS nlohmann_json::nlohmann_json TIMEOUT 1800)
add_dependencies(validation_mass_scaling abrade)
# Issue 19's prediction, each scene's two grains at once (half spheres about 40 minutes,
# bottom zones about 8): label study too.
abrade_test(validation_prediction study SOURCES test_prediction.cpp
            LIBS nlohmann_json::nlohmann_json TIMEOUT 5400)
add_dependencies(validation_prediction abrade)
