#include "tethersim/control/object_estimate.h"

namespace tethersim {

SupportSet GroundSupport(const std::vector<GroundContact>& contacts, double gap_m) {
  std::vector<Eigen::Vector3d> points;
  for (const GroundContact& c : contacts)
    if (c.depth_m >= -gap_m) points.push_back(c.p_W_m);
  return ClassifySupport(points, gap_m);
}

ObjectEstimator::ObjectEstimator(const Eigen::Vector3d& p_pivot_B, const Eigen::Vector3d& p_ref_B, double filter_s,
                                 double dt_s, double contact_gap_m, double rolling_radius_m)
    : p_pivot_B_(p_pivot_B),
      p_ref_B_(p_ref_B),
      filter_s_(filter_s),
      dt_s_(dt_s),
      contact_gap_m_(contact_gap_m),
      rolling_radius_m_(rolling_radius_m) {}

Eigen::Vector3d ObjectEstimator::Smooth(const Eigen::Vector3d& state, const Eigen::Vector3d& value) const {
  if (!started_ || filter_s_ <= 0) return value;
  return state + (dt_s_ / (filter_s_ + dt_s_)) * (value - state);
}

const ObjectEstimate& ObjectEstimator::Update(const BlockState& block, const std::vector<GroundContact>& contacts,
                                              const std::vector<const TetherReading*>& readings) {
  e_.R_WB = block.R_WB.toRotationMatrix();
  e_.p_com_W = block.p_WB_m;
  const bool rolls = rolling_radius_m_ > 0;
  e_.p_pivot_W = rolls ? Eigen::Vector3d(block.p_WB_m - rolling_radius_m_ * Eigen::Vector3d::UnitZ())
                       : Eigen::Vector3d(block.p_WB_m + e_.R_WB * p_pivot_B_);
  e_.p_ref_W = block.p_WB_m + e_.R_WB * p_ref_B_;
  const Eigen::Vector3d v_ref = block.v_WB_m_s + block.w_WB_rad_s.cross(e_.p_ref_W - block.p_WB_m);
  e_.v_ref_W = Smooth(e_.v_ref_W, v_ref);
  e_.w_W = Smooth(e_.w_W, block.w_WB_rad_s);
  e_.support = GroundSupport(contacts, contact_gap_m_);
  e_.tethers.resize(readings.size());
  u_state_.resize(readings.size(), Eigen::Vector3d::UnitX());
  for (std::size_t k = 0; k < readings.size(); ++k) {
    const TetherReading& r = *readings[k];
    TetherEstimate& t = e_.tethers[k];
    const Eigen::Vector3d u = r.u_block.norm() > 1e-9 ? Eigen::Vector3d(r.u_block.normalized()) : Eigen::Vector3d::UnitX();
    u_state_[k] = Smooth(u_state_[k], u);
    t.u_W = u_state_[k].norm() > 1e-9 ? Eigen::Vector3d(u_state_[k].normalized()) : Eigen::Vector3d::UnitX();
    t.p_attach_W = r.p_block_attach_m;
    t.tension_N = r.tension_N;
  }
  started_ = true;
  return e_;
}

}  // namespace tethersim
