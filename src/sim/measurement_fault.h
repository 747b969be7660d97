#pragma once
// Invalid measurements injected between the backend and the controller (a broken sensor or bus,
// the configuration's world.measurement_fault): from the fault's time on, for its number of
// ticks, one field per tick of the measurement the controller gets is NaN or +-Inf.

#include "control/robot_io.h"
#include "sim/scenario.h"
#include "sim/walk_loop.h"

namespace lipwalk::sim {

class MeasurementFaultInjector final : public LoopPart {
 public:
  explicit MeasurementFaultInjector(const MeasurementFault& fault) : fault_(fault) {}
  void BeforeStep(TickContext& tick) override;

 private:
  MeasurementFault fault_;
  int ticks_done_ = 0;
  control::Measurement corrupted_;
};

// Makes one field of `m` NaN or +-Inf: the fault's `fault_tick`-th, cycling through the encoders,
// the joint rates, the IMU orientation, the gyro and the base estimate.
void CorruptMeasurement(long fault_tick, control::Measurement* m);

}  // namespace lipwalk::sim
