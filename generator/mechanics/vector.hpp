// 3-vectors and 3x3 matrices of GiNaC expressions, frames linked by rotations, and
// vectors that remember the frame their components are in.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <memory>
#include <string>

namespace bikegen::mech {

using GiNaC::ex;

struct Vec3 {
  std::array<ex, 3> c{0, 0, 0};
  Vec3() = default;
  Vec3(ex x, ex y, ex z) : c{std::move(x), std::move(y), std::move(z)} {}
  const ex& operator[](int i) const { return c[i]; }
  ex& operator[](int i) { return c[i]; }
};

Vec3 operator+(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a);
Vec3 operator*(const ex& s, const Vec3& a);
Vec3 operator*(const Vec3& a, const ex& s);
Vec3 operator/(const Vec3& a, const ex& s);
ex dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
// d e / d s, the expression e.diff(s) gives, without GiNaC's walk through what does not
// contain s: diff differentiates every term of a sum (and every factor of each term),
// though most terms of a velocity or a constraint contain only a few of the coordinates
// and speeds. A sum is differentiated as the sum of its terms that contain s (the others'
// derivatives are the zeros that diff drops), anything without s is 0.
ex derivative(const ex& e, const GiNaC::symbol& s);
Vec3 diff(const Vec3& a, const GiNaC::symbol& s);
Vec3 subs(const Vec3& a, const GiNaC::exmap& m);

// Row-major 3x3.
struct Mat3 {
  std::array<ex, 9> m{0, 0, 0, 0, 0, 0, 0, 0, 0};
  const ex& operator()(int r, int c) const { return m[3 * r + c]; }
  ex& operator()(int r, int c) { return m[3 * r + c]; }
  static Mat3 identity();
  static Mat3 diagonal(const ex& a, const ex& b, const ex& c);
};
Vec3 operator*(const Mat3& a, const Vec3& v);
Mat3 operator*(const Mat3& a, const Mat3& b);
Mat3 transpose(const Mat3& a);

// Rotation matrices R (parent <- child: v_parent = R v_child).
Mat3 rotation_x(const ex& angle);
Mat3 rotation_y(const ex& angle);
Mat3 rotation_z(const ex& angle);
// Unit quaternion (w, x, y, z) to rotation matrix; assumes w^2+x^2+y^2+z^2 = 1, which the
// runtime keeps by projection.
Mat3 quaternion_rotation(const ex& w, const ex& x, const ex& y, const ex& z);
// q' = 1/2 q (x) (0, omega) with omega in the rotated (child) frame: returns (w', x', y', z').
std::array<ex, 4> quaternion_rate(const ex& w, const ex& x, const ex& y, const ex& z,
                                  const Vec3& omega_child);

// A reference frame: the inertial frame (no parent) or a frame rotated relative to a
// parent by R (parent <- this) with angular velocity omega_rel relative to the parent,
// in this frame's components.
class Frame {
 public:
  explicit Frame(std::string name);  // inertial frame
  Frame(std::string name, const Frame& parent, Mat3 rotation, Vec3 omega_rel_in_this);

  const std::string& name() const { return name_; }
  const Frame* parent() const { return parent_; }
  const Mat3& rotation() const { return rotation_; }
  // Angular velocity relative to the inertial (root) frame, in this frame's components.
  const Vec3& omega() const { return omega_; }
  int depth() const { return depth_; }

 private:
  std::string name_;
  const Frame* parent_ = nullptr;
  Mat3 rotation_ = Mat3::identity();
  Vec3 omega_;
  int depth_ = 0;
};

// A vector with components in a given frame.
struct Vector {
  const Frame* frame = nullptr;
  Vec3 c;
  Vector() = default;
  Vector(const Frame& f, Vec3 comps) : frame(&f), c(std::move(comps)) {}
};

// Components of v in frame `to`.
Vector express(const Vector& v, const Frame& to);
Vector operator+(const Vector& a, const Vector& b);  // result in a's frame
Vector operator-(const Vector& a, const Vector& b);
Vector operator-(const Vector& a);
Vector operator*(const ex& s, const Vector& a);
ex dot(const Vector& a, const Vector& b);
Vector cross(const Vector& a, const Vector& b);  // result in a's frame
// Angular velocity of frame f relative to the inertial frame, as a Vector in f.
Vector angular_velocity(const Frame& f);

}  // namespace bikegen::mech
