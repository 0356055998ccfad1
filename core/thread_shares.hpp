#pragma once
// How much of a parallel loop's work each thread takes, moved toward equal times
// from what the threads measure. On a shared VM the cores are not equal: here one
// ran the contact kernel 1.5x and the beam kernel 1.2x slower than the other while
// a compute-only loop ran at the same speed on both (its cache is shared with a
// neighbour), and an even split waits for the slower core. Callers keep results
// independent of the split (every element sums its own terms in a fixed order), so
// moving the shares changes the time, never a bit of the answer.
#include "core/types.hpp"

#include <vector>

namespace abrade::core {

class ThreadShares {
  public:
    /// Equal shares for `threads` threads.
    explicit ThreadShares(int threads = 1);
    int threads() const { return static_cast<int>(share_.size()); }
    /// Sum of the shares of threads 0 .. t-1 (0 for t = 0, 1 for t = threads()).
    double before(int t) const { return before_[static_cast<std::size_t>(t)]; }
    /// For a run whose thread count changes (core/thread_pilot.hpp): keeps the shares
    /// of the current count and takes up those last used with `threads` (equal ones
    /// the first time), so a count that comes back keeps the split it had learned.
    void follow(int threads);
    /// Sets the shares (each positive; normalised to sum 1).
    void set(const std::vector<double>& shares);
    /// Seconds thread t spent on its share in this call (each thread writes its own).
    void record(int t, double seconds) { time_[static_cast<std::size_t>(t)] += seconds; }
    /// After each call: once kWindow calls are recorded, moves the shares to where
    /// the threads would have taken equal times, when that saves more than
    /// kMinGain of the slowest thread's time. True when the shares moved (the
    /// caller splits its work anew).
    bool update();

    static constexpr long kWindow = 64;
    static constexpr double kMinGain = 0.03;
    static constexpr double kMinShare = 0.05; ///< of an even share, so no thread starves

  private:
    void sums();
    std::vector<double> share_, before_, time_;
    std::vector<std::vector<double>> kept_; ///< by thread count, the shares last used
    long calls_ = 0;
};

/// The first index i in [0, n] whose cost(i) reaches fraction f of cost(n), for a
/// nondecreasing cost with cost(0) = 0: where a thread's share begins.
template <class Cost> Index split_at(Index n, double f, Cost cost) {
    const double target = f * static_cast<double>(cost(n));
    Index lo = 0, hi = n;
    while (lo < hi) {
        const Index mid = lo + (hi - lo) / 2;
        if (static_cast<double>(cost(mid)) < target)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

} // namespace abrade::core
