// What one run writes into its folder, in bytes, estimated from the scenario
// alone (no world is built: a sweep asks it of every run before it starts).
#pragma once

#include "tethersim/scenario/scenario.h"

namespace tethersim {

struct OutputEstimate {
  double timeseries_bytes = 0;   // timeseries.csv (or .csv.gz)
  double links_bytes = 0;        // tether_links.csv (or .csv.gz)
  double other_bytes = 0;        // summary.json, scene.json, resolved_scenario.yaml, the mesh copy
  double total_bytes() const { return timeseries_bytes + links_bytes + other_bytes; }
};

// What one run of s writes: each table's header exactly, and its rows x
// columns x the measured bytes per cell, times the measured gzip ratio with
// output.compress; the other files from measured sizes. A run that stops
// early (a fault, control.stop_after_settled_s) writes less.
OutputEstimate EstimateRunOutput(const Scenario& s);

}  // namespace tethersim
