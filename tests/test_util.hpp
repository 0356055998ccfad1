#pragma once
// Helpers shared by the tests: run the abrade command, read files, make temp dirs.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace abrade::test {

struct CommandResult {
    int exit_code = -1;
    std::string output; ///< stdout and stderr together
};

inline CommandResult run_command(const std::string& command) {
    CommandResult r;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), pipe))
        r.output += buf.data();
    const int status = pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline CommandResult run_abrade(const std::string& args) {
    // Appended, not operator+: GCC 12 at -O3 warns falsely (-Warray-bounds) on
    // std::string(literal) + " " + args once the header comes precompiled.
    std::string command = ABRADE_EXE;
    command.append(" ").append(args);
    return run_command(command);
}

inline std::string read_file(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

/// A column of a series.csv by its header name (empty when absent).
inline std::vector<double> csv_column(const std::filesystem::path& file, const std::string& name) {
    std::istringstream in(read_file(file));
    std::string line, cell;
    std::getline(in, line);
    std::istringstream header(line);
    int index = -1;
    for (int c = 0; std::getline(header, cell, ','); ++c)
        if (cell == name) index = c;
    std::vector<double> out;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        for (int c = 0; std::getline(row, cell, ','); ++c)
            if (c == index) out.push_back(std::stod(cell));
    }
    return out;
}

/// The last value of a series.csv column; throws when the column is absent or empty
/// (a misspelt name must fail the test, not read past the end).
inline double csv_last(const std::filesystem::path& file, const std::string& name) {
    const std::vector<double> v = csv_column(file, name);
    if (v.empty()) throw std::runtime_error("no column '" + name + "' in " + file.string());
    return v.back();
}

inline void write_file(const std::filesystem::path& p, const std::string& text) {
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

/// The folders temp_dir made in this process: removed when the process ends, unless
/// a test failed (its outputs are what one reads then) or ABRADE_KEEP_TEST_OUTPUT is
/// set. A wear run writes some 200 MB, and the suite runs dozens.
struct TempDirs {
    std::vector<std::filesystem::path> dirs;
    TempDirs() = default;
    TempDirs(const TempDirs&) = delete;
    TempDirs& operator=(const TempDirs&) = delete;
    ~TempDirs() {
        if (std::getenv("ABRADE_KEEP_TEST_OUTPUT") || testing::UnitTest::GetInstance()->Failed())
            return;
        std::error_code ignored;
        for (const auto& d : dirs)
            std::filesystem::remove_all(d, ignored);
    }
};

inline TempDirs& temp_dirs() {
    // GoogleTest's UnitTest exists before the first test asks for a folder, so it
    // outlives this static and can still say whether a test failed.
    static TempDirs t;
    return t;
}

/// A fresh, empty folder under the temp area, named for the test and this process
/// (ctest runs the tests of one binary in parallel processes).
inline std::filesystem::path temp_dir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("abrade_test_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    temp_dirs().dirs.push_back(dir);
    return dir;
}

inline std::filesystem::path source_dir() {
    return ABRADE_SOURCE_DIR;
}

} // namespace abrade::test
