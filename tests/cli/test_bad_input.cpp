// Every malformed case in tests/data/bad_cases gives exit code 2, a message naming
// the file and the line its header expects, and writes nothing.
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <regex>

using namespace abrade::test;
namespace fs = std::filesystem;

namespace {
struct Expectation {
    int line = 0;
    std::string message;
    bool needs_body = false; ///< '# needs-body': only a run (which packs) can see it
};
Expectation expectation_of(const fs::path& file) {
    Expectation e;
    std::istringstream in(read_file(file));
    std::string l;
    while (std::getline(in, l)) {
        if (l.rfind("# expect-line: ", 0) == 0) e.line = std::stoi(l.substr(15));
        if (l.rfind("# expect: ", 0) == 0) e.message = l.substr(10);
        if (l.rfind("# needs-body", 0) == 0) e.needs_body = true;
    }
    return e;
}
std::vector<fs::path> bad_cases() {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(source_dir() / "tests/data/bad_cases"))
        if (entry.path().extension() == ".toml") out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}
} // namespace

class BadCase : public ::testing::TestWithParam<fs::path> {};

TEST_P(BadCase, ExitTwoWithFileLineAndNothingWritten) {
    const fs::path file = GetParam();
    const Expectation want = expectation_of(file);
    ASSERT_GT(want.line, 0) << "bad case without '# expect-line:' header";
    ASSERT_FALSE(want.message.empty()) << "bad case without '# expect:' header";
    const fs::path out = temp_dir("bad_" + file.stem().string()) / "out";
    for (const std::string verb : {"check", "run"}) {
        if (verb == "check" && want.needs_body) {
            EXPECT_EQ(run_abrade("check " + file.string()).exit_code, 0);
            continue;
        }
        const auto r = run_abrade(verb + " " + file.string() +
                                  (verb == "run" ? " -q -o " + out.string() : ""));
        EXPECT_EQ(r.exit_code, 2) << r.output;
        const std::string where = file.string() + ":" + std::to_string(want.line) + ":";
        EXPECT_NE(r.output.find(where), std::string::npos)
            << verb << ": expected '" << where << "' in:\n"
            << r.output;
        EXPECT_NE(r.output.find(want.message), std::string::npos)
            << verb << ": expected '" << want.message << "' in:\n"
            << r.output;
    }
    EXPECT_FALSE(fs::exists(out)) << "bad input created the output directory";
}

INSTANTIATE_TEST_SUITE_P(AllBadCases, BadCase, ::testing::ValuesIn(bad_cases()),
                         [](const auto& param_info) { return param_info.param.stem().string(); });

TEST(BadInput, AtLeastTwentyCases) {
    EXPECT_GE(bad_cases().size(), 20u);
}

TEST(BadInput, EarlierResultsStayUntouched) {
    const fs::path out = temp_dir("bad_keeps_results");
    write_file(out / "summary.json", "{\"earlier\": true}\n");
    const fs::path bad = source_dir() / "tests/data/bad_cases/unknown_key.toml";
    const auto r = run_abrade("run " + bad.string() + " -q -o " + out.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(read_file(out / "summary.json"), "{\"earlier\": true}\n");
}

TEST(BadInput, UnwritableOutputDirectory) {
    // /proc refuses new files even to root; a path through a regular file is no folder.
    const fs::path ok = source_dir() / "tests/data/good_small.toml";
    const auto r = run_abrade("run " + ok.string() + " -q -o /proc/abrade_cannot_write_here");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("cannot be written"), std::string::npos) << r.output;
    const fs::path file = temp_dir("unwritable") / "plain_file";
    write_file(file, "x");
    const auto r2 = run_abrade("run " + ok.string() + " -q -o " + (file / "sub").string());
    EXPECT_EQ(r2.exit_code, 2) << r2.output;
    EXPECT_NE(r2.output.find("cannot be written"), std::string::npos) << r2.output;
}

TEST(BadInput, MissingCaseFile) {
    const auto r = run_abrade("check /nonexistent/case.toml");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("cannot open the case file"), std::string::npos) << r.output;
}

TEST(BadInput, BadOverride) {
    const fs::path ok = source_dir() / "cases/paper/half_sphere_body.toml";
    const auto r = run_abrade("check " + ok.string() + " --set body.dispersion=1.5");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    // The override is named whole, without the line of the one-line document it
    // becomes.
    EXPECT_NE(r.output.find("--set body.dispersion=1.5: key 'body.dispersion'"), std::string::npos)
        << r.output;
    // A value of the wrong type is quoted back.
    const auto r2 = run_abrade("check " + ok.string() + " --set body.seed=1.5");
    EXPECT_EQ(r2.exit_code, 2) << r2.output;
    EXPECT_NE(r2.output.find("expected an integer, got 1.5"), std::string::npos) << r2.output;
}

// A body past the machine's free memory is refused before the packing (the kernel
// would kill the run once it is full), at the key that sets its size; the free memory
// faked by the test hook ABRADE_TEST_MEMORY_AVAILABLE (bytes).
TEST(BadInput, ABodyPastTheFreeMemoryIsRefusedBeforeThePacking) {
    const fs::path dir = temp_dir("memory");
    const fs::path c = dir / "big.toml";
    write_file(c, "[body]\nshape = \"box\"\nsize = [\"300 um\", \"300 um\", \"300 um\"]\n"
                  "element_count = 100000\n[effects]\nlist = [\"beams\"]\n[run]\nt_end = 1e-9\n");
    const std::string exe = std::string(" ") + ABRADE_EXE + " ";
    const auto small = run_command("ABRADE_TEST_MEMORY_AVAILABLE=1e8" + exe + "run " + c.string() +
                                   " -q -o " + (dir / "out").string());
    EXPECT_EQ(small.exit_code, 2) << small.output;
    EXPECT_NE(small.output.find("big.toml:4: key 'body.element_count': the body's 100000 elements "
                                "would need about 0.28 GB of memory"),
              std::string::npos)
        << small.output;
    EXPECT_NE(small.output.find("more than the 0.1 GB this machine has free"), std::string::npos)
        << small.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << "the run began";
    // By radius: the count it gives is what is weighed.
    const fs::path by_r = dir / "by_radius.toml";
    write_file(by_r, "[body]\nshape = \"box\"\nsize = [\"300 um\", \"300 um\", \"300 um\"]\n"
                     "element_radius = \"2 um\"\n[effects]\nlist = [\"beams\"]\n[run]\n"
                     "t_end = 1e-9\n");
    const auto by_radius =
        run_command("ABRADE_TEST_MEMORY_AVAILABLE=1e8" + exe + "check " + by_r.string());
    EXPECT_EQ(by_radius.exit_code, 2) << by_radius.output;
    EXPECT_NE(by_radius.output.find("key 'body.element_radius': the body's"), std::string::npos)
        << by_radius.output;
    // With the memory there, the case is fine.
    const auto enough =
        run_command("ABRADE_TEST_MEMORY_AVAILABLE=1e9" + exe + "check " + c.string());
    EXPECT_EQ(enough.exit_code, 0) << enough.output;
}
