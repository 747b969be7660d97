#pragma once
// What one walk is asked to do is a configuration (config::WalkConfig): the simulation reads its
// sim (duration, seed, scene, log rate, clean stop), command, disturbances and world (friction,
// terrain, payload, sensor noise, actuation latency, measurement fault) sections as they are; the
// controller gets its settings separately (control::WalkingSettings). The names below are the
// configuration's own structs, not copies.

#include "config/walk_config.h"

namespace lipwalk::sim {

using config::CommandSegment;
using config::Disturbance;
using config::MeasurementFault;
using config::Payload;
using config::Sensors;
using config::Terrain;
using config::TerrainKind;
using config::WalkConfig;
using config::WorldConfig;

}  // namespace lipwalk::sim
