// A time step far above the critical one is caught: exit code 3 with the element
// and the time where the energy grew, never silent garbage.
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

using namespace abrade::test;

TEST(Stability, StepAboveCriticalStopsWithDiagnosis) {
    const auto out = temp_dir("unstable");
    const auto r =
        run_abrade("run " + (source_dir() / "cases/stability/step_above_critical.toml").string() +
                   " -q -o " + out.string());
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("above the critical estimate"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("unstable integration"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("fastest element"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("at t = "), std::string::npos) << r.output;
    // What was written so far stays readable.
    EXPECT_NE(read_file(out / "series.csv").find("time_s,wear_volume_mm3"), std::string::npos);
}
