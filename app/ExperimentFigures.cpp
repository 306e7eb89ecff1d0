#include "app/ExperimentFigures.h"

#include <cmath>

#include "plot/Charts.h"

namespace eurosim::app {
namespace {
using experiment::FigureData;

plot::BoxPlotFigure box_plot(const FigureData& f) {
  plot::BoxPlotFigure out;
  out.title = f.title;
  out.y_label = f.y_label;
  for (const experiment::BoxPanel& p : f.boxes) {
    plot::BoxPanel panel;
    panel.title = p.title;
    panel.boxes = p.boxes;  // the chart model's box items
    if (!std::isnan(p.reference)) panel.reference = p.reference;
    panel.reference_label = p.reference_label;
    out.panels.push_back(std::move(panel));
  }
  out.columns = out.panels.size() <= 2 ? static_cast<int>(out.panels.size()) : 3;
  std::size_t most = 0;
  for (const plot::BoxPanel& p : out.panels) most = std::max(most, p.boxes.size());
  out.panel_width = std::max(360, static_cast<int>(most) * 44 + 90);
  return out;
}

plot::HeatMapFigure heat_map(const FigureData& f) {
  plot::HeatMapFigure out;
  out.title = f.title;
  out.colour_label = "weight";
  out.row_names = f.weights.row_names;
  for (const int run : f.weights.column_runs) out.column_names.push_back(std::to_string(run));
  for (Eigen::Index r = 0; r < f.weights.values.rows(); ++r) {
    std::vector<double> row;
    for (Eigen::Index c = 0; c < f.weights.values.cols(); ++c) row.push_back(f.weights.values(r, c));
    out.values.push_back(std::move(row));
  }
  if (out.column_names.size() > 40) out.cell_width = 14;  // 100 runs still fit a screen
  return out;
}

plot::LineFigure curves(const FigureData& f) {
  plot::LineFigure out;
  out.title = f.title;
  out.x_label = "episodes";
  out.y_label = f.y_label;
  out.columns = f.curves.size() >= 6 ? 3 : 2;
  out.legend = false;
  for (const experiment::CurvePanel& p : f.curves) {
    plot::LinePanel panel;
    panel.title = p.title;
    for (std::size_t i = 0; i < p.lines.size(); ++i) {
      const experiment::CurveLine& l = p.lines[i];
      plot::LineSeries s;
      s.label = l.label;
      s.x = l.x;
      s.y = l.mean;
      s.lo = l.lo;
      s.hi = l.hi;
      s.colour = plot::palette(i);
      panel.series.push_back(std::move(s));
    }
    out.panels.push_back(std::move(panel));
  }
  if (out.columns == 3) {
    out.panel_width = 360;
    out.panel_height = 240;
  }
  return out;
}

plot::StackedBarFigure stacks(const FigureData& f) {
  plot::StackedBarFigure out;
  out.title = f.title;
  for (const experiment::StackPanel& p : f.stacks) out.panels.push_back({p.title, p.bars, p.segments, p.shares});
  return out;
}

plot::Rendered render(const FigureData& f) {
  switch (f.kind) {
    case FigureData::Kind::BoxPlot: return plot::render(box_plot(f));
    case FigureData::Kind::WeightHeatMap: return plot::render(heat_map(f));
    case FigureData::Kind::LearningCurves: return plot::render(curves(f));
    case FigureData::Kind::ChoiceBars: return plot::render(stacks(f));
  }
  return {};
}

}  // namespace

std::string draw_figure(const FigureData& figure, const std::string& path) {
  const plot::Rendered r = render(figure);
  if (!r.ok()) return path + ": " + r.error;
  return plot::write_png(path, *r.canvas);
}

}  // namespace eurosim::app
