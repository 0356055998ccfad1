#pragma once
// The number of threads a run's parallel regions use, following the cores that are
// free. On an idle machine two threads with a short spin at their barriers beat one;
// while another process holds a core, the thread sharing that core waits its turn at
// every barrier and two threads lose to one (docs/speed.md, issue 20). The pilot
// times the run in windows of wall time, one thread count at a time: it tries both
// counts at the start, keeps the faster, and tries the other again now and then,
// less often each time it loses. Results do not depend on the count (every force
// and heat sum is a fixed-order gather), so a change of count changes the time,
// never a bit of the answer.
#include <chrono>
#include <cstdint>
#include <vector>

namespace abrade::core {

class ThreadPilot {
  public:
    using Clock = std::chrono::steady_clock;
    struct Settings {
        int most = 1;           ///< the most threads (OMP_NUM_THREADS); 1: the pilot is off
        double window_s = 0.03; ///< wall time of a window (a try lasts one)
        long window_steps = 10; ///< and at least this many steps
        int first_gap = 4;      ///< windows on the chosen count before the next try
        int longest_gap = 32;   ///< the gap doubles after each lost try, up to this
        double margin = 0.05;   ///< the other count must be this much faster to switch
        long switch_every = 0;  ///< tests: change the count every this many steps
    };
    /// Sets the count it starts with (most) through omp_set_num_threads.
    explicit ThreadPilot(Settings s);
    /// Gives the count back to `most`, as the run found it.
    ~ThreadPilot();
    ThreadPilot(const ThreadPilot&) = delete;
    ThreadPilot& operator=(const ThreadPilot&) = delete;
    /// After each step: ends the window when it is due and may change the count.
    void tick();
    int threads() const { return threads_; }
    int most() const { return s_.most; }
    /// Steps taken on 1 .. most threads (index count - 1) and the changes of count.
    const std::vector<long>& steps_on() const { return steps_on_; }
    long switches() const { return switches_; }
    long tries() const { return tries_; }
    /// A window has ended that took `per_step` seconds a step on threads(): may change
    /// the count (tick calls it; public for tests).
    void window(double per_step);

  private:
    void use(int threads);
    Settings s_;
    int threads_ = 1;
    Clock::time_point start_;
    long steps_ = 0;         ///< in this window
    long total_steps_ = 0;   ///< since the start (switch_every)
    double kept_ = 0.0;      ///< seconds a step of the last window on the chosen count
    bool trying_ = false;    ///< this window runs the other count
    int chosen_ = 1;         ///< the count kept between tries
    int gap_ = 0, left_ = 0; ///< windows between tries, and until the next
    int opening_ = 0;        ///< windows of the opening comparison still to run
    std::vector<long> steps_on_;
    long switches_ = 0, tries_ = 0;
};

} // namespace abrade::core
