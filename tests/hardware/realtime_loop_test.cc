// The 1 kHz loop's timing rules: ticks never closer than a period (no catch-up burst after an
// overrun), a slow tick counted as an overrun with the periods it skipped, and the bounds.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "common/error.h"
#include "hardware/realtime_loop.h"

namespace lipwalk::hardware {
namespace {

using Clock = std::chrono::steady_clock;

TEST(RealTimeLoopTest, TicksKeepThePeriodAndAnOverrunIsCountedWithoutABurst) {
  const double period_s = 0.004;
  RealTimeLoop loop(period_s);
  std::vector<Clock::time_point> starts;
  starts.reserve(64);
  const Clock::time_point before = Clock::now();  // no later than tick 0's due time
  loop.Run(40, nullptr, [&]() {
    starts.push_back(Clock::now());
    if (starts.size() == 10) {  // one tick 3.5 periods long
      std::this_thread::sleep_for(std::chrono::duration<double>(3.5 * period_s));
    }
    return true;
  });
  ASSERT_EQ(loop.stats().ticks, 40);
  EXPECT_GE(loop.stats().overruns, 1);
  EXPECT_GE(loop.stats().missed_periods, 2);  // 3.5 periods of work skip two whole slots
  EXPECT_GE(loop.stats().max_tick_s, 3.5 * period_s);
  // Tick k is due k periods after tick 0 or later (an overrun only moves the schedule later):
  // never more ticks than periods, however late some were.
  for (std::size_t k = 0; k < starts.size(); ++k) {
    EXPECT_GE(std::chrono::duration<double>(starts[k] - before).count(), k * period_s)
        << "tick " << k << " started early";
  }
}

TEST(RealTimeLoopTest, StopsWhenTheTickSaysSoOrTheStopFlagIsSet) {
  RealTimeLoop loop(0.001);
  int calls = 0;
  loop.Run(100, nullptr, [&]() { return ++calls < 5; });
  EXPECT_EQ(calls, 5);
  std::atomic<bool> stop{true};
  RealTimeLoop stopped(0.001);
  stopped.Run(100, &stop, [&]() { return true; });
  EXPECT_EQ(stopped.stats().ticks, 0);
}

TEST(RealTimeLoopTest, RejectsAPeriodOutsideItsRange) {
  EXPECT_THROW(RealTimeLoop(0.0), InputError);
  EXPECT_THROW(RealTimeLoop(-0.001), InputError);
  EXPECT_THROW(RealTimeLoop(2.0), InputError);
}

}  // namespace
}  // namespace lipwalk::hardware
