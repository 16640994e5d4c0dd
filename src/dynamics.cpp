#include "mrm/dynamics.hpp"

#include <Eigen/Geometry>

namespace mrm {

namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;

// Inertia about a point displaced by r from the centre of mass (parallel-axis theorem).
Matrix3d parallel_axis(const Matrix3d& I_com, double mass, const Vector3d& r) {
  return I_com + mass * (r.squaredNorm() * Matrix3d::Identity() - r * r.transpose());
}
}  // namespace

DynamicsData::DynamicsData(const Model& model) : n(model.dof()) {
  const auto un = static_cast<std::size_t>(n);
  R.assign(un, Matrix3d::Identity());
  p.assign(un, Vector3d::Zero());
  z.assign(un, Vector3d::Zero());
  c.assign(un, Vector3d::Zero());
  I.assign(un, Matrix3d::Zero());
  omega.assign(un, Vector3d::Zero());
  domega.assign(un, Vector3d::Zero());
  acc.assign(un, Vector3d::Zero());
  force.assign(un, Vector3d::Zero());
  moment.assign(un, Vector3d::Zero());
  cm.assign(un, 0.0);
  cc.assign(un, Vector3d::Zero());
  cI.assign(un, Matrix3d::Zero());
  M = Eigen::MatrixXd::Zero(n, n);
}

void forward_kinematics(const Model& model, DynamicsData& d, const Eigen::VectorXd& q) noexcept {
  Matrix3d R_prev = Matrix3d::Identity();
  Vector3d p_prev = Vector3d::Zero();
  for (int i = 0; i < d.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointModule& m = model.modules[k];
    d.p[k] = p_prev + R_prev * m.origin;
    d.z[k] = R_prev * m.axis;  // the axis is invariant under its own rotation
    d.R[k] = R_prev * Eigen::AngleAxisd(q[i], m.axis).toRotationMatrix();
    d.c[k] = d.p[k] + d.R[k] * m.com;
    d.I[k] = d.R[k] * m.inertia * d.R[k].transpose();
    R_prev = d.R[k];
    p_prev = d.p[k];
  }
}

void rnea(const Model& model, DynamicsData& d, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
          double gravity_scale, Eigen::Ref<Eigen::VectorXd> tau) noexcept {
  // Forward pass: velocities and accelerations of each link (world frame). Gravity enters as an
  // upward acceleration of the base.
  Vector3d w_prev = Vector3d::Zero(), dw_prev = Vector3d::Zero();
  Vector3d a_prev = -gravity_scale * model.gravity;
  Vector3d p_prev = Vector3d::Zero();
  for (int i = 0; i < d.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector3d r = d.p[k] - p_prev;  // from the previous origin to this one
    d.acc[k] = a_prev + dw_prev.cross(r) + w_prev.cross(w_prev.cross(r));
    d.omega[k] = w_prev + d.z[k] * dq[i];
    d.domega[k] = dw_prev + d.z[k] * ddq[i] + w_prev.cross(d.z[k] * dq[i]);
    w_prev = d.omega[k];
    dw_prev = d.domega[k];
    a_prev = d.acc[k];
    p_prev = d.p[k];
  }
  // Backward pass: force and moment (about p_i) transmitted from link i-1 to link i.
  for (int i = d.n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const JointModule& m = model.modules[k];
    const Vector3d rc = d.c[k] - d.p[k];
    const Vector3d a_c = d.acc[k] + d.domega[k].cross(rc) + d.omega[k].cross(d.omega[k].cross(rc));
    Vector3d f = m.mass * a_c;
    Vector3d n = d.I[k] * d.domega[k] + d.omega[k].cross(d.I[k] * d.omega[k]) + rc.cross(f);
    if (i + 1 < d.n) {
      f += d.force[k + 1];
      n += d.moment[k + 1] + (d.p[k + 1] - d.p[k]).cross(d.force[k + 1]);
    }
    d.force[k] = f;
    d.moment[k] = n;
    tau[i] = d.z[k].dot(n);
  }
}

void crba(const Model& model, DynamicsData& d) noexcept {
  // Composite bodies i..n-1 (mass, centre of mass, inertia about it), from the tip inward.
  for (int i = d.n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    const double m = model.modules[k].mass;
    if (i + 1 == d.n) {
      d.cm[k] = m;
      d.cc[k] = d.c[k];
      d.cI[k] = d.I[k];
    } else {
      const double mt = d.cm[k + 1];
      d.cm[k] = m + mt;
      d.cc[k] = (m * d.c[k] + mt * d.cc[k + 1]) / d.cm[k];
      d.cI[k] = parallel_axis(d.I[k], m, d.c[k] - d.cc[k]) + parallel_axis(d.cI[k + 1], mt, d.cc[k + 1] - d.cc[k]);
    }
  }
  // Column i: the spatial force that a unit acceleration of joint i (rotation about z_i through
  // p_i) needs on composite body i, projected on every joint j <= i.
  for (int i = 0; i < d.n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector3d r = d.cc[k] - d.p[k];
    const Vector3d F = d.cm[k] * d.z[k].cross(r);                      // N per rad/s^2
    const Vector3d N = d.cI[k] * d.z[k] + r.cross(F);                  // about p_i
    for (int j = 0; j <= i; ++j) {
      const auto l = static_cast<std::size_t>(j);
      const double Mji = d.z[l].dot(N + (d.p[k] - d.p[l]).cross(F));
      d.M(j, i) = Mji;
      d.M(i, j) = Mji;
    }
  }
}

}  // namespace mrm
