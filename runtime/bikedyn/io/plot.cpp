#include "bikedyn/io/plot.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace bikedyn {

namespace {
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}
}  // namespace

bool plot_png(const PlotSpec& spec, const std::string& png, std::string* why) {
  const std::string script = png + ".gp";
  const std::string data = png + ".dat";
  {
    std::ofstream d(data);
    if (!d) {
      if (why) *why = "cannot write " + data;
      return false;
    }
    // One gnuplot data block per series, separated by two blank lines (index k).
    for (const auto& s : spec.series) {
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) d << fmt::format("{:.12g} {:.12g}\n", s.x[i], s.y[i]);
        else d << "\n";
      }
      d << "\n\n";
    }
  }
  std::ofstream g(script);
  if (!g) {
    if (why) *why = "cannot write " + script;
    return false;
  }
  g << fmt::format("set terminal pngcairo size {},{} enhanced font 'Sans,11'\n", spec.width, spec.height);
  g << "set output " << quote(png) << "\n";
  g << "set title " << quote(spec.title) << " noenhanced\n";
  g << "set xlabel " << quote(spec.xlabel) << " noenhanced\n";
  g << "set ylabel " << quote(spec.ylabel) << " noenhanced\n";
  g << "set grid\nset key outside right top noenhanced\n";
  bool y2 = false;
  for (const auto& s : spec.series) y2 |= s.axis == 2;
  if (y2) g << "set y2label " << quote(spec.y2label) << " noenhanced\nset ytics nomirror\nset y2tics\n";
  if (spec.zero_line) g << "set xzeroaxis lt -1 lw 1\n";
  g << spec.extra << "\n";
  g << "plot ";
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const auto& s = spec.series[k];
    std::string style;
    if (s.style == "points") style = "with points pt 7 ps 1.0";
    else if (s.style == "circles") style = "with points pt 6 ps 1.6 lw 1.5";
    else if (s.style == "dots") style = "with points pt 7 ps 0.4";
    else if (s.style == "dashed") style = fmt::format("with lines dt 2 lw {}", s.width);
    else style = fmt::format("with lines lw {}", s.width);
    if (!s.color.empty()) style += " lc rgb " + quote(s.color);
    g << (k ? ", \\\n     " : "") << quote(data) << " index " << k << " using 1:2 " << style
      << (s.axis == 2 ? " axes x1y2" : "") << " title " << quote(s.title);
  }
  g << "\n";
  g.close();
  const std::string cmd = "gnuplot " + quote(script) + " 2>" + quote(script + ".log");
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    if (why) *why = "gnuplot failed or is not installed (apt-get install gnuplot-nox); see " + script + ".log";
    return false;
  }
  std::remove((script + ".log").c_str());
  return true;
}

}  // namespace bikedyn
