#include "hardware/realtime_loop.h"

#include <string>

#include "common/error.h"

namespace lipwalk::hardware {

RealTimeLoop::RealTimeLoop(double period_s) {
  if (!(period_s > 0.0 && period_s <= 1.0)) {
    throw InputError("real-time loop: period " + std::to_string(period_s) + " s outside (0, 1] s");
  }
  period_ = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s));
}

}  // namespace lipwalk::hardware
