add_library(abrade_mechanics
  cohesive_beams.cpp
  element_state.cpp
  energy_watch.cpp
  damping.cpp
  escape_guard.cpp
  set_loads.cpp
  load_shares.cpp
  pair_friction_lanes.cpp
  servo_descent.cpp
  integrator.cpp
  wear_contacts.cpp
  tensile_calibration.cpp
  time_step.cpp
)
target_link_libraries(abrade_mechanics PUBLIC abrade_core)
abrade_use_pch(abrade_mechanics)
