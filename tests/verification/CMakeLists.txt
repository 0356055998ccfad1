abrade_test(verification_beams verification SOURCES test_beam_closed_form.cpp test_pair_friction.cpp
            test_dynamics_conservation.cpp test_tensile_calibration.cpp LIBS abrade_mechanics)
abrade_test(verification_heat verification SOURCES test_heat_closed_form.cpp LIBS abrade_thermal)
# Bulk conduction bars (~8,000 elements each): 20 s a test in the main build, most of it
# their packing, too slow under the sanitizers, so the sanitizer build leaves them out
# (the conduction test itself runs there on small bars, in verification_heat).
if(NOT ABRADE_SANITIZE)
  abrade_test(verification_heat_bars verification SOURCES test_thermal_calibration.cpp
              LIBS abrade_thermal)
endif()
# Case-file scenes: the cantilever, the held sphere and the bulk of the heat bar take
# minutes under the sanitizers, so that build runs only the small condition test.
if(NOT ABRADE_SANITIZE)
  abrade_test(verification_case_scenes verification SOURCES test_case_scenes.cpp test_cut_sink.cpp
              LIBS abrade_core abrade_mechanics abrade_thermal)
  add_dependencies(verification_case_scenes abrade)
endif()
abrade_test(verification_case_conditions verification SOURCES test_case_conditions.cpp
            LIBS nlohmann_json::nlohmann_json)
add_dependencies(verification_case_conditions abrade)
abrade_test(verification_physical_scene verification SOURCES test_physical_scene.cpp
            LIBS nlohmann_json::nlohmann_json)
add_dependencies(verification_physical_scene abrade)
abrade_test(verification_thermal_expansion verification SOURCES test_thermal_expansion.cpp
            LIBS abrade_core)
add_dependencies(verification_thermal_expansion abrade)
if(NOT ABRADE_SANITIZE)
  abrade_test(verification_heated_face verification SOURCES test_heated_face.cpp LIBS abrade_core)
  add_dependencies(verification_heated_face abrade)
endif()
# Strength tests to failure as cases (tension, and its calibration); minutes under the
# sanitizers, so that build leaves them out.
if(NOT ABRADE_SANITIZE)
  abrade_test(verification_strength verification SOURCES test_strength.cpp
              LIBS nlohmann_json::nlohmann_json COST 100)
  add_dependencies(verification_strength abrade)
endif()
