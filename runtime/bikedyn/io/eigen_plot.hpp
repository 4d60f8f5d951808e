// Eigenvalues against forward speed in the style of the benchmark paper's Figure 3
// (Meijaard et al. 2007): real parts solid, imaginary parts dashed, reference values as
// dots, characteristic speeds as labelled vertical lines. Any number of models share one
// plot: each contributes labelled curves (the no-slip bicycle its weave, capsize and
// castering; a tyred bicycle whatever it has).
#pragma once

#include "bikedyn/analysis/speed_sweep.hpp"

#include <complex>
#include <string>
#include <utility>
#include <vector>

namespace bikedyn {

struct EigenvalueCurve {
  std::string label;           // legend entry, e.g. "whipple: weave"
  std::vector<double> v;       // forward speeds [m/s]
  std::vector<double> value;   // real or imaginary part [1/s]; NaN leaves a gap
  bool imaginary = false;      // dashed (an imaginary part) instead of solid
  std::string color;           // one colour for the real and imaginary part of a mode
  double width = 2.0;          // line width
  bool dots = false;           // dots instead of a line (many roots, e.g. a tyre's)
};

struct SpeedMark {
  std::string label;  // e.g. "v_w = 4.292"
  double v = 0.0;
};

struct EigenvaluePlot {
  std::string title;
  std::vector<EigenvalueCurve> curves;
  std::vector<EigenvalueCurve> reference;  // drawn as dots
  std::vector<SpeedMark> marks;
  double v_min = 0.0, v_max = 10.0, y_min = -10.0, y_max = 10.0;
  bool autoscale_y = false;  // instead of [y_min, y_max]
};

// The curves of a bicycle's four modes (bicycle_mode_curves, analysis/speed_sweep.hpp) in the
// benchmark paper's style (its Figure 3): the weave's two real roots merging into the real
// part of its pair, capsize, castering; the weave's imaginary part dashed; where capsize and
// castering merge into a pair, its imaginary part dashed in the capsize colour. `prefix` starts
// every label (e.g. "no slip: ").
std::vector<EigenvalueCurve> bicycle_plot_curves(const std::vector<double>& v, const std::vector<ModeCurve>& modes,
                                                 const std::string& prefix);

// The benchmark's published eigenvalues (Meijaard et al. 2007, Table 2: weave real and
// imaginary part, capsize, castering, no slip) from their CSV copy, as reference dots.
std::vector<EigenvalueCurve> benchmark_reference_curves(const std::string& table2_csv);

// The motorcycle literature's plots of straight running (e.g. Sharp 1971; Cossalter, Motorcycle
// Dynamics, 2006, ch. 5): each labelled mode followed in speed, drawn as its real part against
// speed, its frequency in Hz against speed, and its root locus (frequency against real part,
// speed the parameter, a marker and a speed label at every multiple of label_step).
struct ModeTrace {
  std::string label;                          // e.g. "wobble"
  std::string color;                          // "#rrggbb"
  std::vector<double> v;                      // forward speeds [m/s], ascending
  std::vector<std::complex<double>> first;    // the mode's root at each speed [1/s]
  std::vector<std::complex<double>> second;   // its other root (empty for a one-root mode)
  double width = 2.0;
};

struct ModeTracePlot {
  std::string title;
  std::vector<ModeTrace> modes;
  std::vector<SpeedMark> marks;  // e.g. the crossing speeds, on the plots against speed
  double v_min = 0.0, v_max = 10.0;
  double label_step = 10.0;      // root locus: speed labels every label_step m/s
};

// Real parts against speed (both roots of a mode where they differ: two real roots).
bool plot_real_parts(const ModeTracePlot& plot, const std::string& png, std::string* why);
// Damped natural frequency |Im|/(2 pi) [Hz] against speed, where a mode oscillates.
bool plot_frequencies(const ModeTracePlot& plot, const std::string& png, std::string* why);
// Root locus: |Im|/(2 pi) [Hz] against the real part [1/s], both roots of a mode in the upper
// half-plane, the speed marked every label_step m/s (a mode real throughout: at the ends only).
bool plot_root_locus(const ModeTracePlot& plot, const std::string& png, std::string* why);

// Writes `png` through gnuplot (see plot.hpp: no shell, every label quoted, an earlier plot kept
// unless this one succeeds); false with *why set if that failed.
bool plot_eigenvalues(const EigenvaluePlot& plot, const std::string& png, std::string* why);

}  // namespace bikedyn
