#pragma once
// Progress on stderr: a live line on a terminal, a log line at intervals otherwise,
// nothing when quiet.
#include <chrono>
#include <string>

namespace abrade::core {

class Progress {
  public:
    Progress(std::string label, bool quiet);
    ~Progress();
    /// fraction in [0, 1]; text is appended (for example steps per second).
    void update(double fraction, const std::string& text = "");
    void done(const std::string& text = "");
    /// A stage whose length is not known in advance: one line per event, with the
    /// elapsed time (live on a terminal, every event in a log).
    void note(const std::string& text);

  private:
    std::string label_;
    bool quiet_, tty_, open_line_ = false;
    std::chrono::steady_clock::time_point start_, last_;
};

} // namespace abrade::core
