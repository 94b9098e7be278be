// The bilateral rows the solver takes out of Bullet's iterations and solves
// together and exactly in each of them: the tethers' end pins and a winch's
// weld (docs/tether-construction.md, direct pins). Their coupling, the change
// of each row's velocity per unit impulse on each (J M^-1 J^T, m/s per N s;
// rad/s per N m s for a weld's angular rows), is built and factored (Eigen's
// dense LDL^T: three rows a pin, a few pins a scene) once per step from the
// Jacobians and unit responses Bullet has set up; each iteration then solves
// it against every other row's current impulse. Internal to the world library.
#pragma once

#include <BulletDynamics/ConstraintSolver/btSolverBody.h>
#include <Eigen/Dense>

#include <tuple>
#include <vector>

class btMultiBody;

namespace tethersim {

class DirectRowSolve {
 public:
  // One body's part of a row: a multibody's stretch of the solver's arrays
  // (ndof entries each), or a rigid solver body's linear and angular parts.
  // A side on neither (the world, a fixed body) has both null.
  struct Side {
    btMultiBody* multibody = nullptr;
    const btScalar* jacobian = nullptr;        // what the row reads of the body's velocities
    const btScalar* unit_response = nullptr;   // M^-1 J^T: the velocities a unit impulse gives
    btScalar* delta_velocity = nullptr;        // the body's velocity change since the step began
    int ndof = 0;
    btSolverBody* body = nullptr;
    btVector3 normal{0, 0, 0};
    btVector3 relpos_x_normal{0, 0, 0};   // (r x n): what the row reads of the body's turning
    btVector3 angular{0, 0, 0};           // I^-1 (r x n): how the row's impulse turns the body
  };
  // A row in Bullet's units: its equation is (rhs - impulse cfm) / jac_diag_inv
  // = the change of J v, its impulse (N s) kept in the pool row's own field.
  struct Row {
    Side side[2];
    btScalar* impulse;
    btScalar rhs, cfm, jac_diag_inv, lower, upper;
  };

  void Clear() { rows_.clear(); }
  void Add(const Row& row) { rows_.push_back(row); }
  bool empty() const { return rows_.empty(); }
  int size() const { return static_cast<int>(rows_.size()); }
  const std::vector<Row>& rows() const { return rows_; }
  // Builds and factors the coupling; false (and no rows) if it is singular:
  // nearly redundant rows (two pins between one pair of bodies) leave a tiny
  // pivot and would take huge steps.
  bool Factor();
  // One exact solve, each row then clamped to its limits; returns, as
  // Bullet's rows do, the largest squared velocity change it made.
  btScalar Solve();
  // An impulse (N s; N m s on an angular row) on one side: the body's
  // velocity change in the solver's arrays (and a multibody's own).
  static void ApplyImpulse(const Side& side, btScalar impulse);

 private:
  // Which rows' sides share a body: rebuilt when the rows' bodies change.
  void BuildStructure();

  std::vector<Row> rows_;
  // Each row's two bodies (null: the world or a fixed body), now and as last structured.
  std::vector<const void*> keys_, structure_keys_;
  // Each moving body's sides, grouped by body: (body, row, side).
  std::vector<std::tuple<const void*, int, int>> on_body_;
  // One coupling term: the two sides (indices into on_body_) and where it
  // adds (row >= column); a row's two sides on one body push each other, and
  // the term adds twice.
  struct Entry {
    int reading, pushing, row, col;
    bool twice;
  };
  std::vector<Entry> entries_;
  Eigen::MatrixXd matrix_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::VectorXd residual_, step_;
};

}  // namespace tethersim
