#include "mechanics/vector.hpp"

#include <stdexcept>
#include <vector>

namespace bikegen::mech {

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 operator-(const Vec3& a) { return {-a[0], -a[1], -a[2]}; }
Vec3 operator*(const ex& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
Vec3 operator*(const Vec3& a, const ex& s) { return s * a; }
Vec3 operator/(const Vec3& a, const ex& s) { return {a[0] / s, a[1] / s, a[2] / s}; }
ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
ex derivative(const ex& e, const GiNaC::symbol& s) {
  if (!e.has(s)) return 0;
  if (!GiNaC::is_exactly_a<GiNaC::add>(e)) return e.diff(s);
  GiNaC::exvector terms;
  terms.reserve(e.nops());
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (e.op(i).has(s)) terms.push_back(e.op(i));
  if (terms.size() == e.nops()) return e.diff(s);
  return GiNaC::ex(GiNaC::add(terms)).diff(s);
}

Vec3 diff(const Vec3& a, const GiNaC::symbol& s) { return {derivative(a[0], s), derivative(a[1], s), derivative(a[2], s)}; }
Vec3 subs(const Vec3& a, const GiNaC::exmap& m) { return {a[0].subs(m), a[1].subs(m), a[2].subs(m)}; }

Mat3 Mat3::identity() { return diagonal(1, 1, 1); }
Mat3 Mat3::diagonal(const ex& a, const ex& b, const ex& c) {
  Mat3 r;
  r(0, 0) = a;
  r(1, 1) = b;
  r(2, 2) = c;
  return r;
}

Vec3 operator*(const Mat3& a, const Vec3& v) {
  Vec3 r;
  for (int i = 0; i < 3; ++i) r[i] = a(i, 0) * v[0] + a(i, 1) * v[1] + a(i, 2) * v[2];
  return r;
}
Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(i, 0) * b(0, j) + a(i, 1) * b(1, j) + a(i, 2) * b(2, j);
  return r;
}
Mat3 transpose(const Mat3& a) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = a(j, i);
  return r;
}

Mat3 rotation_x(const ex& a) {
  Mat3 r = Mat3::identity();
  r(1, 1) = cos(a); r(1, 2) = -sin(a);
  r(2, 1) = sin(a); r(2, 2) = cos(a);
  return r;
}
Mat3 rotation_y(const ex& a) {
  Mat3 r = Mat3::identity();
  r(0, 0) = cos(a); r(0, 2) = sin(a);
  r(2, 0) = -sin(a); r(2, 2) = cos(a);
  return r;
}
Mat3 rotation_z(const ex& a) {
  Mat3 r = Mat3::identity();
  r(0, 0) = cos(a); r(0, 1) = -sin(a);
  r(1, 0) = sin(a); r(1, 1) = cos(a);
  return r;
}

Mat3 quaternion_rotation(const ex& w, const ex& x, const ex& y, const ex& z) {
  Mat3 r;
  r(0, 0) = 1 - 2 * (y * y + z * z);
  r(0, 1) = 2 * (x * y - w * z);
  r(0, 2) = 2 * (x * z + w * y);
  r(1, 0) = 2 * (x * y + w * z);
  r(1, 1) = 1 - 2 * (x * x + z * z);
  r(1, 2) = 2 * (y * z - w * x);
  r(2, 0) = 2 * (x * z - w * y);
  r(2, 1) = 2 * (y * z + w * x);
  r(2, 2) = 1 - 2 * (x * x + y * y);
  return r;
}

std::array<ex, 4> quaternion_rate(const ex& w, const ex& x, const ex& y, const ex& z,
                                  const Vec3& om) {
  const ex h = GiNaC::numeric(1, 2);
  return {-h * (x * om[0] + y * om[1] + z * om[2]),
          h * (w * om[0] + y * om[2] - z * om[1]),
          h * (w * om[1] + z * om[0] - x * om[2]),
          h * (w * om[2] + x * om[1] - y * om[0])};
}

Frame::Frame(std::string name) : name_(std::move(name)) {}

Frame::Frame(std::string name, const Frame& parent, Mat3 rotation, Vec3 omega_rel)
    : name_(std::move(name)), parent_(&parent), rotation_(std::move(rotation)),
      depth_(parent.depth() + 1) {
  // omega_this = R^T omega_parent + omega_rel (all in this frame's components).
  omega_ = transpose(rotation_) * parent.omega() + omega_rel;
}

Vector express(const Vector& v, const Frame& to) {
  if (v.frame == &to) return v;
  // Walk both frames up to their common ancestor.
  const Frame* a = v.frame;
  const Frame* b = &to;
  std::vector<const Frame*> down;  // frames from (excluding) the ancestor to `to`
  Vec3 c = v.c;
  while (a->depth() > b->depth()) {
    c = a->rotation() * c;
    a = a->parent();
  }
  while (b->depth() > a->depth()) {
    down.push_back(b);
    b = b->parent();
  }
  while (a != b) {
    if (!a || !b) throw std::logic_error("frames " + v.frame->name() + " and " + to.name() +
                                         " do not share a root");
    c = a->rotation() * c;
    a = a->parent();
    down.push_back(b);
    b = b->parent();
  }
  for (auto it = down.rbegin(); it != down.rend(); ++it) c = transpose((*it)->rotation()) * c;
  return Vector(to, c);
}

Vector operator+(const Vector& a, const Vector& b) {
  return Vector(*a.frame, a.c + express(b, *a.frame).c);
}
Vector operator-(const Vector& a, const Vector& b) {
  return Vector(*a.frame, a.c - express(b, *a.frame).c);
}
Vector operator-(const Vector& a) { return Vector(*a.frame, -a.c); }
Vector operator*(const ex& s, const Vector& a) { return Vector(*a.frame, s * a.c); }
ex dot(const Vector& a, const Vector& b) { return dot(a.c, express(b, *a.frame).c); }
Vector cross(const Vector& a, const Vector& b) {
  return Vector(*a.frame, cross(a.c, express(b, *a.frame).c));
}
Vector angular_velocity(const Frame& f) { return Vector(f, f.omega()); }

}  // namespace bikegen::mech
