// The run's thread count (core/thread_pilot.hpp): it tries one thread and all at the
// start, keeps the faster, tries the other again less often each time it loses, and
// gives the count back when it ends. The windows' timings are fed in by hand here;
// that no count changes a result is tests/cli/test_thread_determinism.cpp's.
#include "core/thread_pilot.hpp"
#include "core/thread_shares.hpp"

#include <gtest/gtest.h>
#include <omp.h>

using abrade::core::ThreadPilot;
using abrade::core::ThreadShares;

namespace {
ThreadPilot::Settings two() {
    ThreadPilot::Settings s;
    s.most = 2;
    return s;
}
/// Windows on the chosen count until the next try starts (at most `limit`).
int windows_to_try(ThreadPilot& p, int chosen, double per_step, int limit = 100) {
    for (int k = 1; k <= limit; ++k) {
        EXPECT_EQ(p.threads(), chosen);
        p.window(per_step);
        if (p.threads() != chosen) return k;
    }
    return -1;
}
} // namespace

TEST(ThreadPilot, KeepsTwoThreadsWhenTheyAreFaster) {
    omp_set_num_threads(2);
    {
        ThreadPilot p(two());
        EXPECT_EQ(p.threads(), 2);
        EXPECT_EQ(omp_get_max_threads(), 2);
        EXPECT_EQ(windows_to_try(p, 2, 1.0), 2); // a warm-up window, then the compared one
        EXPECT_EQ(omp_get_max_threads(), 1);     // the try runs on one thread
        p.window(1.3);                           // slower: back to two
        EXPECT_EQ(p.threads(), 2);
        // Each lost try doubles the gap: 8, 16, 32, then 32 windows.
        for (const int gap : {8, 16, 32, 32}) {
            EXPECT_EQ(windows_to_try(p, 2, 1.0), gap);
            p.window(1.02); // within the 5 % margin: not enough to switch
            EXPECT_EQ(p.threads(), 2);
        }
        EXPECT_EQ(p.tries(), 5);
    }
    EXPECT_EQ(omp_get_max_threads(), 2);
}

TEST(ThreadPilot, FollowsABusyCoreToOneThreadAndBack) {
    omp_set_num_threads(2);
    {
        ThreadPilot p(two());
        EXPECT_EQ(windows_to_try(p, 2, 3.0), 2);
        p.window(1.0); // one thread three times faster: another process holds a core
        EXPECT_EQ(p.threads(), 1);
        EXPECT_EQ(omp_get_max_threads(), 1);
        // Tried back soon (the first gap), lost, then later.
        EXPECT_EQ(windows_to_try(p, 1, 1.0), 4);
        EXPECT_EQ(omp_get_max_threads(), 2);
        p.window(2.5);
        EXPECT_EQ(p.threads(), 1);
        EXPECT_EQ(windows_to_try(p, 1, 1.0), 8);
        p.window(0.8); // the other process has ended: two threads win again
        EXPECT_EQ(p.threads(), 2);
        EXPECT_EQ(windows_to_try(p, 2, 0.8), 4);
        EXPECT_EQ(p.switches(), 5);
    }
    EXPECT_EQ(omp_get_max_threads(), 2); // the run's count, whatever it ended on
}

TEST(ThreadPilot, CountsStepsAndSwitchesOnDemand) {
    omp_set_num_threads(2);
    ThreadPilot::Settings s = two();
    s.switch_every = 3;
    ThreadPilot p(s);
    for (int k = 0; k < 10; ++k)
        p.tick();
    // Steps 1-3 on two threads, 4-6 on one, 7-9 on two, 10 on one.
    ASSERT_EQ(p.steps_on().size(), 2u);
    EXPECT_EQ(p.steps_on()[0], 4);
    EXPECT_EQ(p.steps_on()[1], 6);
    EXPECT_EQ(p.switches(), 3);
    EXPECT_EQ(p.threads(), 1);
}

TEST(ThreadPilot, OneThreadIsNoPilot) {
    omp_set_num_threads(1);
    ThreadPilot::Settings s;
    s.most = 1;
    s.window_steps = 1;
    s.window_s = 0.0;
    ThreadPilot p(s);
    for (int k = 0; k < 100; ++k)
        p.tick();
    EXPECT_EQ(p.threads(), 1);
    EXPECT_EQ(p.tries(), 0);
    EXPECT_EQ(p.steps_on()[0], 100);
}

TEST(ThreadShares, FollowKeepsEachCountsSplit) {
    ThreadShares shares(2);
    shares.set({0.7, 0.3});
    shares.follow(1);
    EXPECT_EQ(shares.threads(), 1);
    EXPECT_DOUBLE_EQ(shares.before(1), 1.0);
    shares.follow(3); // a count not seen yet: equal shares
    EXPECT_NEAR(shares.before(1), 1.0 / 3.0, 1e-15);
    shares.follow(2); // back to two: the split it had
    EXPECT_NEAR(shares.before(1), 0.7, 1e-15);
    shares.follow(2); // the same count: nothing moves
    EXPECT_NEAR(shares.before(1), 0.7, 1e-15);
}
