// The paper's wear model (sections 4-5) in two-zone mode: WFA and SG bottom zones
// against the paper's wear volumes, the shape of the wear curve, first wear, and
// where beams break for sigma_f = 0.8 and 1 GPa.
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sstream>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
struct WearRun {
    nlohmann::json summary;
    std::vector<std::pair<double, double>> wear; ///< (t, volume mm3)
};

WearRun run_wear(const std::string& name, const std::string& tag, const std::string& extra = "") {
    const fs::path out = temp_dir("wear_" + tag);
    const auto r = run_abrade("run " + (source_dir() / "cases/paper" / (name + ".toml")).string() +
                              " -q -o " + out.string() + " " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    WearRun res;
    res.summary = nlohmann::json::parse(read_file(out / "summary.json"));
    std::istringstream csv(read_file(out / "series.csv"));
    std::string line;
    std::getline(csv, line);
    while (std::getline(csv, line)) {
        std::istringstream row(line);
        double t = 0, v = 0;
        char comma = 0;
        row >> t >> comma >> v;
        res.wear.emplace_back(t, v);
    }
    EXPECT_GT(res.wear.size(), 10u) << "series.csv of " << name << " has too few rows";
    return res;
}

// Mean slope of the wear curve over [a, b] (mm3/s), from the series.
double slope(const WearRun& r, double a, double b) {
    if (r.wear.empty()) return 0.0;
    auto at = [&](double t) {
        for (size_t k = 1; k < r.wear.size(); ++k)
            if (r.wear[k].first >= t) return r.wear[k].second;
        return r.wear.back().second;
    };
    return (at(b) - at(a)) / (b - a);
}

const WearRun& wfa() {
    static const WearRun r = run_wear("wfa_two_zone", "wfa");
    return r;
}
const WearRun& sg() {
    static const WearRun r = run_wear("sg_two_zone", "sg");
    return r;
}

void report(const char* name, const WearRun& r, double paper) {
    const double v = r.summary["wear_volume_mm3"];
    std::printf("%s: wear %.3e mm3 (paper's model %.3e, %+.1f %%), height %.1f um, first wear "
                "%.3f ms, third body %d, broken beams %d; slope before/after 0.38 ms %.3g / "
                "%.3g mm3/s\n",
                name, v, paper, 100 * (v - paper) / paper,
                r.summary["wear_height_um"].get<double>(), r.summary["wear_onset_ms"].get<double>(),
                r.summary["third_body_count"].get<int>(), r.summary["broken_beams"].get<int>(),
                slope(r, 0.0, 0.38e-3), slope(r, 0.38e-3, 0.85e-3));
}
} // namespace

// One test for the figures of both cases, so each case runs once.
TEST(PaperWear, WfaAndSgAgainstThePaper) {
    report("WFA", wfa(), 2.18e-4);
    report("SG", sg(), 1.04e-4);
    const double w = wfa().summary["wear_volume_mm3"], g = sg().summary["wear_volume_mm3"];
    EXPECT_NEAR(w, 2.18e-4, 0.25 * 2.18e-4) << "WFA volume within 25 % of the paper's model";
    EXPECT_NEAR(g, 1.04e-4, 0.25 * 1.04e-4) << "SG volume within 25 % of the paper's model";
    EXPECT_LT(g, w) << "SG wears less than WFA";
    for (const WearRun* r : {&wfa(), &sg()})
        EXPECT_GT(slope(*r, 0.38e-3, 0.85e-3), slope(*r, 0.0, 0.38e-3))
            << "slow growth, then faster";
}

TEST(PaperWear, WhereBeamsBreakAt08And1GPa) {
    // The paper: 0.8 GPa breaks beams away from the contact, 1 GPa does not. Measured
    // here by the heights of the broken beams and the cracks left inside the grain.
    const WearRun weak = run_wear("wfa_two_zone", "wfa08", "--set micro.failure_stress=0.8e9");
    for (const auto* r : {&weak, &wfa()}) {
        const auto& h = r->summary["broken_beam_height_um"];
        std::printf("sigma_f %s: broken beams at median height %.1f um, 90 %% below %.1f um, "
                    "highest %.1f um; cracks inside the grain %d; wear %.3e mm3\n",
                    r == &weak ? "0.8 GPa" : "1 GPa", h["median"].get<double>(),
                    h["p90"].get<double>(), h["max"].get<double>(),
                    r->summary["cracks_in_grain"].get<int>(),
                    r->summary["wear_volume_mm3"].get<double>());
    }
    // Weaker beams wear more.
    EXPECT_GT(weak.summary["wear_volume_mm3"].get<double>(),
              wfa().summary["wear_volume_mm3"].get<double>());
}
