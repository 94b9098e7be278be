#include "tethersim/app/run_metrics.h"

#include <algorithm>
#include <cmath>

namespace tethersim {

void RunningStats::Add(double x) {
  ++n_;
  const double d = x - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (x - mean_);
  sum_sq_ += x * x;
  if (n_ == 1) {
    min_ = max_ = x;
  } else {
    min_ = std::min(min_, x);
    max_ = std::max(max_, x);
  }
}

double RunningStats::std() const { return n_ > 1 ? std::sqrt(m2_ / static_cast<double>(n_ - 1)) : 0.0; }
double RunningStats::rms() const { return n_ > 0 ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0; }

}  // namespace tethersim
