// A condition written in a case file, small enough for the sanitizer build: a
// prescribed, ramped velocity and viscous damping (the heavier case-file scenes are
// in test_case_scenes.cpp).
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace abrade::test;
namespace fs = std::filesystem;

// A prescribed velocity moves its set by the integral of the ramped velocity (the
// step takes the velocity at its middle: exact for a linear ramp); viscous damping
// takes energy out and says how much.
TEST(CaseScenes, PrescribedVelocityAndDamping) {
    const fs::path dir = temp_dir("prescribed_velocity");
    write_file(dir / "case.toml", R"(
[body]
shape = "box"
size = ["20 um", "20 um", "40 um"]
element_radius = "3 um"
[effects]
list = ["beams"]
[set.foot]
region = "half_space"
point = [0.0, 0.0, "4 um"]
normal = [0.0, 0.0, -1.0]
[set.head]
region = "half_space"
point = [0.0, 0.0, "36 um"]
normal = [0.0, 0.0, 1.0]
[condition.held]
type = "fix"
set = "foot"
axes = ["x", "y", "z"]
[condition.pull]
type = "velocity"
set = "head"
velocity = [0.0, 0.0, "1e-3 m/s"]
ramp_times = [0.0, "0.5 us"]
ramp_factors = [0.0, 1.0]
[damping]
viscous = 1e6
[measure.head]
set = "head"
quantities = ["displacement", "velocity"]
[micro]
total_mass = 1e-9
[run]
t_end = "1 us"
output_interval = "0.25 us"
[output]
vtk = false
results_h5 = false
)");
    const auto r =
        run_abrade("run " + (dir / "case.toml").string() + " -q -o " + (dir / "out").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto t = csv_column(dir / "out/series.csv", "time_s");
    const auto z = csv_column(dir / "out/series.csv", "head.displacement_z_mean");
    const auto zmin = csv_column(dir / "out/series.csv", "head.displacement_z_min");
    const auto vz = csv_column(dir / "out/series.csv", "head.velocity_z_max");
    const double v = 1e-3, ramp = 0.5e-6;
    for (size_t k = 0; k < t.size(); ++k) {
        const double want = t[k] <= ramp ? 0.5 * v * t[k] * t[k] / ramp : v * (t[k] - 0.5 * ramp);
        EXPECT_NEAR(z[k], want, 1e-6 * v * t.back()) << "t = " << t[k];
        EXPECT_NEAR(zmin[k], z[k], 1e-6 * v * t.back()) << "the whole set moves together";
    }
    EXPECT_NEAR(vz.back(), v, 1e-12);
    const auto s = nlohmann::json::parse(read_file(dir / "out/summary.json"));
    EXPECT_GT(s["damping_energy_J"].get<double>(), 0.0);
    EXPECT_EQ(s["status"], "completed");
}
