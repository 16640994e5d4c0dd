#pragma once
// Rigid-body dynamics of the link side of a serial chain of revolute joints, on Eigen, for any
// number of joints: forward kinematics, the recursive Newton-Euler algorithm (RNEA), the
// composite-rigid-body algorithm (CRBA) and the articulated-body algorithm (ABA). All quantities
// in the world (base) frame. Functions take (const Model&, DynamicsData&, ...) and allocate nothing.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products of the world-frame vectors below
#include <vector>

#include "mrm/multibody/model.hpp"

namespace mrm {

// Per-link workspace of the articulated-body algorithm. Spatial quantities use world-aligned
// axes and link i's joint origin p_i as reference point, angular part first: a spatial inertia
// is [A B; B^T C], a motion [angular; linear], a force [moment; force]. Symmetric 3x3 blocks
// are stored as (xx, yy, zz, xy, xz, yz), vectors as (x, y, z). The articulated inertias
// themselves are passed from link to link in registers, not stored. Templated on the scalar:
// ArticulatedLinkT<double> is the scalar path's; the batched path (batched_dynamics.hpp) keeps
// one per link with one lane per episode in each field.
template <class T>
struct ArticulatedLinkT {
  T A[6];          // the link's own rotational inertia about p_i (world axes; not for link 0)
  T mc[3];         // mass * (c_i - p_i)
  T r[3];          // p_i - p_{i-1}, m (p_{-1} = base origin)
  T Ua[3], Ub[3];  // U = I^A S_i, S_i = [z_i; 0]
  T Va[3], Vb[3];  // coupled variant only: V = I^A^T S_i + kappa_i S_i (q''_i reads V)
  T inv_D;         // 1 / (S^T I^A S + armature_i)
  T cn[3], cf[3];  // velocity-product acceleration v_i x S_i dq_i
  T bn[3], bf[3];  // the link's bias force v x* I v, plus the child's I^a c
  T u;             // Q_i - S^T p^A_i (written by aba_solve)
};
using ArticulatedLink = ArticulatedLinkT<double>;

struct DynamicsData {
  explicit DynamicsData(const Model& model);
  int n = 0;
  // Written by forward_kinematics():
  std::vector<Eigen::Matrix3d> R;  // n, world orientation of joint frame i
  std::vector<Eigen::Vector3d> p;  // n, world position of joint i's origin, m
  std::vector<Eigen::Vector3d> z;  // n, world joint axis (unit)
  std::vector<Eigen::Vector3d> c;  // n, world centre of mass of link i, m
  std::vector<Eigen::Matrix3d> I;  // n, world inertia of link i about its COM, kg m^2
  // Written by rnea():
  std::vector<Eigen::Vector3d> omega;   // n, angular velocity of link i, rad/s
  std::vector<Eigen::Vector3d> domega;  // n, angular acceleration, rad/s^2
  std::vector<Eigen::Vector3d> acc;     // n, linear acceleration of joint i's origin, m/s^2
  std::vector<Eigen::Vector3d> force;   // n, force on link i from link i-1, N
  std::vector<Eigen::Vector3d> moment;  // n, moment about p_i on link i from link i-1, N m
  // Written by crba(): composite body i..n-1
  std::vector<double> cm;           // n, mass, kg
  std::vector<Eigen::Vector3d> cc;  // n, centre of mass, m
  std::vector<Eigen::Matrix3d> cI;  // n, inertia about cc, kg m^2
  Eigen::MatrixXd M;                // n x n joint-space inertia (link side only)
  // Written by aba_factor() and aba_solve():
  std::vector<ArticulatedLink> art;  // n
  // Constant, from the model: 0..2 when module i's axis is +x, +y, +z, 3..5 for -x, -y, -z,
  // -1 for any other axis (the kinematics then use the general Rodrigues formula); and each
  // link's inertia about its joint origin in its own frame (for aba_factor).
  std::vector<signed char> axis_kind;                        // n
  std::vector<Eigen::Matrix3d> inertia_about_origin;         // n, kg m^2
  std::vector<unsigned char> inertia_about_origin_diagonal;  // n, 1 when it is diagonal (R J R^T is then cheaper)
  std::vector<unsigned char> inertia_diagonal;  // n, 1 when the module's inertia (about the COM) is diagonal
  Eigen::Vector3d base_inertia_axis;            // module 0's inertia about its origin times its axis (own frame)
  // Written by the kinematics: libm's sin and cos at the start of the 1/256 rad cell each joint
  // angle was last in (see forward_kinematics).
  struct AngleCell {
    long cell;
    double sin, cos;
  };
  std::vector<AngleCell> angle_cell;  // n
};

// Link frames, axes, COMs and world inertias at q. sin(q_i) and cos(q_i) come from libm's values
// at g = trunc(256 q_i) / 256 and the addition theorem with short Taylor series for q_i - g
// (|q_i - g| < 2^-8; truncation below 1e-18), so libm is called only when a joint enters a new
// 1/256 rad cell: an absolute error below 2.3e-16, a deterministic function of q.
void forward_kinematics(const Model& model, DynamicsData& data, const Eigen::VectorXd& q) noexcept;

// Eq. (1)'s rotor coupling of joint i, rad/s^2: sum_{j<i} z_i^T z_j ddq_j + sum_{k<j<i}
// z_i^T (z_k x z_j) dq_k dq_j, the acceleration of link i-1 about z_i that module i's rotor
// feels besides gamma_i ddq_i (times I_m it is a motor-side torque). Reads data.z
// (forward_kinematics()).
double rotor_coupling_acceleration(const DynamicsData& data, int i, const Eigen::VectorXd& ddq,
                                   const Eigen::VectorXd& dq) noexcept;

// Inverse dynamics (link side): tau = M(q) ddq + C(q,dq) dq + g_scale * G(q), N m at the joints.
// Uses the kinematics already in data (call forward_kinematics first).
void rnea(const Model& model, DynamicsData& data, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
          double gravity_scale, Eigen::Ref<Eigen::VectorXd> tau) noexcept;

// Joint-space inertia matrix into data.M (uses the kinematics already in data).
void crba(const Model& model, DynamicsData& data) noexcept;

// Forward dynamics in O(n) by the articulated-body algorithm (Featherstone), for
//   (M(q) + diag(armature)) ddq + C(q,dq) dq + G(q) = Q,
// split in two so that a second right-hand side Q at the same (q, dq) costs only the O(n)
// vector passes:
//   aba_factor(): kinematics (writes p and z of data, not R, c, I), velocities, velocity-product
//     terms, articulated inertias: everything that depends on q and dq only. Returns false when
//     a joint's articulated inertia is not positive (or not finite).
//   aba_solve(): ddq for the joint forces Q (link side, N m), gravity included; also returns the
//     link-side joint torque tau_link = M ddq + C dq + G = Q - armature .* ddq (may alias Q).
bool aba_factor(const Model& model, DynamicsData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                const Eigen::VectorXd& armature) noexcept;
void aba_solve(const Model& model, DynamicsData& data, const Eigen::VectorXd& Q, const Eigen::VectorXd& armature,
               Eigen::VectorXd& ddq, Eigen::VectorXd& tau_link) noexcept;

// The same for the rotor-coupled joint equations (Eq. 1 with rotor_coupling true):
//   (M(q) + diag(armature)) ddq + C(q,dq) dq + G(q) + kappa .* (z_i . domega_{i-1})_i = Q,
// where domega_{i-1} is the angular acceleration of link i-1 (zero for i = 0) and kappa_i =
// gamma_i I_m,i: the reaction of rotor i's spin on the link carrying it. Still O(n); the
// articulated inertias are not symmetric (docs/model.md, "Coupled articulated-body algorithm").
// tau_link = M ddq + C dq + G = Q - armature .* ddq - kappa .* (z_i . domega_{i-1})_i.
bool aba_factor_coupled(const Model& model, DynamicsData& data, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                        const Eigen::VectorXd& armature, const Eigen::VectorXd& kappa) noexcept;
void aba_solve_coupled(const Model& model, DynamicsData& data, const Eigen::VectorXd& Q,
                       const Eigen::VectorXd& armature, const Eigen::VectorXd& kappa, Eigen::VectorXd& ddq,
                       Eigen::VectorXd& tau_link) noexcept;

}  // namespace mrm
