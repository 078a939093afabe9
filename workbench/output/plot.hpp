// Plots through gnuplot (Debian's gnuplot-nox): each plot is saved as PNG and SVG next to the
// data and script that made it, so a figure can be regenerated or restyled by hand.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sb {

struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "lines"; // gnuplot style: "lines", "points", "linespoints"
  std::vector<double> y_high;  // when set: a shaded band between y (low) and y_high
};

struct Plot {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool logx = false, logy = false;
};

/// Writes <stem>.dat, <stem>.gp, <stem>.png and <stem>.svg. Throws RunError when gnuplot fails.
void render_plot(const Plot& plot, const std::filesystem::path& stem);

} // namespace sb
