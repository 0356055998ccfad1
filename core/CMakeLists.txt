add_library(abrade_core
  case_file.cpp
  case_keys.cpp
  case_keys_scene.cpp
  named_sets.cpp
  neighbour_grid.cpp
  packing.cpp
  shape.cpp
  body_builder.cpp
  case_sets.cpp
  progress.cpp
  state_io.cpp
  stop_signal.cpp
  thread_pilot.cpp
  thread_shares.cpp
)
target_link_libraries(abrade_core PUBLIC abrade_options Eigen3::Eigen OpenMP::OpenMP_CXX
                                  PRIVATE toml11::toml11)
abrade_use_pch(abrade_core)
