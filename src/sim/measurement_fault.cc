#include "sim/measurement_fault.h"

#include <limits>

namespace lipwalk::sim {

void CorruptMeasurement(long fault_tick, control::Measurement* m) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  const double value = bad[fault_tick % 3];
  const int joint = static_cast<int>(fault_tick % control::kActuatorCount);
  switch (fault_tick % 5) {
    case 0: m->joint_position_rad(joint) = value; break;
    case 1: m->joint_velocity_radps(joint) = value; break;
    case 2: m->imu_orientation_W.coeffs()(static_cast<int>(fault_tick % 4)) = value; break;
    case 3: m->imu_angular_velocity_B(static_cast<int>(fault_tick % 3)) = value; break;
    default: m->base_position_W(static_cast<int>(fault_tick % 3)) = value; break;
  }
}

void MeasurementFaultInjector::BeforeStep(TickContext& tick) {
  if (fault_.ticks <= 0 || ticks_done_ >= fault_.ticks) return;
  if (tick.measurement->time_s < fault_.t_s - 1e-9) return;
  corrupted_ = *tick.measurement;
  CorruptMeasurement(ticks_done_++, &corrupted_);
  tick.measurement = &corrupted_;
}

}  // namespace lipwalk::sim
