// The columns of a run's tables (timeseries.csv, tether_links.csv) and how
// many rows it writes, from the scenario alone: Simulation writes these
// columns, and EstimateRunOutput counts them without building a world. The
// names carry their units (time_s, block_x_m, <tether>_tension_N, ...).
#pragma once

#include <string>
#include <vector>

#include "tethersim/scenario/scenario.h"

namespace tethersim {

// Whether a robot's built-in commands are wheel torques [N m] (its tether's
// tracker is a torque tracker) rather than wheel speeds [rad/s] (a velocity
// tracker, a station keeper): its command column's unit.
bool TorqueCommanded(const Scenario& s, int robot);

// timeseries.csv's header, in order.
std::vector<std::string> TimeseriesColumns(const Scenario& s);
// tether_links.csv's header: time_s and every joint's x, y, z of every tether.
std::vector<std::string> LinkColumns(const Scenario& s);

// Physics steps between two rows (output.rate_hz over solver.time_step_s, at least 1).
long OutputEvery(const Scenario& s);
// Rows of a run that lasts its duration_s: the first at t = 0, then one per
// OutputEvery steps (a run that stops when settled adds its last step's row).
long OutputRows(const Scenario& s);

}  // namespace tethersim
