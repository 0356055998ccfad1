// Same answer on any thread count: force and heat sums are gathered per element in
// a fixed order, so a coupled run on one and on two threads writes identical
// results (the VTK files, raw binary, compared byte for byte).
#include "tests/cli/small_coupled_case.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace abrade::test;
namespace fs = std::filesystem;

TEST(Determinism, OneAndTwoThreadsGiveIdenticalResults) {
    const fs::path dir = temp_dir("threads");
    write_file(dir / "case.toml", small_coupled_case("threads"));
    // One thread; two on every step; two with the thread pilot switching between one
    // and two every 7 steps, whatever the timings (core/thread_pilot.hpp).
    const std::pair<const char*, std::string> runs[] = {
        {"1", "OMP_NUM_THREADS=1 "},
        {"2", "OMP_NUM_THREADS=2 "},
        {"switching", "OMP_NUM_THREADS=2 ABRADE_TEST_SWITCH_THREADS=7 "}};
    for (const auto& [name, env] : runs) {
        const auto r = run_command(env + ABRADE_EXE + " run " + (dir / "case.toml").string() +
                                   " -q -o " + (dir / name).string() +
                                   (std::string(name) == "2" ? " --set run.threads=all" : ""));
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    for (const char* other_run : {"2", "switching"}) {
        int compared = 0;
        for (const auto& entry : fs::directory_iterator(dir / "1/vtk")) {
            const fs::path other = dir / other_run / "vtk" / entry.path().filename();
            ASSERT_TRUE(fs::exists(other)) << other;
            EXPECT_EQ(read_file(entry.path()), read_file(other))
                << other_run << ": " << entry.path().filename();
            ++compared;
        }
        EXPECT_GE(compared, 10);
        EXPECT_EQ(read_file(dir / "1/series.csv"), read_file(dir / other_run / "series.csv"))
            << other_run;
    }
    // The run did something: beams broke and elements tore off.
    const auto s = nlohmann::json::parse(read_file(dir / "1/summary.json"));
    EXPECT_GT(s["broken_beams"].get<int>(), 0);
    EXPECT_GT(s["third_body_count"].get<int>(), 0);
    // Every count in use, the switching run on both.
    EXPECT_EQ(nlohmann::json::parse(read_file(dir / "2/summary.json")).count("thread_steps"), 0u);
    const auto sw = nlohmann::json::parse(read_file(dir / "switching/summary.json"));
    ASSERT_EQ(sw["thread_steps"].size(), 2u);
    EXPECT_GT(sw["thread_steps"][0].get<long>(), 0);
    EXPECT_GT(sw["thread_steps"][1].get<long>(), 0);
    EXPECT_GT(sw["thread_switches"].get<long>(), 10);
}

// A scene with beams, contacts, damping and the servo takes its damping and second
// kick inside the contact kernel's region (three parallel regions a step instead of
// five): the main job, cut to 0.02 ms of contact at its own density, writes the same
// series by that step as by the general one, on two threads.
TEST(Determinism, FoldedStepMatchesTheGeneralStep) {
    const fs::path dir = temp_dir("folded");
    const std::string run =
        std::string(ABRADE_EXE) + " run " +
        (source_dir() / "cases/grain_coupled_wfa.toml").string() +
        " -q --set output.vtk=false --set run.threads=all --set run.t_end=0.02e-3"
        " --set micro.contact_time=0.85e-3 -o ";
    for (const char* general : {"0", "1"}) {
        const auto r =
            run_command("OMP_NUM_THREADS=2 ABRADE_TEST_GENERAL_STEP=" + std::string(general) + " " +
                        run + (dir / general).string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    EXPECT_EQ(read_file(dir / "0/series.csv"), read_file(dir / "1/series.csv"));
    const auto a = nlohmann::json::parse(read_file(dir / "0/summary.json"));
    const auto b = nlohmann::json::parse(read_file(dir / "1/summary.json"));
    EXPECT_EQ(a["damping_energy_J"].get<double>(), b["damping_energy_J"].get<double>());
    EXPECT_GT(a["broken_beams"].get<int>(), 0); // the contact did something
}
