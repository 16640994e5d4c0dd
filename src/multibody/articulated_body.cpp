// The articulated-body algorithm (Featherstone) for the chain with each joint's reflected rotor
// inertia added to its D_i: O(n) forward dynamics in two variants (docs/model.md):
// aba_factor/aba_solve for rotor_coupling false, and aba_factor_coupled/aba_solve_coupled for
// rotor_coupling true (Eq. 1's rotor terms; the second half of this file). Both share the
// kinematics pass, the force pass and the helpers below.
#include <cmath>

#include "dynamics_kernels.hpp"
#include "mrm/multibody/dynamics.hpp"

namespace mrm {

using namespace dynamics_kernels;

namespace {

// Stores 1 / D, D = S^T I^A S + armature, the pivot of link L's joint; false when D is not a
// positive finite number (the articulated inertia is then not usable).
inline bool store_inverse_pivot(ArticulatedLink& L, double D) noexcept {
  if (!(D > 0.0) || !std::isfinite(D)) return false;
  L.inv_D = 1.0 / D;
  return true;
}

// A link's rotational inertia A about p_i moved to p_{i-1} = p_i - r (parallel-axis theorem):
// the COM offset becomes rc + r, so mc' = mc + m r, and
// A' = A + m ([rc']x[rc']x^T - [rc]x[rc]x^T) = A + (|mc'|^2 - |mc|^2)/m 1 - (mc' mc'^T - mc mc^T)/m.
inline S3 rotational_inertia_moved(const S3& A, const V3& mc, double m, const V3& r, V3& mcp) noexcept {
  mcp = mc + m * r;
  const double im = 1.0 / m, dsq = (dot(mcp, mcp) - dot(mc, mc)) * im;
  return {A.xx + dsq - (mcp.x * mcp.x - mc.x * mc.x) * im, A.yy + dsq - (mcp.y * mcp.y - mc.y * mc.y) * im,
          A.zz + dsq - (mcp.z * mcp.z - mc.z * mc.z) * im, A.xy - (mcp.x * mcp.y - mc.x * mc.y) * im,
          A.xz - (mcp.x * mcp.z - mc.x * mc.z) * im,       A.yz - (mcp.y * mcp.z - mc.y * mc.z) * im};
}

// The tip's I^a c moved to p_{i-1} (moment += r x force), for I^a = I - U X^T / D with the
// tip's own inertia I: I^a c = I c - U (X . c) / D, I c = [A cn + mc x cf; cn x mc + m cf].
// xc_over_D is (X . c) / D (X = U, or V in the coupled variant).
inline void tip_bias_moved(const S3& A, const V3& mc, double m, const V3& cn, const V3& cf, const V3& r, const V3& Ua,
                           const V3& Ub, double xc_over_D, V3& moment, V3& force) noexcept {
  force = cross(cn, mc) + m * cf - xc_over_D * Ub;
  moment = A * cn + cross(mc, cf) - xc_over_D * Ua + cross(r, force);
}

// Pass 2 of both solves, force part (tip to base): p^A_i = bias_i + (child's p^A + U u / D,
// moved to p_i), and u_i = Q_i - S^T p^A_i into each link.
inline void force_pass(DynamicsData& d, const Eigen::VectorXd& Q) noexcept {
  V3 carry_n{0, 0, 0}, carry_f{0, 0, 0};
  for (int i = d.n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    ArticulatedLink& L = d.art[k];
    const V3 pn = load3(L.bn) + carry_n, pf = load3(L.bf) + carry_f;
    L.u = Q[i] - dot(load3(d.z[k]), pn);
    if (i == 0) break;
    const double ud = L.u * L.inv_D;
    const V3 an = pn + ud * load3(L.Ua), af = pf + ud * load3(L.Ub);
    carry_n = an + cross(load3(L.r), af);
    carry_f = af;
  }
}

// Pass 1 of both variants (base to tip): kinematics; velocity of each link, its velocity-product
// acceleration, its bias force v x* I v and its rotational inertia, all about p_i.
[[gnu::always_inline]] inline void velocity_pass(const Model& model, DynamicsData& d, const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& dq) noexcept {
  const int n = d.n;
  M3 Rp{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  V3 pp{0, 0, 0};
  V3 w{0, 0, 0};  // angular velocity of link i-1, then of link i
  V3 v{0, 0, 0};  // velocity of the material point of link i-1 at p_{i-1}, then at p_i
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const JointModule& mod = model.modules[k];
    ArticulatedLink& L = d.art[k];
    M3 R;
    V3 p, z;
    double sn, cs;
    sin_cos(q[i], d.angle_cell[k], sn, cs);
    joint_frame(mod, d.axis_kind[k], sn, cs, Rp, pp, R, p, z);
    store3(d.p[k], p);
    store3(d.z[k], z);
    const V3 rc = R * load3(mod.com);
    const double m = mod.mass;
    const V3 mc = m * rc;
    store3(L.mc, mc);
    const V3 r = p - pp;
    store3(L.r, r);
    const V3 s = dq[i] * z;
    const Eigen::Matrix3d& J = d.inertia_about_origin[k];
    if (i == 0) {
      // The base is at rest: no velocity product, v stays zero. Link 0 turns about its own,
      // fixed axis z = a: A z = R J R^T a = R (J a), and A w = dq_0 A z, so link 0 needs only
      // U's own part A z (kept in L.Ua for pass 2), not A.
      store3(L.cn, V3{0, 0, 0});
      store3(L.cf, V3{0, 0, 0});
      w = s;
      const V3 Az = R * load3(d.base_inertia_axis);
      store3(L.Ua, Az);
      store3(L.bn, cross(w, dq[i] * Az));
      store3(L.bf, cross(w, cross(w, mc)));
    } else {
      const S3 A = d.inertia_about_origin_diagonal[k] ? rotate_diagonal_inertia(R, J(0, 0), J(1, 1), J(2, 2))
                                                      : rotate_inertia(R, ldm(J));  // about p_i
      store_sym3(L.A, A);
      v += cross(w, r);  // p_i lies on joint i's axis: the same for link i-1 and link i
      store3(L.cn, cross(w, s));
      store3(L.cf, cross(v, s));
      w += s;
      const V3 hf = m * v + cross(w, mc);  // linear momentum
      const V3 hn = A * w + cross(mc, v);  // angular momentum about p_i
      store3(L.bn, cross(w, hn) + cross(v, hf));
      store3(L.bf, cross(w, hf));
    }
    Rp = R;
    pp = p;
  }
}

}  // namespace

bool aba_factor(const Model& model, DynamicsData& d, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                const Eigen::VectorXd& armature) noexcept {
  const int n = d.n;
  velocity_pass(model, d, q, dq);
  // Pass 2 (tip to base): articulated inertias I^A = [A B; B^T C] (the link's own plus what its
  // child hands over); each link hands I^a = I^A - U U^T / D and I^a c, moved from p_i to
  // p_{i-1}, to its parent. Link 0 needs only U_0 = I^A_0 S_0, so link 1 hands over just
  // (F I^a F^T) S_0 instead of the whole matrix.
  S3 child_A{0, 0, 0, 0, 0, 0}, child_C{0, 0, 0, 0, 0, 0};
  M3 child_B{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  V3 child_bn{0, 0, 0}, child_bf{0, 0, 0};  // the child's I^a c about p_i
  V3 child_Ua{0, 0, 0}, child_Ub{0, 0, 0};  // for link 0: the child's (F I^a F^T) S_0
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    ArticulatedLink& L = d.art[k];
    const double m = model.modules[k].mass;
    const V3 z = load3(d.z[k]), mc = load3(L.mc);
    const V3 bn = load3(L.bn) + child_bn, bf = load3(L.bf) + child_bf;
    store3(L.bn, bn);
    store3(L.bf, bf);
    if (i == 0) {
      // The link's own U (A z from pass 1; B = m [rc]x, so B^T z = z x mc) plus the child's.
      const V3 Ua = load3(L.Ua) + child_Ua, Ub = cross(z, mc) + child_Ub;
      store3(L.Ua, Ua);
      store3(L.Ub, Ub);
      const double D = dot(z, Ua) + armature[i];
      if (!store_inverse_pivot(L, D)) return false;
      break;
    }
    if (i == n - 1 && i >= 2) {
      // The tip: I^A is the link's own inertia, so F I^a F^T = (the link's inertia about
      // p_{i-1}: parallel axis) - (F U)(F U)^T / D, cheaper than moving a general I^a.
      const S3 A = load_sym3(L.A);
      const V3 Ua = A * z, Ub = cross(z, mc);
      store3(L.Ua, Ua);
      store3(L.Ub, Ub);
      const double D = dot(z, Ua) + armature[i];
      if (!store_inverse_pivot(L, D)) return false;
      const double inv_D = L.inv_D;
      const V3 cn = load3(L.cn), cf = load3(L.cf), r = load3(L.r);
      tip_bias_moved(A, mc, m, cn, cf, r, Ua, Ub, (dot(Ua, cn) + dot(Ub, cf)) * inv_D, child_bn, child_bf);
      // The link's inertia about p_{i-1}.
      V3 mcp;
      const S3 Ap = rotational_inertia_moved(A, mc, m, r, mcp);
      const V3 Uap = Ua + cross(r, Ub);  // F U
      const V3 ua = inv_D * Uap, ub = inv_D * Ub;
      child_A = S3{Ap.xx - ua.x * Uap.x, Ap.yy - ua.y * Uap.y, Ap.zz - ua.z * Uap.z,
                   Ap.xy - ua.x * Uap.y, Ap.xz - ua.x * Uap.z, Ap.yz - ua.y * Uap.z};
      child_B = M3{V3{0.0, mcp.z, -mcp.y} - Ub.x * ua, V3{-mcp.z, 0.0, mcp.x} - Ub.y * ua,
                   V3{mcp.y, -mcp.x, 0.0} - Ub.z * ua};
      child_C = S3{m - ub.x * Ub.x, m - ub.y * Ub.y, m - ub.z * Ub.z, -ub.x * Ub.y, -ub.x * Ub.z, -ub.y * Ub.z};
      continue;
    }
    const S3 A = load_sym3(L.A) + child_A;
    const M3 B{child_B.c0 + V3{0.0, mc.z, -mc.y}, child_B.c1 + V3{-mc.z, 0.0, mc.x},
               child_B.c2 + V3{mc.y, -mc.x, 0.0}};  // + m [rc]x
    const S3 C{child_C.xx + m, child_C.yy + m, child_C.zz + m, child_C.xy, child_C.xz, child_C.yz};
    const V3 Ua = A * z, Ub = tmul(B, z);
    store3(L.Ua, Ua);
    store3(L.Ub, Ub);
    const double D = dot(z, Ua) + armature[i];
    if (!store_inverse_pivot(L, D)) return false;
    const double inv_D = L.inv_D;
    const V3 ua = inv_D * Ua, ub = inv_D * Ub;
    const S3 Aa{A.xx - ua.x * Ua.x, A.yy - ua.y * Ua.y, A.zz - ua.z * Ua.z,
                A.xy - ua.x * Ua.y, A.xz - ua.x * Ua.z, A.yz - ua.y * Ua.z};
    const M3 Ba{B.c0 - Ub.x * ua, B.c1 - Ub.y * ua, B.c2 - Ub.z * ua};
    const S3 Ca{C.xx - ub.x * Ub.x, C.yy - ub.y * Ub.y, C.zz - ub.z * Ub.z,
                C.xy - ub.x * Ub.y, C.xz - ub.x * Ub.z, C.yz - ub.y * Ub.z};
    // I^a c, moved to p_{i-1} (moment += r x force).
    const V3 cn = load3(L.cn), cf = load3(L.cf), r = load3(L.r);
    const V3 fn = Aa * cn + Ba * cf;
    const V3 ff = tmul(Ba, cn) + Ca * cf;
    child_bn = fn + cross(r, ff);
    child_bf = ff;
    if (i == 1) {
      // (F I^a F^T) S_0 = F (I^a [z0; z0 x r]), F [n; f] = [n + r x f; f].
      const V3 z0 = load3(d.z[0]);
      const V3 t = cross(z0, r);
      const V3 yn = Aa * z0 + Ba * t, yf = tmul(Ba, z0) + Ca * t;
      child_Ua = yn + cross(r, yf);
      child_Ub = yf;
      continue;
    }
    // I^a moved to p_{i-1}: F I F^T with F = [1 [r]x; 0 1]:
    //   B' = B + [r]x C,  A' = A + [r]x B^T - B' [r]x,  C' = C.
    const V3 C0{Ca.xx, Ca.xy, Ca.xz}, C1{Ca.xy, Ca.yy, Ca.yz}, C2{Ca.xz, Ca.yz, Ca.zz};
    const M3 Bp{Ba.c0 + cross(r, C0), Ba.c1 + cross(r, C1), Ba.c2 + cross(r, C2)};
    // X = [r]x B^T: column j is r x (row j of B).
    const V3 X0 = cross(r, V3{Ba.c0.x, Ba.c1.x, Ba.c2.x});
    const V3 X1 = cross(r, V3{Ba.c0.y, Ba.c1.y, Ba.c2.y});
    const V3 X2 = cross(r, V3{Ba.c0.z, Ba.c1.z, Ba.c2.z});
    // Y = B' [r]x: row j is (row j of B') x r.
    const V3 Y0 = cross(V3{Bp.c0.x, Bp.c1.x, Bp.c2.x}, r);
    const V3 Y1 = cross(V3{Bp.c0.y, Bp.c1.y, Bp.c2.y}, r);
    const V3 Y2 = cross(V3{Bp.c0.z, Bp.c1.z, Bp.c2.z}, r);
    child_A = S3{Aa.xx + X0.x - Y0.x, Aa.yy + X1.y - Y1.y, Aa.zz + X2.z - Y2.z,
                 Aa.xy + X1.x - Y0.y, Aa.xz + X2.x - Y0.z, Aa.yz + X2.y - Y1.z};
    child_B = Bp;
    child_C = Ca;
  }
  return true;
}

void aba_solve(const Model& model, DynamicsData& d, const Eigen::VectorXd& Q, const Eigen::VectorXd& armature,
               Eigen::VectorXd& ddq, Eigen::VectorXd& tau_link) noexcept {
  const int n = d.n;
  force_pass(d, Q);
  // Pass 3 (base to tip): accelerations; gravity as an upward acceleration of the base (link
  // 0 has no velocity product and a base at rest).
  V3 an{0, 0, 0}, af = -load3(model.gravity);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const ArticulatedLink& L = d.art[k];
    if (i > 0) {
      af = af + cross(an, load3(L.r)) + load3(L.cf);  // moved from p_{i-1} to p_i, plus the velocity product
      an += load3(L.cn);
    }
    const double qdd = (L.u - dot(load3(L.Ua), an) - dot(load3(L.Ub), af)) * L.inv_D;
    an += qdd * load3(d.z[k]);
    ddq[i] = qdd;
    tau_link[i] = Q[i] - armature[i] * qdd;
  }
}

// The coupled variant (rotor_coupling true, docs/model.md "Coupled articulated-body
// algorithm"). Joint i's equation gains kappa_i z_i . (angular acceleration of link i-1), with
// kappa_i = gamma_i I_m,i; since z_i . (omega_{i-1} x z_i dq_i) = 0 this is kappa_i S_i^T a, a the
// parent's acceleration moved to p_i plus link i's velocity product, as ABA's q'' formula
// already reads it. So q''_i = (u_i - V_i^T a) / D_i with V_i = I^A_i^T S_i + kappa_i S_i and
// the articulated inertia handed to the parent is I^A - U V^T / D, U = I^A S: no longer
// symmetric, so all four 3x3 blocks [A B; E C] are general here.
bool aba_factor_coupled(const Model& model, DynamicsData& d, const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                        const Eigen::VectorXd& armature, const Eigen::VectorXd& kappa) noexcept {
  const int n = d.n;
  velocity_pass(model, d, q, dq);
  const M3 zero3{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  M3 child_A = zero3, child_B = zero3, cE = zero3, child_C = zero3;  // the child's F I^a F^T, about p_i
  V3 child_bn{0, 0, 0}, child_bf{0, 0, 0};                           // the child's I^a c about p_i
  V3 cWa{0, 0, 0}, cWb{0, 0, 0};                                     // for link 0: the child's (F I^a F^T)^T S_0
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    ArticulatedLink& L = d.art[k];
    const double m = model.modules[k].mass;
    const V3 z = load3(d.z[k]), mc = load3(L.mc);
    const V3 bn = load3(L.bn) + child_bn, bf = load3(L.bf) + child_bf;
    store3(L.bn, bn);
    store3(L.bf, bf);
    if (i == 0) {
      // The base does not move, so q''_0 reads only the linear part of V_0 (gravity); D_0 =
      // z . (I^A_0 S_0)_angular = z . (I^A_0^T S_0)_angular. Link 0's own inertia is symmetric:
      // its A z (pass 1) and B^T z = z x mc.
      const V3 Wa = load3(L.Ua) + cWa, Wb = cross(z, mc) + cWb;
      store3(L.Va, Wa);
      store3(L.Vb, Wb);
      const double D = dot(z, Wa) + armature[i];
      if (!store_inverse_pivot(L, D)) return false;
      break;
    }
    const V3 cn = load3(L.cn), cf = load3(L.cf), r = load3(L.r);
    if (i == n - 1 && i >= 2) {
      // The tip: I^A is the link's own (symmetric) inertia I, so U = [A z; z x mc], V = U +
      // kappa [z; 0], and F I^a F^T = (I about p_{i-1}) - (F U)(F V)^T / D, F V = F U + kappa [z; 0].
      const S3 As = load_sym3(L.A);
      const V3 Ua = As * z, Ub = cross(z, mc), Va = Ua + kappa[i] * z;
      store3(L.Ua, Ua);
      store3(L.Ub, Ub);
      store3(L.Va, Va);
      store3(L.Vb, Ub);
      const double D = dot(z, Ua) + armature[i];
      if (!store_inverse_pivot(L, D)) return false;
      const double inv_D = L.inv_D;
      tip_bias_moved(As, mc, m, cn, cf, r, Ua, Ub, (dot(Va, cn) + dot(Ub, cf)) * inv_D, child_bn, child_bf);
      // I about p_{i-1}.
      V3 mcp;
      const S3 Ap = rotational_inertia_moved(As, mc, m, r, mcp);
      const V3 Uap = Ua + cross(r, Ub), Vap = Uap + kappa[i] * z;
      const V3 ua = inv_D * Uap, ub = inv_D * Ub;
      const M3 Bp = skew(mcp);
      child_A = minus_outer(full(Ap), ua, Vap);
      child_B = minus_outer(Bp, ua, Ub);
      cE = minus_outer(skew(-mcp), ub, Vap);  // [mcp]x^T
      child_C = minus_outer(M3{{m, 0, 0}, {0, m, 0}, {0, 0, m}}, ub, Ub);
      continue;
    }
    const M3 Bo = skew(mc);  // the link's own B = m [rc]x; its own E = B^T = -B
    const M3 A = full(load_sym3(L.A)) + child_A, B = child_B + Bo, E = cE - Bo;
    const M3 C{child_C.c0 + V3{m, 0, 0}, child_C.c1 + V3{0, m, 0}, child_C.c2 + V3{0, 0, m}};
    const V3 Ua = A * z, Ue = E * z;                           // U = I^A S
    const V3 Va = tmul(A, z) + kappa[i] * z, Vb = tmul(B, z);  // V = I^A^T S + kappa S
    store3(L.Ua, Ua);
    store3(L.Ub, Ue);
    store3(L.Va, Va);
    store3(L.Vb, Vb);
    const double D = dot(z, Ua) + armature[i];
    if (!store_inverse_pivot(L, D)) return false;
    const double inv_D = L.inv_D;
    if (i == 1) {
      // Link 0 needs only I^a c and (F I^a F^T)^T S_0 = F (I^a^T w), w = F^T S_0 = [z0; z0 x r],
      // both without forming I^a: I^a c = I^A c - U (V . c) / D, I^a^T w = I^A^T w - V (U . w) / D.
      const double vc = (dot(Va, cn) + dot(Vb, cf)) * inv_D;
      const V3 ff = E * cn + C * cf - vc * Ue;
      child_bn = A * cn + B * cf - vc * Ua + cross(r, ff);
      child_bf = ff;
      const V3 z0 = load3(d.z[0]);
      const V3 t = cross(z0, r);
      const double uw = (dot(Ua, z0) + dot(Ue, t)) * inv_D;
      const V3 yn = tmul(A, z0) + tmul(E, t) - uw * Va, yf = tmul(B, z0) + tmul(C, t) - uw * Vb;
      cWa = yn + cross(r, yf);
      cWb = yf;
      continue;
    }
    const V3 ua = inv_D * Ua, ue = inv_D * Ue;
    const M3 Aa = minus_outer(A, ua, Va), Ba = minus_outer(B, ua, Vb);
    const M3 Ea = minus_outer(E, ue, Va), Ca = minus_outer(C, ue, Vb);
    // I^a c, moved to p_{i-1} (moment += r x force).
    const V3 ff = Ea * cn + Ca * cf;
    child_bn = Aa * cn + Ba * cf + cross(r, ff);
    child_bf = ff;
    // F I^a F^T, F = [1 [r]x; 0 1]: B' = B + [r]x C, A' = A + [r]x E - B' [r]x, E' = E - C [r]x.
    const M3 Bp = Ba + cross_left(r, Ca);
    child_A = Aa + cross_left(r, Ea) - cross_right(Bp, r);
    child_B = Bp;
    cE = Ea - cross_right(Ca, r);
    child_C = Ca;
  }
  return true;
}

void aba_solve_coupled(const Model& model, DynamicsData& d, const Eigen::VectorXd& Q, const Eigen::VectorXd& armature,
                       const Eigen::VectorXd& kappa, Eigen::VectorXd& ddq, Eigen::VectorXd& tau_link) noexcept {
  const int n = d.n;
  force_pass(d, Q);  // as in aba_solve: U hands the force over
  // Pass 3 (base to tip): V reads the acceleration; the joint torque is the link side of joint
  // i's equation, Q_i - armature_i q''_i - kappa_i z_i . (angular acceleration of link i-1).
  V3 an{0, 0, 0}, af = -load3(model.gravity);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const ArticulatedLink& L = d.art[k];
    if (i > 0) {
      af = af + cross(an, load3(L.r)) + load3(L.cf);
      an += load3(L.cn);
    }
    const V3 z = load3(d.z[k]);
    const double qdd = (L.u - dot(load3(L.Va), an) - dot(load3(L.Vb), af)) * L.inv_D;
    tau_link[i] = Q[i] - armature[i] * qdd - kappa[i] * dot(z, an);
    an += qdd * z;
    ddq[i] = qdd;
  }
}

}  // namespace mrm
