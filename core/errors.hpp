#pragma once
// The two kinds of failure the command line distinguishes: bad input (exit 2),
// numerical failure (exit 3). Anything else is exit 1.
#include <stdexcept>
#include <string>

namespace abrade {

/// Bad input: a case file, a key, a value. Stops before any work.
class InputError : public std::runtime_error {
  public:
    InputError(std::string file, int line, const std::string& what)
        : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}
    const std::string& file() const { return file_; }
    int line() const { return line_; }

  private:
    static std::string format(const std::string& file, int line, const std::string& what) {
        if (file.empty()) return what;
        // A --set override is one line of its own: its line number says nothing.
        if (line <= 0 || file.rfind("--set ", 0) == 0) return file + ": " + what;
        return file + ":" + std::to_string(line) + ": " + what;
    }
    std::string file_;
    int line_;
};

/// A numerical failure during a run: instability, solver failure, NaN.
class NumericalError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

} // namespace abrade
