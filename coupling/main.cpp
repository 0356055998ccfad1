// The `abrade` command line. Exit codes: 0 done, 2 bad input, 3 numerical failure,
// 1 anything else.
#include "core/case_keys.hpp"
#include "core/errors.hpp"
#include "core/stop_signal.hpp"
#include "coupling/effect_registry.hpp"
#include "coupling/fit_key.hpp"
#include "coupling/run_case.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <unistd.h>

namespace {
// libgomp reads its wait policy from the environment when it loads, before main, so
// a run that finds none set starts itself again with a short spin (GOMP_SPINCOUNT =
// 5000 rounds): a thread that reaches a barrier first spins that long before
// it sleeps, so on an idle machine two threads gain on one (passive waiting, which
// sleeps at once, gave the main job nothing: 83 s on two threads against 70 s with
// this spin, docs/speed.md). While another process holds a core, a spinning thread
// waits its turn at every barrier (libgomp's own spin of about a millisecond: up to
// 44 times slower than one thread); there the run's thread pilot (run.threads =
// "follow", core/thread_pilot.hpp) finds one thread the faster and keeps to it.
// OMP_WAIT_POLICY or GOMP_SPINCOUNT set by the user are kept as they are:
// OMP_WAIT_POLICY=passive sleeps at once, active spins without end.
void short_spin_by_default(char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
    // The program's own path, so that it keeps its name in ps and top.
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) return; // no /proc: go on with libgomp's default
    self[n] = '\0';
    setenv("GOMP_SPINCOUNT", "5000", 1);
    execv(self, argv);
    unsetenv("GOMP_SPINCOUNT"); // not re-executed: as it was
}
} // namespace

int main(int argc, char** argv) {
    short_spin_by_default(argv);
    CLI::App app{"abrade: coupled thermo-mechanical DEM of abrasive wear"};
    app.set_version_flag("--version", std::string("abrade ") + ABRADE_VERSION);
    app.require_subcommand(1);

    abrade::coupling::RunOptions opt;
    auto* run = app.add_subcommand("run", "Run a case and write its results");
    run->add_option("case", opt.case_file, "Case file (TOML)")->required();
    run->add_option("-o,--output", opt.output_dir, "Results directory (default runs/<case.name>)");
    run->add_option("--set", opt.overrides, "Override a key: --set body.seed=3 (repeatable)");
    run->add_flag("-q,--quiet", opt.quiet, "No progress output");
    run->add_option("--restart", opt.restart,
                    "Continue from a checkpoint (DIR/checkpoint.h5 of an earlier run)");

    auto* check = app.add_subcommand("check", "Validate a case file without running it");
    check->add_option("case", opt.case_file, "Case file (TOML)")->required();
    check->add_option("--set", opt.overrides, "Override a key (repeatable)");

    auto* calib =
        app.add_subcommand("calibrate", "Fit [calibration]: r_mu and E_mu (tensile test), r_th "
                                        "(conduction bar) or sigma_f_mu (strength test)");
    calib->add_option("case", opt.case_file, "Case file (TOML) with a box or cylinder body")
        ->required();
    calib->add_option("-o,--output", opt.output_dir, "Results directory");
    calib->add_option("--set", opt.overrides, "Override a key (repeatable)");
    calib->add_flag("-q,--quiet", opt.quiet, "No progress output");

    bool markdown = false;
    auto* keys = app.add_subcommand("keys", "List every case-file key with type, unit and doc");
    keys->add_flag("--markdown", markdown, "Print a Markdown table");

    bool effects_markdown = false;
    auto* effects = app.add_subcommand(
        "effects", "List every effect with what it needs and excludes, its keys and its state");
    effects->add_flag("--markdown", effects_markdown, "Print a Markdown table");

    abrade::coupling::FitOptions fit;
    auto* fitc = app.add_subcommand(
        "fit", "Fit one key so that a summary measure reaches a target (bisection, log scale)");
    fitc->add_option("case", fit.run.case_file, "Case file (TOML)")->required();
    fitc->add_option("--key", fit.key, "Key to fit, e.g. micro.failure_stress")->required();
    fitc->add_option("--measure", fit.measure, "summary.json measure, e.g. wear_volume_mm3")
        ->required();
    fitc->add_option("--target", fit.target, "Target value of the measure")->required();
    fitc->add_option("--low", fit.low, "Lower end of the bracket")->required();
    fitc->add_option("--high", fit.high, "Upper end of the bracket")->required();
    fitc->add_option("--rel-tol", fit.rel_tol, "Stop within this relative error (0.02)");
    fitc->add_option("--max-runs", fit.max_runs, "At most this many runs (12)");
    fitc->add_option("-o,--output", fit.run.output_dir, "Folder for the runs and fit.json");
    fitc->add_option("--set", fit.run.overrides, "Override a key (repeatable)");

    CLI11_PARSE(app, argc, argv);
    try {
        if (*run) {
            abrade::core::install_stop_handlers();
            const auto r = abrade::coupling::run_case(opt);
            std::cout << "results in " << r.dir.string() << "\n";
            // Stopped by SIGINT or SIGTERM: the shell's convention, 128 + the signal.
            if (r.stopped_by_signal) {
                std::cerr << "abrade: stopped by signal " << r.stopped_by_signal
                          << "; continue with --restart " << (r.dir / "checkpoint.h5").string()
                          << "\n";
                return 128 + r.stopped_by_signal;
            }
        } else if (*check) {
            abrade::coupling::check_case(opt);
            std::cout << opt.case_file.string() << ": ok\n";
        } else if (*calib) {
            const auto file = abrade::coupling::calibrate_case(opt);
            std::cout << std::ifstream(file).rdbuf() << "written to " << file.string() << "\n";
        } else if (*fitc) {
            fit.run.quiet = true;
            const auto r = abrade::coupling::fit_key(fit);
            std::cout << fit.key << " = " << r.value << " gives " << fit.measure << " = "
                      << r.measure << " (target " << fit.target << ", " << r.runs << " runs)\n";
        } else if (*keys) {
            std::cout << abrade::core::describe_keys(markdown);
        } else if (*effects) {
            std::cout << abrade::coupling::describe_effects(effects_markdown);
        }
        return 0;
    } catch (const abrade::core::StoppedBeforeRun& e) {
        std::cerr << "abrade: " << e.what() << "\n";
        return 128 + e.signal();
    } catch (const abrade::InputError& e) {
        std::cerr << "abrade: error: " << e.what() << "\n";
        return 2;
    } catch (const abrade::NumericalError& e) {
        std::cerr << "abrade: numerical failure: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "abrade: failure: " << e.what() << "\n";
        return 1;
    }
}
