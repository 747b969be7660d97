#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "common/error.h"

namespace lipwalk::sim {
namespace {

// MuJoCo's XML parser is not documented as thread-safe: models are loaded one at a time, so that
// walks may run on several threads (each with its own models and data).
std::mutex& ModelLoadMutex() {
  static std::mutex mutex;
  return mutex;
}

void ApplyFriction(double friction, int terrain_geom, robot::RobotModel* world) {
  mjModel& m = world->mutable_mj();
  std::vector<int> ground{world->floor_geom(), world->foot_geom(robot::Side::kLeft),
                          world->foot_geom(robot::Side::kRight)};
  if (terrain_geom >= 0) ground.push_back(terrain_geom);
  for (int geom : ground) m.geom_friction[3 * geom] = friction;
}

void ApplyPayload(const Payload& payload, robot::RobotModel* world) {
  if (!payload.any()) return;
  mjModel& m = world->mutable_mj();
  const int torso = world->torso_body();
  const double mass = m.body_mass[torso];
  const double new_mass = mass + payload.mass_kg;
  if (!(new_mass > 0.0)) {
    throw InputError("world.payload.mass_kg: " + std::to_string(payload.mass_kg) +
                     " kg leaves the torso without mass");
  }
  m.body_mass[torso] = new_mass;
  for (int i = 0; i < 3; ++i) {
    m.body_inertia[3 * torso + i] *= new_mass / mass;
    m.body_ipos[3 * torso + i] += payload.com_offset_m[static_cast<std::size_t>(i)];
  }
  // Subtree masses and the other constants derived from the masses.
  robot::RobotData scratch(*world);
  mj_setConst(&m, &scratch.mj());
}

// The height field's placement in the world and the ground heights asked of it.
class TerrainHeights {
 public:
  TerrainHeights(const mjModel& m, int terrain_geom, const Terrain& terrain, std::uint64_t seed)
      : terrain_(terrain),
        field_(m.geom_dataid[terrain_geom]),
        rx_(m.hfield_size[4 * field_ + 0]),
        ry_(m.hfield_size[4 * field_ + 1]),
        x0_(m.geom_pos[3 * terrain_geom + 0]),
        y0_(m.geom_pos[3 * terrain_geom + 1]),
        cell_(std::max(terrain.cell_m, 1e-3)),
        cells_x_(static_cast<int>(std::ceil(2.0 * rx_ / cell_)) + 1),
        cells_y_(static_cast<int>(std::ceil(2.0 * ry_ / cell_)) + 1),
        slope_(std::tan(terrain.slope_deg * M_PI / 180.0)) {
    if (terrain.kind != TerrainKind::kBumps) return;
    // Bumps: one height per square cell, drawn row by row in a fixed order (seeded).
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> bump(0.0, terrain.height_m);
    cell_height_.resize(static_cast<std::size_t>(cells_x_) * cells_y_);
    for (double& h : cell_height_) h = bump(rng);
  }

  int field() const { return field_; }
  // World x, y of the field's sample (row r, column c).
  double x(const mjModel& m, int c) const {
    return x0_ + rx_ * (2.0 * c / (m.hfield_ncol[field_] - 1) - 1.0);
  }
  double y(const mjModel& m, int r) const {
    return y0_ + ry_ * (2.0 * r / (m.hfield_nrow[field_] - 1) - 1.0);
  }

  double HeightAt(double x, double y) const {
    // Flat (a terrain scene walked without terrain): no cell heights were drawn.
    if (terrain_.kind == TerrainKind::kFlat || x < terrain_.start_x_m) return 0.0;
    switch (terrain_.kind) {
      case TerrainKind::kSlope: return (x - terrain_.start_x_m) * slope_;
      case TerrainKind::kCrossSlope: return y * slope_;
      case TerrainKind::kStep: return terrain_.height_m;
      default: break;  // bumps
    }
    const int cx = std::clamp(static_cast<int>((x - (x0_ - rx_)) / cell_), 0, cells_x_ - 1);
    const int cy = std::clamp(static_cast<int>((y - (y0_ - ry_)) / cell_), 0, cells_y_ - 1);
    return cell_height_[static_cast<std::size_t>(cy) * cells_x_ + cx];
  }

 private:
  Terrain terrain_;
  int field_;
  double rx_, ry_, x0_, y0_;
  double cell_;
  int cells_x_, cells_y_;
  double slope_;
  std::vector<double> cell_height_;
};

void FillTerrain(const WalkConfig& config, int terrain_geom, robot::RobotModel* world) {
  const Terrain& terrain = config.world.terrain;
  mjModel& m = world->mutable_mj();
  if (terrain_geom < 0 || m.geom_type[terrain_geom] != mjGEOM_HFIELD) {
    throw InputError("model file '" + world->path() + "': world.terrain.kind " +
                     config::ToString(terrain.kind) +
                     " needs a height field geom named 'terrain' (use models/scene_terrain.xml)");
  }
  const TerrainHeights heights(m, terrain_geom, terrain, config.sim.seed);
  const int field = heights.field();
  const int rows = m.hfield_nrow[field];
  const int cols = m.hfield_ncol[field];
  const double elevation = m.hfield_size[4 * field + 2];
  const double z0 = m.geom_pos[3 * terrain_geom + 2];
  float* data = m.hfield_data + m.hfield_adr[field];
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double height = heights.HeightAt(heights.x(m, c), heights.y(m, r));
      // World height z0 + data * elevation. The field spans heights far beyond the terrains'
      // ranges (scene_terrain.xml: [-3, 3] m), so downhill and a step down are represented;
      // beyond that range the ground would stay level.
      const double normalized = std::clamp((height - z0) / elevation, 0.0, 1.0);
      data[r * cols + c] = static_cast<float>(normalized);
    }
  }
}

}  // namespace

void ApplyWorld(const WalkConfig& config, robot::RobotModel* world) {
  const int terrain_geom = mj_name2id(&world->mj(), mjOBJ_GEOM, "terrain");
  ApplyFriction(config.world.friction, terrain_geom, world);
  ApplyPayload(config.world.payload, world);
  if (config.world.terrain.kind == TerrainKind::kFlat && terrain_geom < 0) return;  // the floor
  FillTerrain(config, terrain_geom, world);
}

std::string ScenePath(const WalkConfig& config) {
  return config.sim.model.empty() ? robot::RobotModel::DefaultScenePath(config.robot)
                                  : config.sim.model;
}

WalkModels LoadWalkModels(const WalkConfig& config) {
  const std::string path = ScenePath(config);
  std::unique_lock<std::mutex> load_lock(ModelLoadMutex());
  WalkModels models{robot::RobotModel::Load(path, config.robot),
                    robot::RobotModel::Load(path, config.robot)};
  load_lock.unlock();
  ApplyWorld(config, &models.world);
  return models;
}

}  // namespace lipwalk::sim
