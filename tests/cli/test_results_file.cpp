// results.h5 (issue 7): read back, its groups, units and values agree with the
// run's own summary.json and series.csv; fields a scene does not compute are absent.
#include "tests/cli/small_coupled_case.hpp"
#include "tests/test_util.hpp"
#include "viz/h5_handle.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <numeric>

using namespace abrade::test;
namespace fs = std::filesystem;
namespace h5 = abrade::viz::h5;
using abrade::viz::H5Handle;

namespace {

std::string unit_of(hid_t group, const std::string& dataset) {
    const H5Handle d(H5Dopen2(group, dataset.c_str(), H5P_DEFAULT), H5Dclose, dataset);
    return h5::get_attr_string(d, "unit");
}

double sum(const std::vector<int>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0);
}

// Column of series.csv by name.
} // namespace

TEST(ResultsFile, CoupledRunReadsBackAgainstItsSummary) {
    const fs::path dir = temp_dir("results_h5");
    write_file(dir / "case.toml", small_coupled_case("results"));
    const auto r = run_abrade("run " + (dir / "case.toml").string() + " -q -o " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto s = nlohmann::json::parse(read_file(dir / "summary.json"));

    const H5Handle f = h5::open_file((dir / "results.h5").string());
    EXPECT_EQ(h5::get_attr_string(f, "format"), "abrade-results");
    EXPECT_EQ(h5::get_attr_string(f, "iterationEncoding"), "groupBased");
    const H5Handle body = h5::open_group(f, "body");
    EXPECT_EQ(h5::read_doubles(body, "radius").size(), s["n_elements"].get<size_t>());
    EXPECT_EQ(h5::read_ints(body, "beam_ends").size(), 2 * s["n_beams"].get<size_t>());
    EXPECT_EQ(unit_of(body, "radius"), "m");
    const H5Handle sets = h5::open_group(body, "sets");
    EXPECT_EQ(h5::read_ints(sets, "pressure_surface").size(),
              s["sets"]["pressure_surface"].get<size_t>());

    // One group per output step, named by step, with its time and dt.
    const H5Handle data = h5::open_group(f, "data");
    std::vector<long> steps;
    for (const auto& name : h5::children(data))
        steps.push_back(std::stol(name));
    std::sort(steps.begin(), steps.end());
    const std::vector<double> csv_time = csv_column(dir / "series.csv", "time_s");
    ASSERT_EQ(steps.size(), csv_time.size());
    EXPECT_EQ(steps.back(), s["steps"].get<long>());
    for (size_t k = 0; k < steps.size(); ++k) {
        const H5Handle g = h5::open_group(data, std::to_string(steps[k]));
        EXPECT_NEAR(h5::get_attr(g, "time"), csv_time[k], 1e-12);
        EXPECT_EQ(h5::get_attr(g, "dt"), s["dt_s"].get<double>());
    }

    // The last step: fields with their SI units, and counts that match the summary.
    const H5Handle last = h5::open_group(data, std::to_string(steps.back()));
    const H5Handle el = h5::open_group(last, "elements");
    const H5Handle bm = h5::open_group(last, "beams");
    const std::vector<std::pair<std::string, std::string>> element_units{
        {"position", "m"},    {"velocity", "m/s"},
        {"orientation", "-"}, {"angular_velocity", "rad/s"},
        {"temperature", "K"}, {"third_body", "-"}};
    for (const auto& [name, unit] : element_units)
        EXPECT_EQ(unit_of(el, name), unit) << name;
    for (const auto& [name, unit] : std::vector<std::pair<std::string, std::string>>{
             {"von_mises", "Pa"}, {"normal_stress", "Pa"}, {"broken", "-"}, {"break_time", "s"}})
        EXPECT_EQ(unit_of(bm, name), unit) << name;
    EXPECT_EQ(h5::read_doubles(el, "position").size(), 3 * s["n_elements"].get<size_t>());
    EXPECT_EQ(sum(h5::read_ints(bm, "broken")), s["broken_beams"].get<double>());
    EXPECT_EQ(sum(h5::read_ints(el, "third_body")), s["third_body_count"].get<double>());
    ASSERT_GT(s["broken_beams"].get<int>(), 0);
    const auto temp = h5::read_doubles(el, "temperature");
    EXPECT_NEAR(*std::max_element(temp.begin(), temp.end()) - 273.15,
                csv_column(dir / "series.csv", "peak_temperature_C").back(), 1e-6);

    // The series, in SI: m^3 and K where the summary says mm3 and C.
    const H5Handle series = h5::open_group(f, "series");
    EXPECT_EQ(unit_of(series, "wear_volume"), "m^3");
    EXPECT_EQ(unit_of(series, "peak_temperature"), "K");
    EXPECT_NEAR(h5::read_doubles(series, "wear_volume").back() * 1e9,
                s["wear_volume_mm3"].get<double>(), 1e-12 * s["wear_volume_mm3"].get<double>());
    const auto peak = h5::read_doubles(series, "peak_temperature");
    EXPECT_NEAR(*std::max_element(peak.begin(), peak.end()) - 273.15,
                s["peak_temperature_C"].get<double>(), 1e-9);
    EXPECT_NEAR(h5::read_doubles(series, "isotherm_200C_height").back() * 1e6,
                s["isotherm_200C_height_um"].get<double>(), 1e-9);
    EXPECT_EQ(h5::read_doubles(series, "time").size(), steps.size());
}

TEST(ResultsFile, FieldsASceneDoesNotComputeAreAbsent) {
    const fs::path dir = temp_dir("results_absent");
    // Mechanics only: no temperature. Heat only: no motion, no beams' stress.
    write_file(dir / "mech.toml", R"([body]
shape = "cap"
diameter = "100 um"
top_radius = "40 um"
element_radius = "4 um"
[effects]
list = ["beams", "plane_contact", "load"]
[run]
t_end = "0.01 ms"
output_interval = "0.01 ms"
)");
    write_file(dir / "heat.toml", R"([body]
shape = "cap"
diameter = "100 um"
top_radius = "40 um"
element_radius = "4 um"
[effects]
list = ["conduction", "flux"]
[thermal]
flux = 1e8
[run]
t_end = "0.01 ms"
output_interval = "0.01 ms"
)");
    for (const char* which : {"mech", "heat"}) {
        const auto r = run_abrade("run " + (dir / (std::string(which) + ".toml")).string() +
                                  " -q -o " + (dir / which).string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    {
        const H5Handle f = h5::open_file((dir / "mech/results.h5").string());
        const H5Handle el = h5::open_group(f, "data/0/elements");
        EXPECT_TRUE(h5::exists(el, "velocity"));
        EXPECT_FALSE(h5::exists(el, "temperature"));
        EXPECT_FALSE(h5::exists(h5::open_group(f, "series"), "peak_temperature"));
        EXPECT_TRUE(h5::exists(h5::open_group(f, "data/0/beams"), "von_mises"));
    }
    {
        const H5Handle f = h5::open_file((dir / "heat/results.h5").string());
        const H5Handle el = h5::open_group(f, "data/1/elements");
        EXPECT_TRUE(h5::exists(el, "temperature"));
        EXPECT_FALSE(h5::exists(el, "velocity"));
        EXPECT_FALSE(h5::exists(el, "position")); // the elements do not move
        EXPECT_TRUE(h5::children(h5::open_group(f, "data/1/beams")).empty());
        EXPECT_EQ(unit_of(h5::open_group(f, "series"), "energy_in"), "J");
    }
}

TEST(ResultsFile, FixedSetHoldsItsTemperature) {
    const fs::path dir = temp_dir("results_fixed");
    write_file(dir / "case.toml", R"([body]
shape = "cap"
diameter = "100 um"
top_radius = "40 um"
element_radius = "4 um"
[effects]
list = ["conduction", "flux"]
[thermal]
flux = 1e9
flux_region = "patch"
fixed_sets = ["pressure_surface"]
[run]
t_end = "0.2 ms"
output_interval = "0.1 ms"
)");
    const auto r = run_abrade("run " + (dir / "case.toml").string() + " -q -o " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const H5Handle f = h5::open_file((dir / "results.h5").string());
    const auto temp = h5::read_doubles(f, "data/2/elements/temperature");
    const auto held = h5::read_ints(f, "body/sets/pressure_surface");
    ASSERT_FALSE(held.empty());
    for (const int i : held)
        EXPECT_DOUBLE_EQ(temp[static_cast<size_t>(i)], 293.15) << "element " << i;
    EXPECT_GT(*std::max_element(temp.begin(), temp.end()), 293.15 + 50.0);
    // The held set takes most of the heat (a cold face a few elements from the heated
    // patch); booked alongside the temperatures (CVODES quadratures), what came in is
    // what the others store plus what the held set took, within the target 1e-4
    // (measured 3.6e-6; unbooked, the error would be the held share, about 0.96).
    const auto s = nlohmann::json::parse(read_file(dir / "summary.json"));
    const double in = s["energy_in_J"], taken = s["held_heat_J"];
    EXPECT_GT(taken, 0.5 * in);
    EXPECT_LT(s["thermal_energy_balance_error"].get<double>(), 1e-4);
    std::printf("held set: in %.4g J, held %.4g J, stored %.4g J, balance %.3g\n", in, taken,
                s["enthalpy_J"].get<double>(), s["thermal_energy_balance_error"].get<double>());
}

// The element-stress criterion publishes what it reads: each element's neighbourhood
// stress (6 components, Pa) and each beam's equivalent stress. In the tension case,
// elastic at 0.3 us, the volume-weighted mean of sigma_zz over the middle half is the
// platen's stress within 1 % (measured +0.2 %; over the whole body it reads 8 % low:
// the platens' reactions act at centres inside the faces). A von Mises run has neither.
TEST(ResultsFile, ElementStressCriterionPublishesItsTensors) {
    const fs::path dir = temp_dir("results_element_stress");
    const std::string file = (source_dir() / "cases/verification/strength_tension.toml").string();
    const std::string common = " -q --set micro.failure_stress=1e12 --set run.t_end=0.3e-6"
                               " --set output.results_h5=true -o ";
    auto r = run_abrade("run " + file + common + (dir / "es").string() +
                        " --set micro.failure_criterion=element_stress");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    r = run_abrade("run " + file + common + (dir / "vm").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    {
        const H5Handle f = h5::open_file((dir / "vm/results.h5").string());
        EXPECT_FALSE(h5::exists(h5::open_group(f, "data/0/elements"), "element_stress"));
        EXPECT_FALSE(h5::exists(h5::open_group(f, "data/0/beams"), "equivalent_stress"));
    }
    const H5Handle f = h5::open_file((dir / "es/results.h5").string());
    const H5Handle data = h5::open_group(f, "data");
    std::vector<long> steps;
    for (const auto& name : h5::children(data))
        steps.push_back(std::stol(name));
    const H5Handle last =
        h5::open_group(data, std::to_string(*std::max_element(steps.begin(), steps.end())));
    const H5Handle el = h5::open_group(last, "elements");
    ASSERT_TRUE(h5::exists(el, "element_stress"));
    EXPECT_EQ(unit_of(el, "element_stress"), "Pa");
    EXPECT_TRUE(h5::exists(h5::open_group(last, "beams"), "equivalent_stress"));
    const std::vector<double> t = h5::read_doubles(el, "element_stress");
    const H5Handle body = h5::open_group(f, "body");
    const std::vector<double> radius = h5::read_doubles(body, "radius");
    const std::vector<double> x = h5::read_doubles(body, "reference_position");
    ASSERT_EQ(t.size(), 6 * radius.size());
    double weighted = 0.0, volume = 0.0;
    for (size_t i = 0; i < radius.size(); ++i)
        if (x[3 * i + 2] > 15e-6 && x[3 * i + 2] < 45e-6) {
            const double v = radius[i] * radius[i] * radius[i];
            weighted += v * t[6 * i + 2];
            volume += v;
        }
    const double platen = -csv_last(dir / "es/series.csv", "top.force_z_sum") / 3.6e-9;
    std::printf("element stress: middle's mean sigma_zz %.4g Pa, platen %.4g Pa (%+.2f %%)\n",
                weighted / volume, platen, 100 * (weighted / volume / platen - 1));
    EXPECT_NEAR(weighted / volume, platen, 0.01 * platen);
}
