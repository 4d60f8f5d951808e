#include "bikedyn/io/eigen_plot.hpp"

#include "bikedyn/io/csv.hpp"
#include "bikedyn/io/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bikedyn {

bool plot_eigenvalues(const EigenvaluePlot& plot, const std::string& png, std::string* why) {
  PlotSpec spec;
  spec.title = plot.title;
  spec.xlabel = "forward speed v [m/s]";
  spec.ylabel = "eigenvalues: real part (solid), imaginary part (dashed) [1/s]";
  spec.zero_line = true;
  spec.width = 1200;
  spec.height = 750;
  for (const auto& c : plot.curves)
    spec.series.push_back({c.label, c.v, c.value, c.dots ? "dots" : c.imaginary ? "dashed" : "lines", 1, c.color,
                           c.width});
  for (const auto& r : plot.reference)
    spec.series.push_back({r.label, r.v, r.value, "points", 1, r.color.empty() ? "black" : r.color, 1.0});
  std::string extra = fmt::format("set xrange [{}:{}]\n", plot.v_min, plot.v_max);
  if (!plot.autoscale_y) extra += fmt::format("set yrange [{}:{}]\n", plot.y_min, plot.y_max);
  for (std::size_t i = 0; i < plot.marks.size(); ++i) {
    const auto& m = plot.marks[i];
    extra += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead lc rgb '#777777' dt 3\n", m.v);
    extra += fmt::format("set label {} at {},graph {} left offset 0.3,0 font 'Sans,9' noenhanced\n",
                         gnuplot_string(m.label), m.v, 0.97 - 0.04 * static_cast<double>(i));
  }
  spec.extra = extra;
  return plot_png(spec, png, why);
}

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

std::string speed_marks(const std::vector<SpeedMark>& marks) {
  std::string extra;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const auto& m = marks[i];
    extra += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead lc rgb '#777777' dt 3\n", m.v);
    extra += fmt::format("set label {} at {},graph {} left offset 0.3,0 font 'Sans,9' noenhanced\n",
                         gnuplot_string(m.label), m.v, 0.97 - 0.04 * static_cast<double>(i));
  }
  return extra;
}

bool second_differs(const ModeTrace& m) {
  for (std::size_t k = 0; k < m.second.size(); ++k)
    if (m.second[k].real() != m.first.at(k).real()) return true;
  return false;
}

}  // namespace

bool plot_real_parts(const ModeTracePlot& plot, const std::string& png, std::string* why) {
  PlotSpec spec;
  spec.title = plot.title;
  spec.xlabel = "forward speed v [m/s]";
  spec.ylabel = "real part of the eigenvalue [1/s] (positive: unstable)";
  spec.zero_line = true;
  spec.width = 1100;
  spec.height = 650;
  for (const auto& m : plot.modes) {
    std::vector<double> re;
    for (const auto& z : m.first) re.push_back(z.real());
    spec.series.push_back({m.label, m.v, re, "lines", 1, m.color, m.width});
    if (second_differs(m)) {
      std::vector<double> re2;
      for (std::size_t k = 0; k < m.second.size(); ++k)
        re2.push_back(m.second[k].real() != m.first[k].real() ? m.second[k].real() : std::nan(""));
      spec.series.push_back({m.label + " (second real root)", m.v, re2, "dashed", 1, m.color, m.width});
    }
  }
  spec.extra = fmt::format("set xrange [{}:{}]\n", plot.v_min, plot.v_max) + speed_marks(plot.marks);
  return plot_png(spec, png, why);
}

bool plot_frequencies(const ModeTracePlot& plot, const std::string& png, std::string* why) {
  PlotSpec spec;
  spec.title = plot.title;
  spec.xlabel = "forward speed v [m/s]";
  spec.ylabel = "frequency |Im|/(2 pi) [Hz]";
  spec.width = 1100;
  spec.height = 650;
  for (const auto& m : plot.modes) {
    std::vector<double> hz;
    bool any = false;
    for (const auto& z : m.first) {
      hz.push_back(z.imag() != 0.0 ? std::fabs(z.imag()) / kTwoPi : std::nan(""));
      any |= z.imag() != 0.0;
    }
    if (any) spec.series.push_back({m.label, m.v, hz, "lines", 1, m.color, m.width});
  }
  spec.extra = fmt::format("set xrange [{}:{}]\nset yrange [0:*]\n", plot.v_min, plot.v_max) + speed_marks(plot.marks);
  return plot_png(spec, png, why);
}

bool plot_root_locus(const ModeTracePlot& plot, const std::string& png, std::string* why) {
  if (!(plot.label_step > 0)) throw std::invalid_argument("plot_root_locus: label_step must be positive");
  PlotSpec spec;
  spec.title = plot.title;
  spec.xlabel = "real part [1/s]";
  spec.ylabel = "frequency |Im|/(2 pi) [Hz]";
  spec.width = 1100;
  spec.height = 800;
  std::string labels = "set yzeroaxis lt -1 lw 1\nset yrange [0:*]\n";
  for (const auto& m : plot.modes) {
    std::vector<double> re, hz, re2, hz2, mre, mhz;
    for (std::size_t k = 0; k < m.first.size(); ++k) {
      re.push_back(m.first[k].real());
      hz.push_back(std::fabs(m.first[k].imag()) / kTwoPi);
      if (k < m.second.size()) {
        re2.push_back(m.second[k].real());
        hz2.push_back(std::fabs(m.second[k].imag()) / kTwoPi);
      }
    }
    spec.series.push_back({m.label, re, hz, "lines", 1, m.color, m.width});
    if (second_differs(m)) spec.series.push_back({"", re2, hz2, "lines", 1, m.color, m.width});
    // Markers at the grid speeds nearest each multiple of label_step inside the sweep, and at
    // the sweep's ends.
    // A mode that is real throughout lies on the axis, its labels on top of each other: the
    // ends only.
    bool oscillates = false;
    for (const auto& z : m.first) oscillates |= z.imag() != 0.0;
    std::vector<std::size_t> marked;
    if (!m.v.empty()) {
      marked.push_back(0);
      for (double target = std::ceil(m.v.front() / plot.label_step) * plot.label_step;
           oscillates && target <= m.v.back(); target += plot.label_step) {
        std::size_t best = 0;
        for (std::size_t k = 1; k < m.v.size(); ++k)
          if (std::fabs(m.v[k] - target) < std::fabs(m.v[best] - target)) best = k;
        marked.push_back(best);
      }
      marked.push_back(m.v.size() - 1);
      std::sort(marked.begin(), marked.end());
      marked.erase(std::unique(marked.begin(), marked.end()), marked.end());
    }
    for (std::size_t k : marked) {
      mre.push_back(re[k]);
      mhz.push_back(hz[k]);
      labels += fmt::format("set label {} at {},{} left offset 0.6,0.5 font 'Sans,8' tc rgb {} noenhanced\n",
                            gnuplot_string(fmt::format("{:g}", m.v[k])), re[k], hz[k], gnuplot_string(m.color));
    }
    spec.series.push_back({"", mre, mhz, "points", 1, m.color, 1.0});
  }
  spec.extra = labels + fmt::format("set label {} at graph 0.02,graph 0.04 left font 'Sans,9' noenhanced\n",
                                    gnuplot_string(fmt::format("speed [m/s] marked every {:g} m/s and at the ends",
                                                               plot.label_step)));
  return plot_png(spec, png, why);
}

std::vector<EigenvalueCurve> bicycle_plot_curves(const std::vector<double>& v, const std::vector<ModeCurve>& modes,
                                                 const std::string& prefix) {
  if (modes.size() != 4) throw std::invalid_argument("bicycle_plot_curves: expected weave1, weave2, capsize, castering");
  const double nan = std::nan("");
  EigenvalueCurve w1{prefix + "weave", v, {}, false, "#1f77b4"};
  EigenvalueCurve w2{"", v, {}, false, "#1f77b4"};
  EigenvalueCurve wi{prefix + "weave, imaginary", v, {}, true, "#1f77b4"};
  EigenvalueCurve cap{prefix + "capsize", v, {}, false, "#d62728"};
  EigenvalueCurve cas{prefix + "castering", v, {}, false, "#2ca02c"};
  EigenvalueCurve cci{prefix + "capsize-castering pair, imaginary", v, {}, true, "#d62728"};
  bool merged = false;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::complex<double> weave = modes[0].values.at(k), capsize = modes[2].values.at(k);
    w1.value.push_back(weave.real());
    w2.value.push_back(modes[1].values.at(k).real());
    wi.value.push_back(weave.imag() != 0.0 ? weave.imag() : nan);
    cap.value.push_back(capsize.real());
    cas.value.push_back(modes[3].values.at(k).real());
    cci.value.push_back(capsize.imag() != 0.0 ? capsize.imag() : nan);
    merged |= capsize.imag() != 0.0;
  }
  if (merged) return {w1, w2, wi, cap, cas, cci};
  return {w1, w2, wi, cap, cas};
}

std::vector<EigenvalueCurve> benchmark_reference_curves(const std::string& table2_csv) {
  const CsvTable ref = read_csv(table2_csv);
  const auto& v = ref.columns[ref.column("v")];
  return {{"benchmark (Table 2, no slip): weave", v, ref.columns[ref.column("weave_real")], false, "black"},
          {"benchmark: weave imaginary", v, ref.columns[ref.column("weave_imag")], false, "#555555"},
          {"benchmark: capsize", v, ref.columns[ref.column("capsize")], false, "#8b0000"},
          {"benchmark: castering", v, ref.columns[ref.column("castering")], false, "#006400"}};
}

}  // namespace bikedyn
