#pragma once
// Private to the dynamics sources: small fixed-size algebra and the per-joint kinematics kernels
// shared by forward_kinematics/rnea/crba (dynamics.cpp), the articulated-body algorithm
// (articulated_body.cpp) and its batched form (batched_aba.hpp). The algebra is templated on its
// scalar T: T = double is the scalar path, T = xsimd::batch<double, A> one lane per episode
// (docs/performance.md, "Episodes in lockstep"). The same expressions in the same order give a
// lane the scalar path's bytes (every operation is an IEEE operation of its own; the ISA
// translation units are compiled with -ffp-contract=off so that nothing fuses into an FMA).
#include <cmath>
#include <limits>

#include "mrm/multibody/dynamics.hpp"

namespace mrm::dynamics_kernels {

// Small fixed-size algebra: these kernels run per link and per integrator stage, and scalar code
// on 3-vectors compiles tighter than Eigen's packet code (3 is not a multiple of the SSE packet
// size). Results are stored into the Eigen fields of DynamicsData (scalar) or lane arrays.
template <class T>
struct V3T {
  T x, y, z;
};
using V3 = V3T<double>;
template <class T>
inline V3T<T> operator+(const V3T<T>& a, const V3T<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
inline V3T<T> operator-(const V3T<T>& a, const V3T<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
inline V3T<T> operator-(const V3T<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
inline V3T<T> operator*(const T& s, const V3T<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
inline V3T<T>& operator+=(V3T<T>& a, const V3T<T>& b) {
  return a = a + b;
}
template <class T>
inline T dot(const V3T<T>& a, const V3T<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
inline V3T<T> cross(const V3T<T>& a, const V3T<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 load3(const Eigen::Vector3d& v) { return {v.data()[0], v.data()[1], v.data()[2]}; }
template <class T>
inline V3T<T> load3(const T* v) {
  return {v[0], v[1], v[2]};
}
template <class T>
inline void store3(T* out, const V3T<T>& a) {
  out[0] = a.x;
  out[1] = a.y;
  out[2] = a.z;
}
inline void store3(Eigen::Vector3d& out, const V3& a) { store3(out.data(), a); }

template <class T>
struct M3T {  // by columns
  V3T<T> c0, c1, c2;
};
using M3 = M3T<double>;
template <class T>
inline V3T<T> operator*(const M3T<T>& m, const V3T<T>& v) {
  return v.x * m.c0 + v.y * m.c1 + v.z * m.c2;
}
template <class T>
inline V3T<T> tmul(const M3T<T>& m, const V3T<T>& v) {
  return {dot(m.c0, v), dot(m.c1, v), dot(m.c2, v)};
}  // m^T v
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

template <class T>
inline M3T<T> operator+(const M3T<T>& a, const M3T<T>& b) {
  return {a.c0 + b.c0, a.c1 + b.c1, a.c2 + b.c2};
}
template <class T>
inline M3T<T> operator-(const M3T<T>& a, const M3T<T>& b) {
  return {a.c0 - b.c0, a.c1 - b.c1, a.c2 - b.c2};
}
template <class T>
inline M3T<T> skew(const V3T<T>& a) {
  return {{0.0, a.z, -a.y}, {-a.z, 0.0, a.x}, {a.y, -a.x, 0.0}};
}  // [a]x
template <class T>
inline M3T<T> minus_outer(const M3T<T>& m, const V3T<T>& u, const V3T<T>& v) {  // m - u v^T
  return {m.c0 - v.x * u, m.c1 - v.y * u, m.c2 - v.z * u};
}
template <class T>
inline M3T<T> cross_left(const V3T<T>& r, const M3T<T>& m) {
  return {cross(r, m.c0), cross(r, m.c1), cross(r, m.c2)};
}  // [r]x m
template <class T>
inline M3T<T> cross_right(const M3T<T>& m, const V3T<T>& r) {  // m [r]x: column j is m (r x e_j)
  return {r.z * m.c1 - r.y * m.c2, r.x * m.c2 - r.z * m.c0, r.y * m.c0 - r.x * m.c1};
}

template <class T>
struct S3T {  // symmetric
  T xx, yy, zz, xy, xz, yz;
};
using S3 = S3T<double>;
template <class T>
inline V3T<T> operator*(const S3T<T>& s, const V3T<T>& v) {
  return {s.xx * v.x + s.xy * v.y + s.xz * v.z, s.xy * v.x + s.yy * v.y + s.yz * v.z,
          s.xz * v.x + s.yz * v.y + s.zz * v.z};
}
template <class T>
inline S3T<T> operator+(const S3T<T>& a, const S3T<T>& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
}
inline S3 load_sym3(const Eigen::Matrix3d& m) {
  const double* p = m.data();
  return {p[0], p[4], p[8], p[3], p[6], p[7]};
}
template <class T>
inline S3T<T> load_sym3(const T* p) {
  return {p[0], p[1], p[2], p[3], p[4], p[5]};
}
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
template <class T>
inline void store_sym3(T* p, const S3T<T>& s) {
  p[0] = s.xx;
  p[1] = s.yy;
  p[2] = s.zz;
  p[3] = s.xy;
  p[4] = s.xz;
  p[5] = s.yz;
}

template <class T>
inline M3T<T> full(const S3T<T>& s) {
  return {{s.xx, s.xy, s.xz}, {s.xy, s.yy, s.yz}, {s.xz, s.yz, s.zz}};
}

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
// origin and axis: the module's (x, y, z); the axis is read only for kind -1.
template <class T>
[[gnu::always_inline]] inline void joint_frame(const T* origin, const T* axis, int kind, const T& s, const T& co,
                                               const M3T<T>& Rp, const V3T<T>& pp, M3T<T>& R, V3T<T>& p, V3T<T>& z) {
  p = pp + Rp * load3(origin);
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
      const V3T<T> a = load3(axis);
      z = Rp * a;
      const T vc = 1.0 - co;
      R.c0 = co * Rp.c0 + s * cross(z, Rp.c0) + (vc * a.x) * z;
      R.c1 = co * Rp.c1 + s * cross(z, Rp.c1) + (vc * a.y) * z;
      R.c2 = co * Rp.c2 + s * cross(z, Rp.c2) + (vc * a.z) * z;
    }
  }
}

// R diag(l) R^T = sum_k l_k r_k r_k^T over the columns r_k of R.
template <class T>
inline S3T<T> rotate_diagonal_inertia(const M3T<T>& R, const T& l0, const T& l1, const T& l2) {
  const V3T<T> a0 = l0 * R.c0, a1 = l1 * R.c1, a2 = l2 * R.c2;
  return {a0.x * R.c0.x + a1.x * R.c1.x + a2.x * R.c2.x, a0.y * R.c0.y + a1.y * R.c1.y + a2.y * R.c2.y,
          a0.z * R.c0.z + a1.z * R.c1.z + a2.z * R.c2.z, a0.x * R.c0.y + a1.x * R.c1.y + a2.x * R.c2.y,
          a0.x * R.c0.z + a1.x * R.c1.z + a2.x * R.c2.z, a0.y * R.c0.z + a1.y * R.c1.z + a2.y * R.c2.z};
}

// R J R^T for a symmetric J (columns j0, j1, j2).
template <class T>
inline S3T<T> rotate_inertia(const M3T<T>& R, const M3T<T>& J) {
  const V3T<T> a0 = R * J.c0, a1 = R * J.c1, a2 = R * J.c2;  // columns of R J
  return {a0.x * R.c0.x + a1.x * R.c1.x + a2.x * R.c2.x, a0.y * R.c0.y + a1.y * R.c1.y + a2.y * R.c2.y,
          a0.z * R.c0.z + a1.z * R.c1.z + a2.z * R.c2.z, a0.x * R.c0.y + a1.x * R.c1.y + a2.x * R.c2.y,
          a0.x * R.c0.z + a1.x * R.c1.z + a2.x * R.c2.z, a0.y * R.c0.z + a1.y * R.c1.z + a2.y * R.c2.z};
}

}  // namespace mrm::dynamics_kernels
