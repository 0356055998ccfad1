add_library(abrade_coupling beam_temperature.cpp calibrate_case.cpp checkpoint.cpp effect_builders.cpp effect_docs.cpp
                            effect_registry.cpp fit_key.cpp heat_stage.cpp
                            mechanics_stage.cpp run_case.cpp scene_builder.cpp scene_loop.cpp
                            scene_output.cpp set_conditions.cpp set_measures.cpp
                            wear_measures.cpp workpieces.cpp)
target_link_libraries(abrade_coupling PUBLIC abrade_core abrade_viz abrade_mechanics abrade_thermal
                                             nlohmann_json::nlohmann_json)

add_executable(abrade main.cpp)
target_link_libraries(abrade PRIVATE abrade_coupling CLI11::CLI11)
abrade_use_pch(abrade_coupling abrade)
