abrade_test(unit_core unit SOURCES test_case_file.cpp test_shape.cpp test_packing.cpp
            test_neighbour_grid.cpp LIBS abrade_core)
abrade_test(unit_viz unit SOURCES test_body_file.cpp test_vtk_series.cpp
            LIBS abrade_viz ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS unit_viz MODULES ${VTK_LIBRARIES})
abrade_test(unit_thermal unit SOURCES test_property_table.cpp test_thermal_jacobian.cpp
            test_contact_radius.cpp test_explicit_solver.cpp
            LIBS abrade_thermal)
abrade_test(unit_mechanics unit SOURCES test_adhesion.cpp test_stress_envelope.cpp test_integrator.cpp test_thread_shares.cpp
            test_workpiece_planes.cpp test_servo_descent.cpp test_energy_watch.cpp
            test_escape_guard.cpp test_damping.cpp test_thread_pilot.cpp test_load_shares.cpp
            LIBS abrade_mechanics)
abrade_test(unit_coupling unit SOURCES test_contact_layer.cpp test_wear_height.cpp
            LIBS abrade_coupling)
