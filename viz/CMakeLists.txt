add_library(abrade_viz
  body_file.cpp
  h5_handle.cpp
  h5_state.cpp
  results_file.cpp
  vtk_series.cpp
)
target_link_libraries(abrade_viz PUBLIC abrade_core hdf5::hdf5 PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS abrade_viz MODULES ${VTK_LIBRARIES})
abrade_use_pch(abrade_viz)
