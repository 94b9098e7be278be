// One run of a scenario: the world, the controllers, and the samples written
// at the output rate, until the duration ends or a limit is broken.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tethersim/app/run_metrics.h"
#include "tethersim/scenario/scenario.h"
#include "tethersim/world/world.h"

namespace tethersim {

class ControllerBank;

struct RunResult {
  long steps = 0;
  double sim_s = 0.0;
  double wall_s = 0.0;
  std::optional<Fault> fault;
  BlockState final_block;
  RunMetrics metrics;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& s);
  ~Simulation();

  // Columns of a timeseries row, with units in their names.
  const std::vector<std::string>& columns() const { return columns_; }
  // Columns of a tether_links.csv row.
  std::vector<std::string> link_columns() const;

  using RowSink = std::function<void(const std::vector<double>&)>;
  using Progress = std::function<void(double sim_s, long steps)>;
  // Runs to the end. rows and links (either may be empty) receive a sample at
  // t = 0 and then at the output rate; progress is called about every 1000 steps.
  RunResult Run(const RowSink& rows, const RowSink& links, const Progress& progress);

  World& world() { return world_; }

 private:
  void Sample(std::vector<double>* row) const;
  void SampleLinks(std::vector<double>* row) const;

  const Scenario scenario_;
  World world_;
  Eigen::Vector3d pivot_B_;   // the pivot edge's midpoint, block frame
  std::unique_ptr<ControllerBank> control_;
  std::vector<std::string> columns_;
};

}  // namespace tethersim
