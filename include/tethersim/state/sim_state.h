// Plain read-outs of the simulated world, in world coordinates (x along the
// pulling direction, z up) and SI units: what the world returns and the
// controllers read. No Bullet types.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace tethersim {

struct BlockState {
  Eigen::Vector3d p_WB_m = Eigen::Vector3d::Zero();        // centre of mass
  Eigen::Quaterniond R_WB = Eigen::Quaterniond::Identity();       // orientation
  double angle_rad;              // tilt about world +y (negative tips the top toward -x)
  double roll_rad, pitch_rad, yaw_rad;  // R_WB = Rz(yaw) Ry(pitch) Rx(roll)
  Eigen::Vector3d v_WB_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB_rad_s = Eigen::Vector3d::Zero();
};

// A point where the block touches the ground, from the physics' contact
// manifold after the last step.
struct GroundContact {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();        // on the block's surface
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();          // unit normal pushing into the block
  double normal_force_N;        // the last step's normal impulse over the time step
  double depth_m;               // penetration (> 0) or gap (< 0)
};

struct TetherReading {
  double block_end_N;                 // force magnitude at the block-end sensor
  double far_end_N;                   // force magnitude at the far-end sensor
  double tension_N;                   // mean of the two end sensors (as in the thesis)
  Eigen::Vector3d f_block_N = Eigen::Vector3d::Zero();          // force the tether exerts on the block
  Eigen::Vector3d u_block = Eigen::Vector3d::Zero();            // unit direction of the tether leaving the block attachment
  Eigen::Vector3d p_block_attach_m = Eigen::Vector3d::Zero();   // world position of the block attachment
  Eigen::Vector3d p_far_attach_m = Eigen::Vector3d::Zero();     // world position of the far attachment
  double stretch;                     // total joint separation / nominal length
  double spring_extension_m;          // spring in series (0 when there is none)
  // winch end (0 for another end): the tether's length now (chain and the
  // rope paid out), the rope's reel-in speed, the motor's torque (reel-in positive)
  double winch_length_m = 0.0;
  double winch_speed_m_s = 0.0;
  double winch_torque_N_m = 0.0;
};

struct RobotState {
  Eigen::Vector3d p_m = Eigen::Vector3d::Zero();           // chassis centre
  double heading_rad;            // about world +z
  double forward_speed_m_s;      // along the heading
  double yaw_rate_rad_s;         // turning rate about world +z
  Eigen::Vector3d p_hitch_m = Eigen::Vector3d::Zero();     // world position of the hitch
  double wheel_speed_rad_s[4];   // front-left, front-right, rear-left, rear-right; forward positive
  double wheel_torque_N_m[4];    // motor torque applied in the last step; forward positive
};

// A state the run must stop on (NaN, runaway speed, tether torn apart).
struct Fault {
  double t_s;
  std::string body;       // "block", "tether1 link 3", "robot2 chassis"
  std::string quantity;   // "position", "speed_m_s", "stretch", "distance_m"
  double value;
  std::string ToString() const;
};

}  // namespace tethersim
