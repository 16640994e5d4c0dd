#pragma once
// Private to the dynamics sources: small fixed-size algebra on plain doubles and the per-joint
// kinematics kernels shared by forward_kinematics/rnea/crba (dynamics.cpp) and the
// articulated-body algorithm (articulated_body.cpp).
#include <cmath>
#include <limits>

#include "mrm/multibody/dynamics.hpp"

namespace mrm::dynamics_kernels {

// Small fixed-size algebra on plain doubles: these kernels run per link and per integrator
// stage, and scalar code on 3-vectors compiles tighter than Eigen's packet code (3 is not a
// multiple of the SSE packet size). Results are stored into the Eigen fields of DynamicsData.
struct V3 {
  double x, y, z;
};
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3& operator+=(V3& a, const V3& b) { return a = a + b; }
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 load3(const Eigen::Vector3d& v) { return {v.data()[0], v.data()[1], v.data()[2]}; }
inline V3 load3(const double* v) { return {v[0], v[1], v[2]}; }
inline void store3(double* out, const V3& a) {
  out[0] = a.x;
  out[1] = a.y;
  out[2] = a.z;
}
inline void store3(Eigen::Vector3d& out, const V3& a) { store3(out.data(), a); }

struct M3 {  // by columns
  V3 c0, c1, c2;
};
inline V3 operator*(const M3& m, const V3& v) { return v.x * m.c0 + v.y * m.c1 + v.z * m.c2; }
inline V3 tmul(const M3& m, const V3& v) { return {dot(m.c0, v), dot(m.c1, v), dot(m.c2, v)}; }  // m^T v
inline M3 ldm(const Eigen::Matrix3d& m) {
  const double* p = m.data();
  return {{p[0], p[1], p[2]}, {p[3], p[4], p[5]}, {p[6], p[7], p[8]}};
}
inline void stm(Eigen::Matrix3d& out, const M3& m) {
  double* p = out.data();
  store3(p, m.c0);
  store3(p + 3, m.c1);
  store3(p + 6, m.c2);
}

inline M3 operator+(const M3& a, const M3& b) { return {a.c0 + b.c0, a.c1 + b.c1, a.c2 + b.c2}; }
inline M3 operator-(const M3& a, const M3& b) { return {a.c0 - b.c0, a.c1 - b.c1, a.c2 - b.c2}; }
inline M3 skew(const V3& a) { return {{0.0, a.z, -a.y}, {-a.z, 0.0, a.x}, {a.y, -a.x, 0.0}}; }  // [a]x
inline M3 minus_outer(const M3& m, const V3& u, const V3& v) {                                  // m - u v^T
  return {m.c0 - v.x * u, m.c1 - v.y * u, m.c2 - v.z * u};
}
inline M3 cross_left(const V3& r, const M3& m) { return {cross(r, m.c0), cross(r, m.c1), cross(r, m.c2)}; }  // [r]x m
inline M3 cross_right(const M3& m, const V3& r) {  // m [r]x: column j is m (r x e_j)
  return {r.z * m.c1 - r.y * m.c2, r.x * m.c2 - r.z * m.c0, r.y * m.c0 - r.x * m.c1};
}

struct S3 {  // symmetric
  double xx, yy, zz, xy, xz, yz;
};
inline V3 operator*(const S3& s, const V3& v) {
  return {s.xx * v.x + s.xy * v.y + s.xz * v.z, s.xy * v.x + s.yy * v.y + s.yz * v.z,
          s.xz * v.x + s.yz * v.y + s.zz * v.z};
}
inline S3 operator+(const S3& a, const S3& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
}
inline S3 load_sym3(const Eigen::Matrix3d& m) {
  const double* p = m.data();
  return {p[0], p[4], p[8], p[3], p[6], p[7]};
}
inline S3 load_sym3(const double* p) { return {p[0], p[1], p[2], p[3], p[4], p[5]}; }
inline void store_sym3(Eigen::Matrix3d& out, const S3& s) {
  double* p = out.data();  // column-major, symmetric
  p[0] = s.xx;
  p[1] = s.xy;
  p[2] = s.xz;
  p[3] = s.xy;
  p[4] = s.yy;
  p[5] = s.yz;
  p[6] = s.xz;
  p[7] = s.yz;
  p[8] = s.zz;
}
inline void store_sym3(double* p, const S3& s) {
  p[0] = s.xx;
  p[1] = s.yy;
  p[2] = s.zz;
  p[3] = s.xy;
  p[4] = s.xz;
  p[5] = s.yz;
}

inline M3 full(const S3& s) { return {{s.xx, s.xy, s.xz}, {s.xy, s.yy, s.yz}, {s.xz, s.yz, s.zz}}; }

// Inertia about a point displaced by r from the centre of mass (parallel-axis theorem).
inline S3 parallel_axis(const S3& I, double m, const V3& r) {
  const double r2 = dot(r, r);
  return {I.xx + m * (r2 - r.x * r.x), I.yy + m * (r2 - r.y * r.y), I.zz + m * (r2 - r.z * r.z),
          I.xy - m * r.x * r.y,        I.xz - m * r.x * r.z,        I.yz - m * r.y * r.z};
}

// sin(q) and cos(q) (see forward_kinematics in dynamics.hpp).
inline void sin_cos(double q, DynamicsData::AngleCell& memo, double& s, double& c) {
  if (!(std::abs(q) < 1e6)) {  // far outside any joint range (or not finite): libm directly
    s = std::sin(q);
    c = std::cos(q);
    return;
  }
  const long cell = static_cast<long>(q * 256.0);
  const double g = static_cast<double>(cell) * (1.0 / 256.0);
  if (cell != memo.cell) {
    memo.cell = cell;
    memo.sin = std::sin(g);
    memo.cos = std::cos(g);
  }
  const double e = q - g, e2 = e * e;  // exact
  const double se = e * (1.0 - e2 * (1.0 / 6.0 - e2 * (1.0 / 120.0)));
  const double ce = 1.0 - e2 * (0.5 - e2 * (1.0 / 24.0 - e2 * (1.0 / 720.0)));
  s = memo.sin * ce + memo.cos * se;
  c = memo.cos * ce - memo.sin * se;
}

// One joint of the kinematic chain: from the previous frame (Rp, pp) to joint i's (R, p, z),
// given s = sin q_i, co = cos q_i.
[[gnu::always_inline]] inline void joint_frame(const JointModule& m, int kind, double s, double co, const M3& Rp,
                                               const V3& pp, M3& R, V3& p, V3& z) {
  p = pp + Rp * load3(m.origin);
  switch (kind) {
    // About +-e_a: Rp times a plane rotation of the two other axes.
    case 0:
      z = Rp.c0;
      R = {Rp.c0, co * Rp.c1 + s * Rp.c2, co * Rp.c2 - s * Rp.c1};
      break;
    case 1:
      z = Rp.c1;
      R = {co * Rp.c0 - s * Rp.c2, Rp.c1, co * Rp.c2 + s * Rp.c0};
      break;
    case 2:
      z = Rp.c2;
      R = {co * Rp.c0 + s * Rp.c1, co * Rp.c1 - s * Rp.c0, Rp.c2};
      break;
    case 3:
      z = -Rp.c0;
      R = {Rp.c0, co * Rp.c1 - s * Rp.c2, co * Rp.c2 + s * Rp.c1};
      break;
    case 4:
      z = -Rp.c1;
      R = {co * Rp.c0 + s * Rp.c2, Rp.c1, co * Rp.c2 - s * Rp.c0};
      break;
    case 5:
      z = -Rp.c2;
      R = {co * Rp.c0 - s * Rp.c1, co * Rp.c1 + s * Rp.c0, Rp.c2};
      break;
    default: {
      // Rodrigues: Rp (cos I + sin [a]x + (1 - cos) a a^T)
      //          = cos Rp + sin [z]x Rp + (1 - cos) z a^T, with z = Rp a (the axis is
      //          invariant under its own rotation).
      const V3 a = load3(m.axis);
      z = Rp * a;
      const double vc = 1.0 - co;
      R.c0 = co * Rp.c0 + s * cross(z, Rp.c0) + (vc * a.x) * z;
      R.c1 = co * Rp.c1 + s * cross(z, Rp.c1) + (vc * a.y) * z;
      R.c2 = co * Rp.c2 + s * cross(z, Rp.c2) + (vc * a.z) * z;
    }
  }
}

// R diag(l) R^T = sum_k l_k r_k r_k^T over the columns r_k of R.
inline S3 rotate_diagonal_inertia(const M3& R, double l0, double l1, double l2) {
  const V3 a0 = l0 * R.c0, a1 = l1 * R.c1, a2 = l2 * R.c2;
  return {a0.x * R.c0.x + a1.x * R.c1.x + a2.x * R.c2.x, a0.y * R.c0.y + a1.y * R.c1.y + a2.y * R.c2.y,
          a0.z * R.c0.z + a1.z * R.c1.z + a2.z * R.c2.z, a0.x * R.c0.y + a1.x * R.c1.y + a2.x * R.c2.y,
          a0.x * R.c0.z + a1.x * R.c1.z + a2.x * R.c2.z, a0.y * R.c0.z + a1.y * R.c1.z + a2.y * R.c2.z};
}

// R J R^T for a symmetric J (columns j0, j1, j2).
inline S3 rotate_inertia(const M3& R, const M3& J) {
  const V3 a0 = R * J.c0, a1 = R * J.c1, a2 = R * J.c2;  // columns of R J
  return {a0.x * R.c0.x + a1.x * R.c1.x + a2.x * R.c2.x, a0.y * R.c0.y + a1.y * R.c1.y + a2.y * R.c2.y,
          a0.z * R.c0.z + a1.z * R.c1.z + a2.z * R.c2.z, a0.x * R.c0.y + a1.x * R.c1.y + a2.x * R.c2.y,
          a0.x * R.c0.z + a1.x * R.c1.z + a2.x * R.c2.z, a0.y * R.c0.z + a1.y * R.c1.z + a2.y * R.c2.z};
}

}  // namespace mrm::dynamics_kernels
