#include "core/thread_shares.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace abrade::core {

ThreadShares::ThreadShares(int threads)
    : share_(static_cast<std::size_t>(std::max(threads, 1)), 1.0 / std::max(threads, 1)),
      time_(share_.size(), 0.0) {
    sums();
}

void ThreadShares::set(const std::vector<double>& shares) {
    if (shares.empty() ||
        std::any_of(shares.begin(), shares.end(), [](double s) { return !(s > 0); }))
        throw std::invalid_argument("thread shares must be positive");
    const double total = std::accumulate(shares.begin(), shares.end(), 0.0);
    share_.resize(shares.size());
    for (std::size_t t = 0; t < shares.size(); ++t)
        share_[t] = shares[t] / total;
    time_.assign(share_.size(), 0.0);
    calls_ = 0;
    sums();
}

void ThreadShares::follow(int threads) {
    threads = std::max(threads, 1);
    if (threads == this->threads()) return;
    const auto slot = [this](int count) -> std::vector<double>& {
        if (kept_.size() <= static_cast<std::size_t>(count))
            kept_.resize(static_cast<std::size_t>(count) + 1);
        return kept_[static_cast<std::size_t>(count)];
    };
    slot(this->threads()) = share_;
    const std::vector<double> back = slot(threads);
    if (back.empty())
        set(std::vector<double>(static_cast<std::size_t>(threads), 1.0));
    else
        set(back);
}

void ThreadShares::sums() {
    before_.assign(share_.size() + 1, 0.0);
    for (std::size_t t = 0; t < share_.size(); ++t)
        before_[t + 1] = before_[t] + share_[t];
    before_.back() = 1.0;
}

bool ThreadShares::update() {
    if (share_.size() < 2 || ++calls_ < kWindow) return false;
    const std::vector<double> time = time_;
    calls_ = 0;
    std::fill(time_.begin(), time_.end(), 0.0);
    if (std::any_of(time.begin(), time.end(), [](double s) { return !(s > 0); })) return false;
    // Work per second of each thread; shares in proportion give equal times.
    std::vector<double> speed(share_.size());
    for (std::size_t t = 0; t < share_.size(); ++t)
        speed[t] = share_[t] / time[t];
    const double total = std::accumulate(speed.begin(), speed.end(), 0.0);
    const double slowest = *std::max_element(time.begin(), time.end());
    const double balanced = 1.0 / total; // every thread's time with the new shares
    if (balanced > (1.0 - kMinGain) * slowest) return false;
    const double floor = kMinShare / static_cast<double>(share_.size());
    // Shares below the floor are raised to it, and the others make room.
    std::vector<double> next(share_.size());
    double floored = 0.0, rest = 0.0;
    for (std::size_t t = 0; t < share_.size(); ++t) {
        next[t] = speed[t] / total;
        if (next[t] < floor) {
            next[t] = -1.0;
            floored += floor;
        } else {
            rest += next[t];
        }
    }
    for (double& x : next)
        x = x < 0 ? floor : x * (1.0 - floored) / rest;
    set(next);
    return true;
}

} // namespace abrade::core
