#pragma once
/// Sample statistics shared by the learning curves, box plots and reports (one type for a box's numbers).
#include <cstddef>
#include <vector>

namespace eurosim {

/// Trailing moving average: out[i] = mean of v[max(0, i − window + 1) .. i], so out has v's size and the
/// first points average what exists so far. [Limit: window >= 1]
std::vector<double> moving_average(const std::vector<double>& v, int window);

/// Minimum, quartiles and maximum of a sample, for a box plot. Quartiles interpolate linearly between order
/// statistics at position (n − 1)·p (NumPy's default, R's type 7). All zero with count 0 for no values.
struct FiveNumberSummary {
  double min = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double max = 0.0;
  int count = 0;
};
FiveNumberSummary five_number_summary(std::vector<double> values);

/// Mean of v[from, to). [Limit: from < to <= v.size()]
double mean_of(const std::vector<double>& v, std::size_t from, std::size_t to);

}  // namespace eurosim
