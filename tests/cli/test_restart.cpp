// Checkpoint and restart (issue 7): a run of N steps and a run of N/2 steps
// restarted for N/2 more give identical results bit for bit, in the middle of a
// coupled run with broken beams and a third body; SIGTERM leaves a readable
// checkpoint and results; a checkpoint that does not fit the case is refused.
#include "tests/cli/small_coupled_case.hpp"
#include "tests/test_util.hpp"
#include "viz/h5_handle.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <map>
#include <sstream>
#include <string_view>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace abrade::test;
namespace fs = std::filesystem;
namespace h5 = abrade::viz::h5;
using abrade::viz::H5Handle;

namespace {

nlohmann::json summary(const fs::path& dir) {
    return nlohmann::json::parse(read_file(dir / "summary.json"));
}

// Every number attached to an HDF5 object (its numeric attributes), by name.
std::map<std::string, double> numeric_attributes(hid_t obj) {
    std::map<std::string, double> out;
    const int n = H5Aget_num_attrs(obj);
    EXPECT_GE(n, 0) << "not an object that holds attributes";
    for (int k = 0; k < n; ++k) {
        const hid_t a = H5Aopen_idx(obj, static_cast<unsigned>(k));
        char name[256] = {};
        H5Aget_name(a, sizeof name, name);
        const hid_t type = H5Aget_type(a);
        const std::string_view key = name;
        // Wall times (settle_wall_s) are what a run took, not its state.
        const bool wall = key.size() >= 6 && key.substr(key.size() - 6) == "wall_s";
        if (H5Tget_class(type) != H5T_STRING && !wall) {
            double v = 0.0;
            H5Aread(a, H5T_NATIVE_DOUBLE, &v);
            out[name] = v;
        }
        H5Tclose(type);
        H5Aclose(a);
    }
    return out;
}

// Every group, array and number of two checkpoints, compared exactly (each owner of
// state writes its own group, so this covers whatever an owner saves).
void expect_same_state(const fs::path& a_file, const fs::path& b_file) {
    const H5Handle a = h5::open_file(a_file.string()), b = h5::open_file(b_file.string());
    // The header's numbers sit on the root group (a file id holds no attributes).
    const auto header = numeric_attributes(h5::open_group(a, "/"));
    EXPECT_EQ(header, numeric_attributes(h5::open_group(b, "/")));
    EXPECT_TRUE(header.count("step") && header.count("time") && header.count("dt"));
    const auto groups = h5::children(a);
    EXPECT_EQ(groups, h5::children(b));
    EXPECT_GE(groups.size(), 6u)
        << "elements, beams, contacts, energy, escape, wear, thermal, output";
    for (const std::string& g : groups) {
        SCOPED_TRACE(g);
        const H5Handle ga = h5::open_group(a, g), gb = h5::open_group(b, g);
        EXPECT_EQ(numeric_attributes(ga), numeric_attributes(gb));
        const auto sets = h5::children(ga);
        EXPECT_EQ(sets, h5::children(gb));
        for (const std::string& d : sets)
            EXPECT_EQ(h5::read_doubles(ga, d), h5::read_doubles(gb, d)) << g << "/" << d;
    }
}

long checkpoint_step(const fs::path& file) {
    return static_cast<long>(h5::get_attr(h5::open_file(file.string()), "step"));
}

std::string run(const fs::path& dir, const std::string& args) {
    const auto r = run_abrade("run " + (dir / "case.toml").string() + " -q " + args);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
}

// The case in dir run whole, to `half` (its half time), and restarted from there:
// the same state and series.
void expect_half_and_half_bit_for_bit(const fs::path& dir, const std::string& half = "0.1ms") {
    run(dir, "-o " + (dir / "full").string());
    run(dir, "-o " + (dir / "half").string() + " --set run.t_end=" + half);
    run(dir,
        "-o " + (dir / "rest").string() + " --restart " + (dir / "half/checkpoint.h5").string());
    expect_same_state(dir / "full/checkpoint.h5", dir / "rest/checkpoint.h5");
    EXPECT_EQ(read_file(dir / "full/series.csv"), read_file(dir / "rest/series.csv"));
}

} // namespace

TEST(Restart, HalfAndHalfIsBitForBitInACoupledRunWithBreakage) {
    const fs::path dir = temp_dir("restart");
    write_file(dir / "case.toml", small_coupled_case("restart"));
    run(dir, "-o " + (dir / "full").string());
    run(dir, "-o " + (dir / "half").string() + " --set run.t_end=0.1ms");
    // The restart point is in the middle of the breakage.
    const auto mid = summary(dir / "half");
    ASSERT_GT(mid["broken_beams"].get<int>(), 0);
    ASSERT_GT(mid["third_body_count"].get<int>(), 0);
    ASSERT_EQ(mid["steps"].get<long>(), 50);
    // Restarted into its own folder, and into the first run's folder.
    run(dir,
        "-o " + (dir / "rest").string() + " --restart " + (dir / "half/checkpoint.h5").string());
    run(dir,
        "-o " + (dir / "half").string() + " --restart " + (dir / "half/checkpoint.h5").string());

    for (const char* other : {"rest", "half"}) {
        SCOPED_TRACE(other);
        expect_same_state(dir / "full/checkpoint.h5", dir / other / "checkpoint.h5");
        EXPECT_EQ(read_file(dir / "full/series.csv"), read_file(dir / other / "series.csv"));
        const auto a = summary(dir / "full"), b = summary(dir / other);
        for (const char* key : {"wear_volume_mm3", "broken_beams", "third_body_count",
                                "peak_temperature_C", "isotherm_200C_height_um", "steps",
                                "contact_rebuilds", "wear_onset_ms", "cracks_in_grain"})
            EXPECT_EQ(a[key], b[key]) << key;
        EXPECT_EQ(a["cvode"], b["cvode"]);
        EXPECT_EQ(b["restart_step"].get<long>(), 50);
    }
    // The VTK steps after the restart point are byte-identical; the restarted
    // folder lists only the steps it holds.
    int compared = 0;
    for (const auto& e : fs::directory_iterator(dir / "rest/vtk")) {
        if (e.path().extension() != ".vtp") continue;
        EXPECT_EQ(read_file(e.path()), read_file(dir / "full/vtk" / e.path().filename()))
            << e.path().filename();
        ++compared;
    }
    EXPECT_EQ(compared, 4); // elements and beams at 0.15 and 0.2 ms
    EXPECT_EQ(read_file(dir / "full/vtk/elements.pvd"), read_file(dir / "half/vtk/elements.pvd"));
    EXPECT_EQ(read_file(dir / "rest/vtk/elements.pvd").find("elements_000002.vtp"),
              std::string::npos);
}

// A run that ended between two output rows (0.12 ms: on the coupling grid, off the
// 0.05 ms output grid) continued to the end writes every row of the grid after it:
// the same series as the whole run, with the first run's own last row between.
TEST(Restart, ContinuedFromAnEndOffTheOutputGridKeepsTheGridsRows) {
    const fs::path dir = temp_dir("restart_off_grid");
    write_file(dir / "case.toml", small_coupled_case("restart_off_grid"));
    run(dir, "-o " + (dir / "full").string());
    run(dir, "-o " + (dir / "part").string() + " --set run.t_end=0.12ms");
    run(dir,
        "-o " + (dir / "rest").string() + " --restart " + (dir / "part/checkpoint.h5").string());
    std::istringstream rest(read_file(dir / "rest/series.csv"));
    std::string line, without_part_end;
    int rows = 0;
    while (std::getline(rest, line)) {
        ++rows;
        if (rows != 5) without_part_end += line + "\n"; // header, 0, 0.05, 0.1, then 0.12 ms
    }
    EXPECT_EQ(rows, 7);
    EXPECT_EQ(without_part_end, read_file(dir / "full/series.csv"));
}

// Pair friction's springs are state too: the same run with them, stopped and
// continued, is the same bits.
TEST(Restart, HalfAndHalfIsBitForBitWithPairFriction) {
    const fs::path dir = temp_dir("restart_friction");
    std::string c = small_coupled_case("restart_friction");
    const std::string list = "\"pair_contact\", \"adhesion\"";
    c.replace(c.find(list), list.size(), list + ", \"pair_friction\"");
    write_file(dir / "case.toml", c);
    run(dir, "-o " + (dir / "full").string());
    run(dir, "-o " + (dir / "half").string() + " --set run.t_end=0.1ms");
    ASSERT_GT(summary(dir / "half")["third_body_count"].get<int>(), 0);
    run(dir,
        "-o " + (dir / "rest").string() + " --restart " + (dir / "half/checkpoint.h5").string());
    expect_same_state(dir / "full/checkpoint.h5", dir / "rest/checkpoint.h5");
    EXPECT_EQ(read_file(dir / "full/series.csv"), read_file(dir / "rest/series.csv"));
    // The checkpoint held stretched springs to carry over.
    const H5Handle half = h5::open_file((dir / "half/checkpoint.h5").string());
    EXPECT_FALSE(h5::read_doubles(h5::open_group(half, "contacts"), "shear_stretch").empty());
}

// A scene without beams holds no orientations (nothing reads them): its checkpoint
// has none, and a restart from it continues bit for bit. The small case's grain as
// loose elements under its load, heated, with pair friction's torques.
TEST(Restart, HalfAndHalfIsBitForBitWithoutBeams) {
    const fs::path dir = temp_dir("restart_no_beams");
    std::string c = small_coupled_case("restart_no_beams");
    const std::string list = R"("beams", "failure", )",
                      heat = R"(, "temperature_stiffness", "temperature_strength")";
    c.erase(c.find(list), list.size());
    c.erase(c.find(heat), heat.size());
    const std::string pairs = "\"pair_contact\", \"adhesion\"";
    c.replace(c.find(pairs), pairs.size(), pairs + ", \"pair_friction\"");
    write_file(dir / "case.toml", c);
    expect_half_and_half_bit_for_bit(dir);
    const H5Handle half = h5::open_file((dir / "half/checkpoint.h5").string());
    const H5Handle elements = h5::open_group(half, "elements");
    EXPECT_FALSE(h5::exists(elements, "orientation"));
    EXPECT_TRUE(h5::exists(elements, "angular_velocity"));
}

// The explicit heat solver: its temperatures and books continue from the checkpoint,
// each interval's steps taken from the limit at its start as before.
TEST(Restart, HalfAndHalfIsBitForBitWithTheExplicitHeatSolver) {
    const fs::path dir = temp_dir("restart_explicit");
    std::string c = small_coupled_case("restart_explicit");
    const std::string heat = "[thermal]\n";
    c.replace(c.find(heat), heat.size(), heat + "solver = \"explicit\"\nexplicit_fraction = 0.5\n");
    write_file(dir / "case.toml", c);
    expect_half_and_half_bit_for_bit(dir);
    const auto s = summary(dir / "full");
    EXPECT_EQ(s["thermal_solver"], "explicit");
    EXPECT_LT(s["thermal_energy_balance_error"].get<double>(), 1e-10);
}

// The servo's descent (its velocity and stiffness) and damping in its frame are
// state too.
TEST(Restart, HalfAndHalfIsBitForBitWithTheServoDescent) {
    const fs::path dir = temp_dir("restart_servo");
    std::string c = small_coupled_case("restart_servo");
    const std::string load = "\"load\"";
    c.replace(c.find(load), load.size(), load + ", \"servo_descent\"");
    // At the default descent speed (1 m/s, 2 um a step of this case) the grain, without
    // a settling stage, rebounds off the workpiece and its torn-off elements pass
    // through the grain's at 0.07 m/s, contacts too soft for its 10 kg: the contact
    // depth watch stops it.
    write_file(dir / "case.toml", c + "\n[damping]\nlocal = 0.3\n[load]\ndescent_speed = 0.1\n");
    expect_half_and_half_bit_for_bit(dir);
    EXPECT_GT(summary(dir / "full")["descent_fastest_m_s"].get<double>(), 0.0);
    EXPECT_LT(summary(dir / "full")["contact_depth_max"].get<double>(), 0.5);
}

// Effect ductile_transition: each beam's m, set from its temperature at the coupling
// boundary, is part of the state (a restart that took the case's m until the next
// boundary would break other beams).
TEST(Restart, HalfAndHalfIsBitForBitWithTheDuctileTransition) {
    const fs::path dir = temp_dir("restart_ductile");
    std::string c = small_coupled_case("restart_ductile");
    const std::string strength = "\"temperature_strength\"";
    c.replace(c.find(strength), strength.size(), strength + ", \"ductile_transition\"");
    const std::string micro = "[micro]\n";
    c.replace(c.find(micro), micro.size(),
              micro + "failure_criterion = \"element_stress\"\nstress_rings = 2\n"
                      "compressive_ratio_temperatures = [20.0, 60.0, 120.0]\n"
                      "compressive_ratio_values = [500.0, 500.0, 1.0]\n");
    const std::string table = "[inf, inf, 1e8, 1e8]"; // the element stress reads lower
    c.replace(c.find(table), table.size(), "[inf, inf, 1e7, 1e7]");
    write_file(dir / "case.toml", c);
    expect_half_and_half_bit_for_bit(dir);
    EXPECT_GT(summary(dir / "full")["broken_beams"].get<double>(), 0.0);
}

// Effect debris_removal: what was swept stays out of the scene after a restart, and
// its count with it (the small physical scene, whose tip tears off and is swept).
TEST(Restart, HalfAndHalfIsBitForBitWithDebrisRemoval) {
    const fs::path dir = temp_dir("restart_swept");
    std::string c = read_file(source_dir() / "tests/data/physical_small.toml");
    const std::string melting = "\"melting\"";
    c.replace(c.find(melting), melting.size(), "\"debris_removal\"");
    // 0.02 ms a whole number of coupling intervals (200 steps), as a restart needs.
    const std::string run_table = "[run]\n";
    c.replace(c.find(run_table), run_table.size(), run_table + "dt = 1e-7\n");
    write_file(dir / "case.toml", c);
    expect_half_and_half_bit_for_bit(dir, "0.02ms");
    EXPECT_GT(summary(dir / "half")["swept_elements"].get<double>(), 0.0);
    EXPECT_GT(summary(dir / "full")["swept_elements"].get<double>(),
              summary(dir / "half")["swept_elements"].get<double>());
}

TEST(Restart, CheckpointThatDoesNotFitIsRefused) {
    const fs::path dir = temp_dir("restart_refused");
    write_file(dir / "case.toml", small_coupled_case("refused"));
    run(dir, "-o " + (dir / "a").string() + " --set run.t_end=0.02ms");
    const std::string ckpt = (dir / "a/checkpoint.h5").string();
    struct Bad {
        std::string args, message;
    };
    const std::vector<Bad> bad{
        {"--set run.dt=1e-6", "time step"},
        {"--set body.seed=7", "another body"},
        {"--set 'effects.list=[\"beams\",\"load\",\"plane_contact\"]'", "effects"},
        {"--set run.t_end=0.01ms", "past run.t_end"},
    };
    for (const Bad& b : bad) {
        const auto r = run_abrade("run " + (dir / "case.toml").string() + " -q -o " +
                                  (dir / "b").string() + " --restart " + ckpt + " " + b.args);
        EXPECT_EQ(r.exit_code, 2) << b.args << "\n" << r.output;
        EXPECT_NE(r.output.find(b.message), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(ckpt), std::string::npos) << r.output;
    }
    write_file(dir / "not.h5", "plain text");
    for (const std::string& file : {(dir / "not.h5").string(), (dir / "missing.h5").string()}) {
        const auto r = run_abrade("run " + (dir / "case.toml").string() + " -q -o " +
                                  (dir / "c").string() + " --restart " + file);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(dir / "c")) << "nothing is written for a refused restart";
    }
}

TEST(Restart, SigtermLeavesCheckpointAndResultsThatContinue) {
    const fs::path dir = temp_dir("sigterm");
    write_file(dir / "case.toml", small_coupled_case("sigterm"));
    const fs::path out = dir / "stopped";
    // Long enough to be stopped: 20 ms is 10,000 steps, outputs every 0.05 ms.
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const std::string c = (dir / "case.toml").string(), o = out.string();
        execl(ABRADE_EXE, ABRADE_EXE, "run", c.c_str(), "-q", "-o", o.c_str(), "--set",
              "run.t_end=20ms", "--set", "output.vtk=false", static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait until a few output rows are on disk, then ask it to stop.
    const auto t0 = std::chrono::steady_clock::now();
    auto rows = [&] {
        const std::string s = read_file(out / "series.csv");
        return std::count(s.begin(), s.end(), '\n');
    };
    while (rows() < 4 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_GE(rows(), 4) << "the run did not get going";
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);

    const auto s = summary(out);
    EXPECT_EQ(s["status"], "stopped");
    EXPECT_EQ(s["stopped_by_signal"].get<int>(), SIGTERM);
    const long stopped_at = s["steps"].get<long>();
    EXPECT_LT(stopped_at, 10000);
    EXPECT_EQ(stopped_at % 10, 0) << "stops on a coupling boundary";
    EXPECT_EQ(checkpoint_step(out / "checkpoint.h5"), stopped_at);
    {
        const auto f = h5::open_file((out / "results.h5").string());
        const std::string csv = read_file(out / "series.csv");
        EXPECT_EQ(h5::read_doubles(f, "series/time").size(),
                  static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n') - 1));
    }
    // It continues to the end from there.
    const auto r = run_abrade("run " + (dir / "case.toml").string() + " -q -o " + out.string() +
                              " --set run.t_end=20ms --set output.vtk=false --restart " +
                              (out / "checkpoint.h5").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(summary(out)["status"], "completed");
    EXPECT_EQ(summary(out)["steps"].get<long>(), 10000);
}

namespace {
// `abrade run CASE -q -o OUT ARGS...`, sent SIGTERM after `wait`; its exit code (-1
// when it did not exit), its stderr in `log`.
int run_and_stop(const fs::path& case_file, const fs::path& out, const fs::path& log,
                 std::vector<std::string> args, std::chrono::seconds wait) {
    args.insert(args.begin(), {ABRADE_EXE, "run", case_file.string(), "-q", "-o", out.string()});
    const pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        if (FILE* f = std::fopen(log.c_str(), "w")) dup2(fileno(f), STDERR_FILENO);
        std::vector<char*> argv;
        for (std::string& a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(ABRADE_EXE, argv.data());
        _exit(127);
    }
    std::this_thread::sleep_for(wait);
    kill(pid, SIGTERM);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
} // namespace

// A large body packs for minutes before the run's loop, which keeps no state to
// continue yet: SIGTERM there ends the process with 128 + 15, says so, and writes
// nothing (it used to be recorded and honoured only after the packing, the settling
// and the first coupling interval).
TEST(Restart, SigtermWhilePackingStopsWithNothingWritten) {
    const fs::path dir = temp_dir("sigterm_packing");
    write_file(dir / "case.toml", "[body]\nshape = \"box\"\nsize = [\"1 mm\", \"1 mm\", \"1 mm\"]\n"
                                  "element_count = 100000\n[effects]\nlist = [\"beams\"]\n"
                                  "[run]\nt_end = 1e-9\n");
    const fs::path out = dir / "out", log = dir / "stderr.txt";
    // 100,000 elements take over a minute to pack on one thread; two seconds in, it is
    // packing.
    EXPECT_EQ(run_and_stop(dir / "case.toml", out, log, {}, std::chrono::seconds(2)),
              128 + SIGTERM);
    EXPECT_NE(read_file(log).find("stopped by signal 15 while packing: nothing was written"),
              std::string::npos)
        << read_file(log);
    EXPECT_FALSE(fs::exists(out));
}

// The settling keeps no checkpoint either: a signal there ends the process with 128 + 15
// and a summary that says so (it waited for the settling to end; a stiff contact can
// make that months: StabilitySuite.AStepTooShortToEndIsSaidAtSetup).
TEST(Restart, SigtermWhileSettlingStopsWithASummary) {
    const fs::path dir = temp_dir("sigterm_settling"), out = dir / "out";
    EXPECT_EQ(run_and_stop(source_dir() / "cases/grain_coupled_wfa.toml", out, dir / "stderr.txt",
                           {"--set", "output.vtk=false", "--set", "contact.stiffness=1e20"},
                           std::chrono::seconds(3)),
              128 + SIGTERM);
    const auto s = summary(out);
    EXPECT_EQ(s["status"], "stopped");
    EXPECT_NE(s["error"].get<std::string>().find("while settling"), std::string::npos) << s;
    EXPECT_FALSE(fs::exists(out / "checkpoint.h5"));
}
