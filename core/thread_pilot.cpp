#include "core/thread_pilot.hpp"

#include <omp.h>

#include <algorithm>

namespace abrade::core {

ThreadPilot::ThreadPilot(Settings s)
    : s_(s), steps_on_(static_cast<size_t>(std::max(s.most, 1)), 0) {
    s_.most = std::max(s_.most, 1);
    chosen_ = s_.most;
    gap_ = s_.first_gap;
    left_ = 2; // the first window warms up; the second is the one compared
    threads_ = s_.most;
    omp_set_num_threads(threads_);
    start_ = Clock::now();
}

ThreadPilot::~ThreadPilot() {
    omp_set_num_threads(s_.most);
}

void ThreadPilot::use(int threads) {
    if (threads != threads_) ++switches_;
    threads_ = threads;
    omp_set_num_threads(threads);
}

void ThreadPilot::tick() {
    ++steps_on_[static_cast<size_t>(threads_ - 1)];
    ++total_steps_;
    if (s_.most == 1) return;
    if (s_.switch_every > 0) {
        if (total_steps_ % s_.switch_every == 0) use(threads_ == 1 ? s_.most : 1);
        return;
    }
    if (++steps_ < s_.window_steps) return;
    const Clock::time_point now = Clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    if (wall < s_.window_s) return;
    window(wall / static_cast<double>(steps_));
    steps_ = 0;
    start_ = now; // the window's own bookkeeping is a few comparisons
}

void ThreadPilot::window(double per_step) {
    if (trying_) {
        trying_ = false;
        if (per_step < (1.0 - s_.margin) * kept_) {
            chosen_ = threads_; // the other count won: keep it, try back soon
            kept_ = per_step;
            gap_ = s_.first_gap;
        } else {
            use(chosen_);
            gap_ = std::min(2 * gap_, s_.longest_gap);
        }
        left_ = gap_;
        return;
    }
    kept_ = per_step;
    if (--left_ > 0) return;
    ++tries_;
    trying_ = true;
    use(chosen_ == 1 ? s_.most : 1);
}

} // namespace abrade::core
