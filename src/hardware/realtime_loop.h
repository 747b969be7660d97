#pragma once
// A fixed-rate loop on the monotonic clock (std::chrono::steady_clock; wall-clock jumps do not
// move it): tick k is due at start + k * period, the loop sleeps until then (sleep_until). A tick
// that ends after the next one was due is an overrun: counted, and the next tick starts at once
// from a new schedule (no burst of catch-up ticks, which would only add load when already late).
// Ticks are bounded by max_ticks and by the caller's tick returning false.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

namespace lipwalk::hardware {

struct LoopStats {
  long ticks = 0;
  long overruns = 0;        // ticks that ended after the next one was due
  long missed_periods = 0;  // whole periods skipped by those
  double max_tick_s = 0.0;  // longest tick's work
  double total_tick_s = 0.0;
  double elapsed_s = 0.0;  // wall time of the whole run
};

class RealTimeLoop {
 public:
  using Clock = std::chrono::steady_clock;

  // Throws InputError unless 0 < period_s <= 1.
  explicit RealTimeLoop(double period_s);

  // tick() -> bool (false ends the loop); `stop` (may be null) is checked before every tick.
  template <class Tick>
  void Run(long max_ticks, const std::atomic<bool>* stop, Tick&& tick) {
    const Clock::time_point start = Clock::now();
    Clock::time_point due = start;
    for (long k = 0; k < max_ticks; ++k) {
      if (stop != nullptr && stop->load(std::memory_order_relaxed)) break;
      std::this_thread::sleep_until(due);
      const Clock::time_point begin = Clock::now();
      const bool more = tick();
      const Clock::time_point end = Clock::now();
      const double work_s = std::chrono::duration<double>(end - begin).count();
      ++stats_.ticks;
      stats_.total_tick_s += work_s;
      stats_.max_tick_s = std::max(stats_.max_tick_s, work_s);
      due += period_;
      if (end > due) {
        ++stats_.overruns;
        stats_.missed_periods += static_cast<long>((end - due) / period_);
        due = end;
      }
      if (!more) break;
    }
    stats_.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  }

  const LoopStats& stats() const { return stats_; }
  double period_s() const { return std::chrono::duration<double>(period_).count(); }

 private:
  Clock::duration period_;
  LoopStats stats_;
};

}  // namespace lipwalk::hardware
