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
        return file + ":" + (line > 0 ? std::to_string(line) : std::string("?")) + ": " + what;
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
