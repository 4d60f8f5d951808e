#include "mechanics/constraints.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>

namespace bikegen::mech {

using GiNaC::ex_to;
using GiNaC::exmap;
using GiNaC::symbol;

std::vector<ex> constraint_matrix(const std::vector<ex>& rows, const std::vector<ex>& u) {
  std::vector<ex> A;
  A.reserve(rows.size() * u.size());
  for (const auto& uj : u)
    for (const auto& r : rows) A.push_back(derivative(r, ex_to<symbol>(uj)));
  return A;
}

std::vector<ex> constraint_bias(const TimeDerivative& dt, const std::vector<ex>& rows) {
  std::vector<ex> c;
  c.reserve(rows.size());
  for (const auto& r : rows) c.push_back(dt(r, false));
  return c;
}

namespace {

// A small dense matrix of expressions, row-major; only what the linearisation needs.
struct Matrix {
  std::size_t rows = 0, cols = 0;
  std::vector<ex> a;
  Matrix(std::size_t r, std::size_t c) : rows(r), cols(c), a(r * c, 0) {}
  ex& operator()(std::size_t i, std::size_t j) { return a[i * cols + j]; }
  const ex& operator()(std::size_t i, std::size_t j) const { return a[i * cols + j]; }
};

Matrix operator*(const Matrix& x, const Matrix& y) {
  if (x.cols != y.rows) throw std::logic_error("linearisation: matrix sizes do not match");
  Matrix r(x.rows, y.cols);
  for (std::size_t i = 0; i < x.rows; ++i)
    for (std::size_t j = 0; j < y.cols; ++j) {
      ex s = 0;
      for (std::size_t k = 0; k < x.cols; ++k)
        if (!x(i, k).is_zero() && !y(k, j).is_zero()) s += x(i, k) * y(k, j);
      r(i, j) = s;
    }
  return r;
}
Matrix operator+(const Matrix& x, const Matrix& y) {
  Matrix r = x;
  for (std::size_t i = 0; i < r.a.size(); ++i) r.a[i] += y.a[i];
  return r;
}
Matrix operator-(const Matrix& x) {
  Matrix r = x;
  for (auto& e : r.a) e = -e;
  return r;
}
Matrix transpose(const Matrix& x) {
  Matrix r(x.cols, x.rows);
  for (std::size_t i = 0; i < x.rows; ++i)
    for (std::size_t j = 0; j < x.cols; ++j) r(j, i) = x(i, j);
  return r;
}

// Determinant by cofactor expansion along the first row, skipping zeros: the matrices
// here are at most 3 x 3 and sparse at an upright operating point.
ex determinant(const Matrix& x) {
  const std::size_t n = x.rows;
  if (n == 1) return x(0, 0);
  ex d = 0;
  for (std::size_t j = 0; j < n; ++j) {
    if (x(0, j).is_zero()) continue;
    Matrix minor(n - 1, n - 1);
    for (std::size_t i = 1; i < n; ++i)
      for (std::size_t k = 0, kk = 0; k < n; ++k)
        if (k != j) minor(i - 1, kk++) = x(i, k);
    d += ((j % 2) ? -1 : 1) * x(0, j) * determinant(minor);
  }
  return d;
}

double numeric_value(const ex& e, const exmap& values, const std::string& what) {
  const ex v = e.subs(values).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !ex_to<GiNaC::numeric>(v).is_real())
    throw std::logic_error("linearisation: " + what +
                           " does not evaluate to a real number at the check values");
  return ex_to<GiNaC::numeric>(v).to_double();
}

// Inverse through the adjugate. The one division is by the determinant, which must be
// non-zero at the check values (a structural zero would mean the dependent speeds are
// not determined by the constraints at the operating point).
Matrix inverse(const Matrix& x, const exmap& check, const std::string& what) {
  const std::size_t n = x.rows;
  const ex det = determinant(x);
  double scale = 0.0;
  for (const auto& e : x.a) scale = std::max(scale, std::fabs(numeric_value(e, check, what)));
  const double d = numeric_value(det, check, what + " determinant");
  if (!(std::fabs(d) > 1e-9 * std::pow(scale, static_cast<double>(n))))
    throw std::logic_error("linearisation: " + what + " is singular at the operating point");
  Matrix r(n, n);
  if (n == 1) {
    r(0, 0) = 1 / det;
    return r;
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      Matrix minor(n - 1, n - 1);
      for (std::size_t a = 0, aa = 0; a < n; ++a) {
        if (a == i) continue;
        for (std::size_t b = 0, bb = 0; b < n; ++b)
          if (b != j) minor(aa, bb++) = x(a, b);
        ++aa;
      }
      const ex cof = (((i + j) % 2) ? -1 : 1) * determinant(minor);
      r(j, i) = cof.is_zero() ? ex(0) : cof / det;
    }
  return r;
}

// The symbols in `exprs`, visiting each shared subexpression once (GiNaC's has() walks the
// expression tree, which repeats every shared subexpression at each of its uses).
void collect_symbols(const ex& e, std::unordered_set<const GiNaC::basic*>& seen, GiNaC::exset& out) {
  if (!seen.insert(&ex_to<GiNaC::basic>(e)).second) return;
  if (GiNaC::is_a<symbol>(e)) {
    out.insert(e);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), seen, out);
}

void check_zero(const ex& e, const exmap& values, double scale, const std::string& what) {
  const double v = numeric_value(e, values, what);
  if (!(std::fabs(v) <= 1e-9 * std::max(1.0, scale)))
    throw std::logic_error("linearisation: " + what + " is " + std::to_string(v) +
                           ", expected 0 at the check values");
}

}  // namespace

SecondOrderForm linearise_steady_motion(const ConstrainedSystem& sys, const SteadyMotion& op) {
  const std::size_t n = sys.u.size();
  const std::size_t m = sys.velocity_constraints.size();
  const std::size_t ni = n - m;
  const std::size_t nh = sys.holonomic.size();
  const std::size_t k = op.coordinates.size();
  if (sys.mass_matrix.size() != n * n || sys.forcing.size() != n || sys.qdot.size() != sys.q.size() ||
      sys.dependent_coordinates.size() != nh || op.speeds.size() != k)
    throw std::logic_error("linearisation: sizes of the constrained system do not match");
  for (int s : op.speeds)
    if (s < 0 || static_cast<std::size_t>(s) >= ni)
      throw std::logic_error("linearisation: the speeds of x' must be independent speeds");

  const exmap& chk = op.check_values;
  // Substitution of symbols only: GiNaC's pattern matching is not needed and costs time.
  const unsigned kPlain = GiNaC::subs_options::no_pattern;
  auto at = [&](const ex& e) { return e.subs(op.point, kPlain); };
  auto d = [](const ex& e, const ex& s) { return derivative(e, ex_to<symbol>(s)); };

  // The coordinates that perturb: x first, then the dependent ones. No other coordinate may
  // appear in the equations (position in the plane, heading and wheel angles are ignorable).
  std::vector<int> jq = op.coordinates;
  jq.insert(jq.end(), sys.dependent_coordinates.begin(), sys.dependent_coordinates.end());
  const std::size_t nj = jq.size();
  {
    std::unordered_set<const GiNaC::basic*> seen;
    GiNaC::exset present;
    for (const auto* v : {&sys.mass_matrix, &sys.forcing, &sys.velocity_constraints, &sys.holonomic})
      for (const auto& e : *v) collect_symbols(e, seen, present);
    for (std::size_t i = 0; i < sys.q.size(); ++i) {
      bool listed = false;
      for (int j : jq) listed |= static_cast<std::size_t>(j) == i;
      if (!listed && present.count(sys.q[i]))
        throw std::logic_error("linearisation: coordinate " + ex_to<symbol>(sys.q[i]).get_name() +
                               " appears in the equations but is neither in x nor dependent");
    }
  }

  // Partial substitutions: every coordinate at its value (`coords`), or every one but q_j
  // and every speed too (`all_but[j]`). Derivatives are taken after the substitution, on
  // expressions that the upright point has collapsed to a small part of their size.
  exmap coords;
  for (const auto& q : sys.q) coords[q] = op.point.at(q);
  exmap speeds;
  for (const auto& [key, value] : op.point)
    if (!coords.count(key)) speeds[key] = value;
  std::vector<exmap> all_but(nj, op.point);
  for (std::size_t j = 0; j < nj; ++j) all_but[j].erase(sys.q[jq[j]]);
  // d e/dq_j at the point.
  auto dq_at = [&](const ex& e, std::size_t j) {
    const ex& qj = sys.q[jq[j]];
    return d(e.subs(all_but[j], kPlain), qj).subs(GiNaC::lst{qj}, GiNaC::lst{op.point.at(qj)}, kPlain);
  };

  // ---- Values and first derivatives at the operating point -----------------------------
  Matrix M0(n, n), f0(n, 1), Fu(n, n), Fq(n, nj);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) M0(i, j) = at(sys.mass_matrix[i * n + j]);
    const ex f_upright = sys.forcing[i].subs(coords, kPlain);  // quadratic in u
    f0(i, 0) = f_upright.subs(speeds, kPlain);
    for (std::size_t j = 0; j < n; ++j) Fu(i, j) = d(f_upright, sys.u[j]).subs(speeds, kPlain);
    for (std::size_t j = 0; j < nj; ++j) Fq(i, j) = dq_at(sys.forcing[i], j);
  }
  // A at the point, d(A u)/dq at the point, and dA/dq (for the multiplier term).
  Matrix A0(m, n), Bq(m, nj);
  std::vector<std::vector<ex>> dA(m * nj);  // dA(r, :)/dq_j, speeds symbolic, coordinates at the point
  for (std::size_t r = 0; r < m; ++r) {
    const ex& row = sys.velocity_constraints[r];
    const ex row_upright = row.subs(coords, kPlain);
    check_zero(row_upright.subs(speeds, kPlain), chk, 1.0, "velocity constraint " + std::to_string(r) + " at the point");
    for (std::size_t j = 0; j < n; ++j) A0(r, j) = d(row_upright, sys.u[j]).subs(speeds, kPlain);
    for (std::size_t j = 0; j < nj; ++j) {
      const ex& qj = sys.q[jq[j]];
      exmap only_coords = coords;
      only_coords.erase(qj);
      const ex drow = d(row.subs(only_coords, kPlain), qj).subs(GiNaC::lst{qj}, GiNaC::lst{op.point.at(qj)}, kPlain);
      Bq(r, j) = drow.subs(speeds, kPlain);
      for (std::size_t i = 0; i < n; ++i) dA[r * nj + j].push_back(d(drow, sys.u[i]));
    }
  }
  Matrix Hq(nh, nj);
  for (std::size_t a = 0; a < nh; ++a) {
    check_zero(at(sys.holonomic[a]), chk, 1.0, "holonomic constraint " + std::to_string(a) + " at the point");
    for (std::size_t j = 0; j < nj; ++j) Hq(a, j) = dq_at(sys.holonomic[a], j);
  }

  // ---- Dependent coordinates: dq_dep = G dx, dq = Q dx ------------------------------------
  Matrix Q(nj, k);
  for (std::size_t i = 0; i < k; ++i) Q(i, i) = 1;
  if (nh > 0) {
    Matrix Hx(nh, k), Hd(nh, nh);
    for (std::size_t a = 0; a < nh; ++a) {
      for (std::size_t j = 0; j < k; ++j) Hx(a, j) = Hq(a, j);
      for (std::size_t j = 0; j < nh; ++j) Hd(a, j) = Hq(a, k + j);
    }
    const Matrix G = -(inverse(Hd, chk, "holonomic Jacobian dh/dq_dep") * Hx);
    for (std::size_t a = 0; a < nh; ++a)
      for (std::size_t j = 0; j < k; ++j) Q(k + a, j) = G(a, j);
  }

  // ---- Dependent speeds: du = T du_ind + S dx ----------------------------------------------
  Matrix Ai(m, ni), Ad(m, m);
  for (std::size_t r = 0; r < m; ++r) {
    for (std::size_t j = 0; j < ni; ++j) Ai(r, j) = A0(r, j);
    for (std::size_t j = 0; j < m; ++j) Ad(r, j) = A0(r, ni + j);
  }
  const Matrix Adinv = inverse(Ad, chk, "velocity constraint matrix A_dep");
  const Matrix Cu = -(Adinv * Ai);
  const Matrix Cq = -(Adinv * (Bq * Q));
  Matrix T(n, ni), S(n, k);
  for (std::size_t i = 0; i < ni; ++i) T(i, i) = 1;
  for (std::size_t r = 0; r < m; ++r) {
    for (std::size_t j = 0; j < ni; ++j) T(ni + r, j) = Cu(r, j);
    for (std::size_t j = 0; j < k; ++j) S(ni + r, j) = Cq(r, j);
  }

  // ---- Constraint forces: M u' = f + A^T lambda, lambda0 = -A_dep^-T f_dep ------------------
  Matrix fd(m, 1);
  for (std::size_t r = 0; r < m; ++r) fd(r, 0) = f0(ni + r, 0);
  const Matrix lambda0 = -(transpose(Adinv) * fd);
  {
    // Equilibrium: the independent rows must balance too (f_ind + A_ind^T lambda0 = 0).
    const Matrix res = transpose(Ai) * lambda0;
    double scale = 0.0;
    for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, std::fabs(numeric_value(f0(i, 0), chk, "forcing")));
    for (std::size_t i = 0; i < ni; ++i)
      check_zero(f0(i, 0) + res(i, 0), chk, scale,
                 "equilibrium residual of independent speed " + ex_to<symbol>(sys.u[i]).get_name());
  }
  Matrix Fl(n, nj);  // d(A^T lambda0)/dq at the point
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < nj; ++j) {
      ex s = 0;
      for (std::size_t r = 0; r < m; ++r)
        if (!lambda0(r, 0).is_zero()) s += lambda0(r, 0) * dA[r * nj + j][i];
      Fl(i, j) = s;
    }

  // ---- x' must be the chosen speeds to first order -----------------------------------------
  for (std::size_t c = 0; c < k; ++c) {
    const ex& rate = sys.qdot[op.coordinates[c]];
    for (std::size_t j = 0; j < ni; ++j) {
      ex e = 0;
      for (std::size_t i = 0; i < n; ++i) e += at(d(rate, sys.u[i])) * T(i, j);
      check_zero(e - (static_cast<int>(j) == op.speeds[c] ? 1 : 0), chk, 1.0,
                 "d(rate of " + ex_to<symbol>(sys.q[op.coordinates[c]]).get_name() + ")/d(" +
                     ex_to<symbol>(sys.u[j]).get_name() + ")");
    }
    for (std::size_t j = 0; j < k; ++j) {
      ex e = 0;
      for (std::size_t i = 0; i < n; ++i) e += at(d(rate, sys.u[i])) * S(i, j);
      for (std::size_t i = 0; i < nj; ++i) e += at(d(rate, sys.q[jq[i]])) * Q(i, j);
      check_zero(e, chk, 1.0, "d(rate of " + ex_to<symbol>(sys.q[op.coordinates[c]]).get_name() + ")/dx");
    }
  }

  // ---- Reduced linear equations ------------------------------------------------------------
  const Matrix Tt = transpose(T);
  const Matrix Mr = Tt * (M0 * T);
  const Matrix MS = Tt * (M0 * S);
  const Matrix Fru = Tt * (Fu * T);
  const Matrix Frq = Tt * ((Fq + Fl) * Q + Fu * S);

  // The other independent speeds (the rear wheel's spin) must not drive x.
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t j = 0; j < ni; ++j) {
      bool chosen = false;
      for (int s : op.speeds) chosen |= static_cast<std::size_t>(s) == j;
      if (chosen) continue;
      const std::string what = "coupling of " + ex_to<symbol>(sys.u[op.speeds[a]]).get_name() +
                               " to " + ex_to<symbol>(sys.u[j]).get_name();
      check_zero(Mr(op.speeds[a], j), chk, 1.0, "inertial " + what);
      check_zero(Fru(op.speeds[a], j), chk, 1.0, "velocity " + what);
    }

  SecondOrderForm out;
  out.k = k;
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < k; ++b) {
      const std::size_t sa = op.speeds[a], sb = op.speeds[b];
      out.M.push_back(Mr(sa, sb));
      out.C.push_back(MS(sa, b) - Fru(sa, sb));
      out.K.push_back(-Frq(sa, b));
    }
  return out;
}

}  // namespace bikegen::mech
