#include "tethersim/world/world.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "world/bullet_scene.h"

namespace tethersim {

std::string Fault::ToString() const {
  std::ostringstream os;
  os.precision(6);
  os << "simulation stopped at t = " << t_s << " s: " << body << " " << quantity << " = " << value;
  return os.str();
}

World::World(const Scenario& scenario) : scene_(std::make_unique<BulletScene>(scenario)) {}
World::~World() = default;

void World::Step() { scene_->Step(); }
double World::time_s() const { return scene_->t_s; }
long World::steps() const { return scene_->steps; }
double World::time_step_s() const { return scene_->dt_s; }
int World::solver_iterations() const { return scene_->solver_iterations; }
BlockState World::Block() const { return scene_->Block(); }
std::vector<GroundContact> World::BlockGroundContacts() const { return scene_->BlockGroundContacts(); }
int World::num_tethers() const { return static_cast<int>(scene_->tethers.size()); }
int World::num_robots() const { return static_cast<int>(scene_->robots.size()); }
const TetherReading& World::Tether(int i) const { return scene_->readings.at(static_cast<std::size_t>(i)); }
RobotState World::Robot(int i) const { return scene_->robots.at(static_cast<std::size_t>(i))->State(); }
std::vector<Eigen::Vector3d> World::TetherPoints(int i) const {
  return scene_->tethers.at(static_cast<std::size_t>(i))->JointPoints();
}
void World::CommandWheelSpeeds(int robot, double left_rad_s, double right_rad_s) {
  scene_->robots.at(static_cast<std::size_t>(robot))->CommandSpeeds(left_rad_s, right_rad_s);
}
void World::CommandWheelTorques(int robot, double left_N_m, double right_N_m) {
  scene_->robots.at(static_cast<std::size_t>(robot))->CommandTorques(left_N_m, right_N_m);
}
void World::CommandFarEndForce(int tether, const Eigen::Vector3d& f_N) {
  TetherChain& t = *scene_->tethers.at(static_cast<std::size_t>(tether));
  if (!t.CommandEndForce(f_N)) throw std::invalid_argument(t.name() + ": its far end is not a force end");
}
void World::CommandFarEndPoint(int tether, const Eigen::Vector3d& p_m) {
  TetherChain& t = *scene_->tethers.at(static_cast<std::size_t>(tether));
  if (!t.CommandEndPoint(p_m)) throw std::invalid_argument(t.name() + ": its far end is not a fixed or path end");
}
namespace {
TetherChain& WinchOf(BulletScene& scene, int tether, bool (TetherChain::*command)(double), double value) {
  TetherChain& t = *scene.tethers.at(static_cast<std::size_t>(tether));
  if (!std::isfinite(value)) throw std::invalid_argument(t.name() + ": a winch command must be finite");
  if (!(t.*command)(value)) throw std::invalid_argument(t.name() + ": its far end is not a winch");
  return t;
}
}  // namespace
void World::CommandWinchTorque(int tether, double torque_N_m) {
  WinchOf(*scene_, tether, &TetherChain::CommandWinchTorque, torque_N_m);
}
void World::CommandWinchSpeed(int tether, double speed_rad_s) {
  WinchOf(*scene_, tether, &TetherChain::CommandWinchSpeed, speed_rad_s);
}
void World::CommandWinchBrake(int tether, bool on) {
  TetherChain& t = *scene_->tethers.at(static_cast<std::size_t>(tether));
  if (!t.CommandWinchBrake(on)) throw std::invalid_argument(t.name() + ": its far end is not a winch");
}
const std::optional<Fault>& World::fault() const { return scene_->fault; }

}  // namespace tethersim
