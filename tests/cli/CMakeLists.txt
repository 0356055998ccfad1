abrade_test(cli_bad_input unit SOURCES test_bad_input.cpp)
abrade_test(cli_commands unit SOURCES test_commands.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_bad_input abrade)
add_dependencies(cli_commands abrade)
abrade_test(cli_scene_effects unit SOURCES test_scene_effects.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_scene_effects abrade)
add_test(NAME plot_script COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_script.sh
                                   $<TARGET_FILE:abrade> ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_script PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT ${ABRADE_TEST_ENV})
add_test(NAME ensemble_script COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_ensemble_script.sh
                                       $<TARGET_FILE:abrade> ${PROJECT_SOURCE_DIR})
set_tests_properties(ensemble_script PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT ${ABRADE_TEST_ENV})
abrade_test(cli_determinism unit SOURCES test_thread_determinism.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_determinism abrade)
abrade_test(cli_restart unit SOURCES test_restart.cpp
            LIBS abrade_coupling nlohmann_json::nlohmann_json)
add_dependencies(cli_restart abrade)
abrade_test(cli_results_file unit SOURCES test_results_file.cpp
            LIBS abrade_viz nlohmann_json::nlohmann_json)
add_dependencies(cli_results_file abrade)

# The accuracy study (issue 8): a small version in the suite (label bench: it
# measures what accuracy costs in time), the full one on the paper's WFA bridge
# behind the label `study` (ctest --test-dir build -L study).
add_test(NAME study_small
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/study.py
                 ${PROJECT_SOURCE_DIR}/cases/study/small_coupled.toml --small
                 --out ${CMAKE_BINARY_DIR}/study_small --abrade $<TARGET_FILE:abrade>)
set_tests_properties(study_small PROPERTIES LABELS bench TIMEOUT 600 ENVIRONMENT ${ABRADE_TEST_ENV})
add_test(NAME study_full
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/study.py
                 ${PROJECT_SOURCE_DIR}/cases/paper/wfa_bridge.toml
                 --out ${CMAKE_BINARY_DIR}/study --abrade $<TARGET_FILE:abrade>)
set_tests_properties(study_full PROPERTIES LABELS study TIMEOUT 7200)
# The same on the main job (the physical scene, about 20 minutes on 2 cores): the knobs
# its heat solver and mass scaling have, the radius knob's bodies packed in the build.
add_test(NAME study_main_job
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/study.py
                 ${PROJECT_SOURCE_DIR}/cases/grain_coupled_wfa.toml
                 --out ${CMAKE_BINARY_DIR}/study_main_job
                 --bodies ${CMAKE_BINARY_DIR}/study_main_job/bodies
                 --knobs wave,dt,interval,radius,fraction
                 --values wave=0.02,0.01,0.005,0.0025,0.00125 --values dt=0.2,0.1,0.05,0.025
                 --values interval=100,10,1 --values radius=3.5e-6,2.9003e-6,2.5e-6,2.25e-6
                 --measures wear_volume_mm3,wear_height_um,contact_layer_mean_temperature_C,contact_layer_peak_temperature_C,isotherm_200C_height_um
                 --set output.vtk=false --abrade $<TARGET_FILE:abrade>)
set_tests_properties(study_main_job PROPERTIES LABELS study TIMEOUT 7200)
