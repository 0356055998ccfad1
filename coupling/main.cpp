// The `abrade` command line. Exit codes: 0 done, 2 bad input, 3 numerical failure,
// 1 anything else.
#include "core/case_keys.hpp"
#include "core/errors.hpp"
#include "coupling/run_case.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"abrade: coupled thermo-mechanical DEM of abrasive wear"};
    app.set_version_flag("--version", std::string("abrade ") + ABRADE_VERSION);
    app.require_subcommand(1);

    abrade::coupling::RunOptions opt;
    auto* run = app.add_subcommand("run", "Run a case and write its results");
    run->add_option("case", opt.case_file, "Case file (TOML)")->required();
    run->add_option("-o,--output", opt.output_dir, "Results directory (default runs/<case.name>)");
    run->add_option("--set", opt.overrides, "Override a key: --set body.seed=3 (repeatable)");
    run->add_flag("-q,--quiet", opt.quiet, "No progress output");

    auto* check = app.add_subcommand("check", "Validate a case file without running it");
    check->add_option("case", opt.case_file, "Case file (TOML)")->required();
    check->add_option("--set", opt.overrides, "Override a key (repeatable)");

    bool markdown = false;
    auto* keys = app.add_subcommand("keys", "List every case-file key with type, unit and doc");
    keys->add_flag("--markdown", markdown, "Print a Markdown table");

    CLI11_PARSE(app, argc, argv);
    try {
        if (*run) {
            const auto dir = abrade::coupling::run_case(opt);
            std::cout << "results in " << dir.string() << "\n";
        } else if (*check) {
            abrade::coupling::check_case(opt);
            std::cout << opt.case_file.string() << ": ok\n";
        } else if (*keys) {
            std::cout << abrade::core::describe_keys(markdown);
        }
        return 0;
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
