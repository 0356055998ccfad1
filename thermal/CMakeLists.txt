add_library(abrade_thermal
  conduction_calibration.cpp
  cvode_solver.cpp
  explicit_solver.cpp
  imposed_flux.cpp
  property_table.cpp
  thermal_network.cpp
)
target_link_libraries(abrade_thermal PUBLIC abrade_core PRIVATE abrade_sundials)
abrade_use_pch(abrade_thermal)
