#pragma once
// A small coupled case that breaks beams and tears elements off within 0.1 ms:
// 290 elements, heat through a patch, strength lost above 100 C. run.dt is set so
// that 0.1 ms is 50 steps, a whole number of coupling intervals (10 steps).
#include <string>

namespace abrade::test {

inline std::string small_coupled_case(const std::string& name) {
    return R"([case]
name = ")" +
           name + R"("
[body]
shape = "cap"
diameter = "100 um"
top_radius = "40 um"
element_radius = "3 um"
[effects]
list = ["beams", "failure", "plane_contact", "friction", "pair_contact", "adhesion", "load",
        "conduction", "convection", "flux", "temperature_stiffness", "temperature_strength"]
[thermal]
flux = 3e8
flux_region = "patch"
flux_radius = "15 um"
[micro]
failure_stress_temperatures = [20.0, 99.9, 100.0, 650.0]
failure_stress_values = [inf, inf, 1e8, 1e8]
[run]
dt = 2e-6
t_end = "0.2 ms"
output_interval = "0.05 ms"
)";
}

} // namespace abrade::test
