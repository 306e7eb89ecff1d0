#include "plot/Axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace eurosim::plot {

float Axis::to_px(double value) const {
  const double span = hi - lo;
  const double t = span != 0 ? (value - lo) / span : 0.5;
  return static_cast<float>(px_lo + t * (static_cast<double>(px_hi) - px_lo));
}

}  // namespace eurosim::plot
