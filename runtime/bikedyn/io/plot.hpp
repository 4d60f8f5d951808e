// PNG plots through gnuplot (Debian package gnuplot-nox). Missing gnuplot is reported,
// never fatal: the CSV next to the plot holds the same numbers.
#pragma once

#include <string>
#include <vector>

namespace bikedyn {

struct PlotSeries {
  std::string title;
  std::vector<double> x, y;
  std::string style = "lines";  // "lines", "dashed", "points" (filled), "circles" (open), "dots"
  int axis = 1;                 // 1: left y axis, 2: right y axis
  std::string color;            // gnuplot colour name or "#rrggbb"; empty: automatic
  double width = 2.0;
};

struct PlotSpec {
  std::string title, xlabel, ylabel, y2label;
  std::vector<PlotSeries> series;
  int width = 1100, height = 650;
  bool zero_line = false;       // a thin horizontal line at y = 0
  std::string extra;            // further gnuplot commands (ranges, keys)
};

// Writes `png` (and `png` + ".gp", the script, and its data files next to it).
// Returns false and sets *why if gnuplot is unavailable or failed.
bool plot_png(const PlotSpec& spec, const std::string& png, std::string* why);

}  // namespace bikedyn
