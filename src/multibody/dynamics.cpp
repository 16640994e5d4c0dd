#include "mrm/multibody/dynamics.hpp"

#include "dynamics_kernels.hpp"

#include <cmath>
#include <limits>

namespace mrm {

using namespace dynamics_kernels;

DynamicsData::DynamicsData(const Model& model) : n(model.dof()) {
  const auto un = static_cast<std::size_t>(n);
  R.assign(un, Eigen::Matrix3d::Identity());
  p.assign(un, Eigen::Vector3d::Zero());
  z.assign(un, Eigen::Vector3d::Zero());
  c.assign(un, Eigen::Vector3d::Zero());
  I.assign(un, Eigen::Matrix3d::Zero());
  omega.assign(un, Eigen::Vector3d::Zero());
  domega.assign(un, Eigen::Vector3d::Zero());
  acc.assign(un, Eigen::Vector3d::Zero());
  force.assign(un, Eigen::Vector3d::Zero());
  moment.assign(un, Eigen::Vector3d::Zero());
  cm.assign(un, 0.0);
  cc.assign(un, Eigen::Vector3d::Zero());
  cI.assign(un, Eigen::Matrix3d::Zero());
  M = Eigen::MatrixXd::Zero(n, n);
  art.assign(un, ArticulatedLink{});
  axis_kind.assign(un, -1);
  angle_cell.assign(un, AngleCell{std::numeric_limits<long>::min(), 0.0, 1.0});
  inertia_about_origin.assign(un, Eigen::Matrix3d::Zero());
  inertia_about_origin_diagonal.assign(un, 0);
  inertia_diagonal.assign(un, 0);
  base_inertia_axis.setZero();
  for (std::size_t k = 0; k < un && k < model.modules.size(); ++k) {
    const JointModule& m = model.modules[k];
    const Eigen::Matrix3d J =
        m.inertia + m.mass * (m.com.squaredNorm() * Eigen::Matrix3d::Identity() - m.com * m.com.transpose());
    inertia_about_origin[k] = J;
    if (k == 0) base_inertia_axis = J * m.axis;
    const Eigen::Matrix3d& Ic = m.inertia;
    inertia_diagonal[k] =
        Ic(0, 1) == 0.0 && Ic(0, 2) == 0.0 && Ic(1, 2) == 0.0 && Ic(1, 0) == 0.0 && Ic(2, 0) == 0.0 && Ic(2, 1) == 0.0;
    inertia_about_origin_diagonal[k] =
        J(0, 1) == 0.0 && J(0, 2) == 0.0 && J(1, 2) == 0.0 && J(1, 0) == 0.0 && J(2, 0) == 0.0 && J(2, 1) == 0.0;
    const Eigen::Vector3d& a = m.axis;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(j);
      if (a == e) axis_kind[k] = static_cast<signed char>(j);
      if (a == -e) axis_kind[k] = static_cast<signed char>(3 + j);
    }
  }
}

double rotor_coupling_acceleration(const DynamicsData& data, int i, const Eigen::VectorXd& ddq,
                                   const Eigen::VectorXd& dq) noexcept {
  double coupling = 0.0;
  for (int j = 0; j < i; ++j) {
    coupling += data.z[static_cast<std::size_t>(i)].dot(data.z[static_cast<std::size_t>(j)]) * ddq[j];
    for (int k = 0; k < j; ++k)
      coupling += data.z[static_cast<std::size_t>(i)].dot(
                      data.z[static_cast<std::size_t>(k)].cross(data.z[static_cast<std::size_t>(j)])) *
                  dq[k] * dq[j];
  }
  return coupling;
}

void forward_kinematics(const Model& model, DynamicsData& d, const Eigen::VectorXd& q) noexcept {
  M3 Rp{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  V3 pp{0, 0, 0};
  for (int i = 0; i < d.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointModule& m = model.modules[k];
    M3 R;
    V3 p, z;
    double s, co;
    sin_cos(q[i], d.angle_cell[k], s, co);
    joint_frame(m.origin.data(), m.axis.data(), d.axis_kind[k], s, co, Rp, pp, R, p, z);
    store3(d.p[k], p);
    store3(d.z[k], z);
    stm(d.R[k], R);
    store3(d.c[k], p + R * load3(m.com));
    const Eigen::Matrix3d& Il = m.inertia;
    store_sym3(d.I[k], d.inertia_diagonal[k] ? rotate_diagonal_inertia(R, Il(0, 0), Il(1, 1), Il(2, 2))
                                             : rotate_inertia(R, ldm(Il)));
    Rp = R;
    pp = p;
  }
}

void rnea(const Model& model, DynamicsData& d, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
          double gravity_scale, Eigen::Ref<Eigen::VectorXd> tau) noexcept {
  // Forward pass: velocities and accelerations of each link (world frame). Gravity enters as an
  // upward acceleration of the base.
  V3 w{0, 0, 0}, dw{0, 0, 0};
  V3 a = -gravity_scale * load3(model.gravity);
  V3 p_prev{0, 0, 0};
  for (int i = 0; i < d.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const V3 p = load3(d.p[k]), z = load3(d.z[k]);
    const V3 r = p - p_prev;  // from the previous origin to this one
    const V3 zq = dq[i] * z;
    a = a + cross(dw, r) + cross(w, cross(w, r));
    store3(d.acc[k], a);
    dw = dw + ddq[i] * z + cross(w, zq);
    w += zq;
    store3(d.omega[k], w);
    store3(d.domega[k], dw);
    p_prev = p;
  }
  // Backward pass: force and moment (about p_i) transmitted from link i-1 to link i.
  V3 f_next{0, 0, 0}, n_next{0, 0, 0}, p_next{0, 0, 0};
  for (int i = d.n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const double mass = model.modules[k].mass;
    const V3 p = load3(d.p[k]), wi = load3(d.omega[k]), dwi = load3(d.domega[k]);
    const S3 Ii = load_sym3(d.I[k]);
    const V3 rc = load3(d.c[k]) - p;
    const V3 a_c = load3(d.acc[k]) + cross(dwi, rc) + cross(wi, cross(wi, rc));
    V3 f = mass * a_c;
    V3 n = Ii * dwi + cross(wi, Ii * wi) + cross(rc, f);
    if (i + 1 < d.n) {
      f += f_next;
      n += n_next + cross(p_next - p, f_next);
    }
    store3(d.force[k], f);
    store3(d.moment[k], n);
    tau[i] = dot(load3(d.z[k]), n);
    f_next = f;
    n_next = n;
    p_next = p;
  }
}

void crba(const Model& model, DynamicsData& d) noexcept {
  // Composite bodies i..n-1 (mass, centre of mass, inertia about it), from the tip inward.
  double mt = 0.0;
  V3 ct{0, 0, 0};
  S3 It{0, 0, 0, 0, 0, 0};
  for (int i = d.n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const double m = model.modules[k].mass;
    const V3 ci = load3(d.c[k]);
    const S3 Ii = load_sym3(d.I[k]);
    if (i + 1 == d.n) {
      mt = m;
      ct = ci;
      It = Ii;
    } else {
      const double mc = m + mt;
      const V3 cc = (1.0 / mc) * (m * ci + mt * ct);
      It = parallel_axis(Ii, m, ci - cc) + parallel_axis(It, mt, ct - cc);
      mt = mc;
      ct = cc;
    }
    d.cm[k] = mt;
    store3(d.cc[k], ct);
    store_sym3(d.cI[k], It);
  }
  // Column i: the spatial force that a unit acceleration of joint i (rotation about z_i through
  // p_i) needs on composite body i, projected on every joint j <= i.
  for (int i = 0; i < d.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const V3 pi = load3(d.p[k]), zi = load3(d.z[k]);
    const V3 r = load3(d.cc[k]) - pi;
    const V3 F = d.cm[k] * cross(zi, r);                 // N per rad/s^2
    const V3 N = load_sym3(d.cI[k]) * zi + cross(r, F);  // about p_i
    for (int j = 0; j <= i; ++j) {
      const auto l = static_cast<std::size_t>(j);
      const double Mji = dot(load3(d.z[l]), N + cross(pi - load3(d.p[l]), F));
      d.M(j, i) = Mji;
      d.M(i, j) = Mji;
    }
  }
}

}  // namespace mrm
