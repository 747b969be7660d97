#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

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
  for (const char* box : {"terrain_level", "terrain_shape"}) {
    const int geom = mj_name2id(&m, mjOBJ_GEOM, box);
    if (geom >= 0) ground.push_back(geom);
  }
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
        cells_y_(static_cast<int>(std::ceil(2.0 * ry_ / cell_)) + 1) {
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
    if (terrain_.kind != TerrainKind::kBumps || x < terrain_.start_x_m) {
      return ShapeGroundHeight_m(terrain_, x, y);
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
  std::vector<double> cell_height_;
};

// A box geom of the scene placed (centre, orientation, half sizes) and made to collide as the
// floor does.
void PlaceBox(mjModel& m, int geom, int floor_geom, const Eigen::Vector3d& centre_W,
              const Eigen::Quaterniond& orientation_W, const Eigen::Vector3d& half_size_m) {
  for (int i = 0; i < 3; ++i) {
    m.geom_pos[3 * geom + i] = centre_W(i);
    m.geom_size[3 * geom + i] = half_size_m(i);
  }
  m.geom_quat[4 * geom + 0] = orientation_W.w();
  m.geom_quat[4 * geom + 1] = orientation_W.x();
  m.geom_quat[4 * geom + 2] = orientation_W.y();
  m.geom_quat[4 * geom + 3] = orientation_W.z();
  m.geom_rbound[geom] = half_size_m.norm();
  m.geom_contype[geom] = m.geom_contype[floor_geom];
  m.geom_conaffinity[geom] = m.geom_conaffinity[floor_geom];
}

// Level ground, slopes and steps as boxes over the height field's extent: flat for x below
// start_x_m (the level box, top at z = 0), then the shape box whose top face is the terrain's
// surface (ShapeGroundHeight_m). The height field stops colliding and is hidden.
void BuildShapeTerrain(const Terrain& terrain, int field_geom, robot::RobotModel* world) {
  mjModel& m = world->mutable_mj();
  const int level = mj_name2id(&m, mjOBJ_GEOM, "terrain_level");
  const int shape = mj_name2id(&m, mjOBJ_GEOM, "terrain_shape");
  if (level < 0 || shape < 0 || m.geom_type[level] != mjGEOM_BOX ||
      m.geom_type[shape] != mjGEOM_BOX) {
    throw InputError(
        "model file '" + world->path() + "': world.terrain.kind " + config::ToString(terrain.kind) +
        " needs box geoms 'terrain_level' and 'terrain_shape' (models/scene_terrain.xml)");
  }
  const int floor = world->floor_geom();
  const int field = m.geom_dataid[field_geom];
  const double x_min = m.geom_pos[3 * field_geom] - m.hfield_size[4 * field];
  const double x_max = m.geom_pos[3 * field_geom] + m.hfield_size[4 * field];
  const double half_width = m.hfield_size[4 * field + 1];
  const double y0 = m.geom_pos[3 * field_geom + 1];
  constexpr double kHalfThickness = 0.5;
  m.geom_contype[field_geom] = 0;
  m.geom_conaffinity[field_geom] = 0;
  m.geom_rgba[4 * field_geom + 3] = 0.0f;

  const double start = terrain.kind == TerrainKind::kFlat ? x_max : terrain.start_x_m;
  PlaceBox(m, level, floor, Eigen::Vector3d(0.5 * (x_min + start), y0, -kHalfThickness),
           Eigen::Quaterniond::Identity(),
           Eigen::Vector3d(0.5 * (start - x_min), half_width, kHalfThickness));
  if (terrain.kind == TerrainKind::kFlat) return;
  const double run = x_max - start;
  const double angle = terrain.slope_deg * M_PI / 180.0;
  switch (terrain.kind) {
    case TerrainKind::kSlope: {
      // Pitched by -angle about y: its x axis along the slope, rising with +x.
      const Eigen::Quaterniond q(Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY()));
      const double half_length = 0.5 * run / std::cos(angle);
      const Eigen::Vector3d centre = Eigen::Vector3d(start, y0, 0.0) +
                                     half_length * (q * Eigen::Vector3d::UnitX()) -
                                     kHalfThickness * (q * Eigen::Vector3d::UnitZ());
      PlaceBox(m, shape, floor, centre, q,
               Eigen::Vector3d(half_length, half_width, kHalfThickness));
      break;
    }
    case TerrainKind::kCrossSlope: {
      // Rolled by angle about x: rising toward +y, at z = 0 on y = 0.
      const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
      const Eigen::Vector3d centre = Eigen::Vector3d(start + 0.5 * run, 0.0, 0.0) -
                                     kHalfThickness * (q * Eigen::Vector3d::UnitZ());
      PlaceBox(m, shape, floor, centre, q,
               Eigen::Vector3d(0.5 * run, half_width / std::cos(angle), kHalfThickness));
      break;
    }
    case TerrainKind::kStep:
      PlaceBox(m, shape, floor,
               Eigen::Vector3d(start + 0.5 * run, y0, terrain.height_m - kHalfThickness),
               Eigen::Quaterniond::Identity(),
               Eigen::Vector3d(0.5 * run, half_width, kHalfThickness));
      break;
    case TerrainKind::kFlat:
    case TerrainKind::kBumps: break;
  }
}

void FillTerrain(const WalkConfig& config, int terrain_geom, robot::RobotModel* world) {
  const Terrain& terrain = config.world.terrain;
  mjModel& m = world->mutable_mj();
  if (terrain_geom < 0 || m.geom_type[terrain_geom] != mjGEOM_HFIELD) {
    throw InputError("model file '" + world->path() + "': world.terrain.kind " +
                     config::ToString(terrain.kind) +
                     " needs a height field geom named 'terrain' (use models/scene_terrain.xml)");
  }
  if (terrain.kind != TerrainKind::kBumps) {
    BuildShapeTerrain(terrain, terrain_geom, world);
    return;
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

double ShapeGroundHeight_m(const Terrain& terrain, double x, double y) {
  if (x < terrain.start_x_m) return 0.0;
  const double slope = std::tan(terrain.slope_deg * M_PI / 180.0);
  switch (terrain.kind) {
    case TerrainKind::kSlope: return (x - terrain.start_x_m) * slope;
    case TerrainKind::kCrossSlope: return y * slope;
    case TerrainKind::kStep: return terrain.height_m;
    case TerrainKind::kFlat:
    case TerrainKind::kBumps: break;
  }
  return 0.0;
}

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
