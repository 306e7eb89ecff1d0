#pragma once
/// Small plots drawn with ImGui's draw list inside the current window: line charts (learning curves with
/// their moving average), heat maps (weights of features × runs, the thesis's figure 5.1) and box plots
/// (figure 5.2). Each reserves its area as one ImGui item and shows values under the cursor as a tooltip.
#include <string>
#include <vector>

#include "render/Theme.h"

namespace eurosim::render {

struct LineSeries {
  std::string name;
  std::vector<double> values;  ///< y at x = 0, 1, 2, ...
  Rgba colour;
  float width_px = 1.5f;
};

/// A line chart of `series` over a shared x axis, with y from the data's range (or [y_min, y_max] when
/// y_min < y_max). `x_label` names x; `x_scale` converts indices to its units for the tooltip.
void line_chart(const char* id, const std::vector<LineSeries>& series, float height_px, const char* x_label,
                double x_scale, double y_min = 0.0, double y_max = 0.0);

/// A heat map of `values` (rows × columns, row-major) with a diverging colour scale symmetric about 0:
/// blue for negative, white for 0, red for positive. Rows are labelled on the left.
void heat_map(const char* id, const std::vector<std::string>& row_names, const std::vector<std::string>& column_names,
              const std::vector<double>& values, float cell_height_px);

/// One box: minimum, quartiles, median and maximum.
struct Box {
  std::string name;
  double min = 0.0;
  double q1 = 0.0;
  double median = 0.0;
  double q3 = 0.0;
  double max = 0.0;
};

/// Box plots side by side on a shared y axis, with an optional reference line (e.g. the optimum).
void box_plot(const char* id, const std::vector<Box>& boxes, float height_px, const char* y_label,
              double reference = 0.0, bool show_reference = false);

/// The diverging colour of `v` on the scale [-limit, limit]. [Limit: limit > 0]
Rgba diverging_colour(double v, double limit);

}  // namespace eurosim::render
