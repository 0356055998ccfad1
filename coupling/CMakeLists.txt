add_library(abrade_coupling fit_key.cpp run_case.cpp thermal_scene.cpp wear_checkpoint.cpp
                            wear_scene.cpp)
target_link_libraries(abrade_coupling PUBLIC abrade_core abrade_viz abrade_mechanics abrade_thermal
                                             nlohmann_json::nlohmann_json)

add_executable(abrade main.cpp)
target_link_libraries(abrade PRIVATE abrade_coupling CLI11::CLI11)
