// The bottom zone's cut as a sink into the rest of the grain (issues 18, 19): the
// constriction conductance of a disc on a half-space, h = 4 K / (pi a), on the cut of
// the bottom zone heated at its tip, against the whole half sphere under the same heat
// (cases/verification/cut_sink.toml, cut_sink_half_sphere.toml), and against the cut
// left adiabatic (effect cut_sink left out), as every bottom-zone case had it.
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {

// The layer 30-42 um above the tip (under the cut), its mean temperature's rise over
// 20 C at every output.
std::vector<double> layer_rise(const std::string& case_name, const std::string& tag,
                               const std::string& extra = "") {
    const fs::path file = source_dir() / "cases/verification" / (case_name + ".toml");
    const fs::path out = temp_dir(tag);
    const auto r = run_abrade("run " + file.string() + " -q -o " + out.string() + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::vector<double> v = csv_column(out / "series.csv", "layer.temperature_mean_C");
    for (double& t : v)
        t -= 20.0;
    return v;
}

double mean(const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

} // namespace

TEST(CutSink, BottomZoneCutMatchesTheHalfSphere) {
    const std::vector<double> sink = layer_rise("cut_sink", "cut_sink");
    const std::vector<double> whole = layer_rise("cut_sink_half_sphere", "cut_sink_whole");
    const std::vector<double> adiabatic =
        layer_rise("cut_sink", "cut_adiabatic",
                   " --set 'effects.list=[\"conduction\",\"flux\",\"convection\"]'");
    ASSERT_EQ(sink.size(), whole.size());
    ASSERT_EQ(adiabatic.size(), whole.size());
    ASSERT_GT(whole.back(), 10.0);
    std::printf("layer 30-42 um above the tip, rise over 20 C at 0.85 ms / mean over the run: "
                "half sphere %.2f / %.2f K, bottom zone with the cut's sink %.2f / %.2f K "
                "(%+.1f %% / %+.1f %%), cut adiabatic %.2f / %.2f K (%+.1f %% / %+.1f %%)\n",
                whole.back(), mean(whole), sink.back(), mean(sink),
                100 * (sink.back() / whole.back() - 1), 100 * (mean(sink) / mean(whole) - 1),
                adiabatic.back(), mean(adiabatic), 100 * (adiabatic.back() / whole.back() - 1),
                100 * (mean(adiabatic) / mean(whole) - 1));
    // The steady conductance holds the end within a few per cent; early
    // the half sphere's layer lags (its mean over the run +19 %).
    EXPECT_NEAR(sink.back(), whole.back(), 0.05 * whole.back());
    EXPECT_NEAR(mean(sink), mean(whole), 0.25 * mean(whole));
    // The adiabatic cut keeps the heat: four times the half sphere's rise at the end.
    EXPECT_GT(adiabatic.back(), 3.0 * whole.back());
}
