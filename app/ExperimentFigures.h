#pragma once
/// Draws an experiment report's figures (core/experiment computes them, plot/ draws them).
#include <string>

#include "core/experiment/Report.h"

namespace eurosim::app {

/// Renders `figure` and writes it as a PNG to `path`; empty on success, else the error (naming the file).
std::string draw_figure(const experiment::FigureData& figure, const std::string& path);

}  // namespace eurosim::app
