abrade_test(verification_beams verification SOURCES test_beam_closed_form.cpp
            test_dynamics_conservation.cpp test_tensile_calibration.cpp LIBS abrade_mechanics)
abrade_test(verification_heat verification SOURCES test_heat_closed_form.cpp LIBS abrade_thermal)
