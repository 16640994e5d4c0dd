#pragma once
// Private to the multibody sources: the articulated-body algorithm's passes (rotor_coupling
// false), templated on a chain accessor Chain whose scalar Chain::T is double (articulated_body.cpp, the
// scalar path) or one SIMD batch of episodes (batched_aba_impl.hpp). One source for both: the
// expressions and their order are those of the scalar algorithm, so a lane gets its bytes.
//
// Chain provides, for links k = 0..n-1 (Chain::T called T):
//   n(); kind(k) (DynamicsData::axis_kind); inertia_diagonal(k) (inertia_about_origin_diagonal);
//   origin(k), axis(k), com(k): const T* to (x, y, z); mass(k), armature(k): T;
//   J(k, r, c): T, the link's inertia about its joint origin in its own frame; Jm(k): M3T<T>;
//   base_inertia_axis(), gravity(): V3T<T>; q(k), dq(k): T; sin_cos(k, s, c);
//   p(k), z(k): T* (x, y, z); link(k): ArticulatedLinkT<T>&;
//   pivot(L, D, k): stores 1 / D into L.inv_D, false when the scalar path stops (D not positive
//   and finite; a lane path records it per lane and goes on);
//   Q(k): T (aba_solve's joint force); set_out(k, ddq, tau_link).
#include "dynamics_kernels.hpp"

namespace mrm::dynamics_kernels {

// A link's rotational inertia A about p_i moved to p_{i-1} = p_i - r (parallel-axis theorem):
// the COM offset becomes rc + r, so mc' = mc + m r, and
// A' = A + m ([rc']x[rc']x^T - [rc]x[rc]x^T) = A + (|mc'|^2 - |mc|^2)/m 1 - (mc' mc'^T - mc mc^T)/m.
template <class T>
inline S3T<T> rotational_inertia_moved(const S3T<T>& A, const V3T<T>& mc, const T& m, const V3T<T>& r,
                                       V3T<T>& mcp) noexcept {
  mcp = mc + m * r;
  const T im = 1.0 / m, dsq = (dot(mcp, mcp) - dot(mc, mc)) * im;
  return {A.xx + dsq - (mcp.x * mcp.x - mc.x * mc.x) * im, A.yy + dsq - (mcp.y * mcp.y - mc.y * mc.y) * im,
          A.zz + dsq - (mcp.z * mcp.z - mc.z * mc.z) * im, A.xy - (mcp.x * mcp.y - mc.x * mc.y) * im,
          A.xz - (mcp.x * mcp.z - mc.x * mc.z) * im,       A.yz - (mcp.y * mcp.z - mc.y * mc.z) * im};
}

// The tip's I^a c moved to p_{i-1} (moment += r x force), for I^a = I - U X^T / D with the
// tip's own inertia I: I^a c = I c - U (X . c) / D, I c = [A cn + mc x cf; cn x mc + m cf].
// xc_over_D is (X . c) / D (X = U, or V in the coupled variant).
template <class T>
inline void tip_bias_moved(const S3T<T>& A, const V3T<T>& mc, const T& m, const V3T<T>& cn, const V3T<T>& cf,
                           const V3T<T>& r, const V3T<T>& Ua, const V3T<T>& Ub, const T& xc_over_D, V3T<T>& moment,
                           V3T<T>& force) noexcept {
  force = cross(cn, mc) + m * cf - xc_over_D * Ub;
  moment = A * cn + cross(mc, cf) - xc_over_D * Ua + cross(r, force);
}

// Pass 2 of both solves, force part (tip to base): p^A_i = bias_i + (child's p^A + U u / D,
// moved to p_i), and u_i = Q_i - S^T p^A_i into each link.
template <class Chain>
[[gnu::always_inline]] inline void force_pass(Chain& c) noexcept {
  using T = typename Chain::T;
  V3T<T> carry_n{0.0, 0.0, 0.0}, carry_f{0.0, 0.0, 0.0};
  for (int i = c.n() - 1; i >= 0; --i) {
    ArticulatedLinkT<T>& L = c.link(i);
    const V3T<T> pn = load3(L.bn) + carry_n, pf = load3(L.bf) + carry_f;
    L.u = c.Q(i) - dot(load3(static_cast<const T*>(c.z(i))), pn);
    if (i == 0) break;
    const T ud = L.u * L.inv_D;
    const V3T<T> an = pn + ud * load3(L.Ua), af = pf + ud * load3(L.Ub);
    carry_n = an + cross(load3(L.r), af);
    carry_f = af;
  }
}

// Pass 1 of both variants (base to tip): kinematics; velocity of each link, its velocity-product
// acceleration, its bias force v x* I v and its rotational inertia, all about p_i.
template <class Chain>
[[gnu::always_inline]] inline void velocity_pass(Chain& c) noexcept {
  using T = typename Chain::T;
  using V = V3T<T>;
  const int n = c.n();
  M3T<T> Rp{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  V pp{0.0, 0.0, 0.0};
  V w{0.0, 0.0, 0.0};  // angular velocity of link i-1, then of link i
  V v{0.0, 0.0, 0.0};  // velocity of the material point of link i-1 at p_{i-1}, then at p_i
  for (int i = 0; i < n; ++i) {
    ArticulatedLinkT<T>& L = c.link(i);
    M3T<T> R;
    V p, z;
    T sn, cs;
    c.sin_cos(i, sn, cs);
    joint_frame(c.origin(i), c.axis(i), c.kind(i), sn, cs, Rp, pp, R, p, z);
    store3(c.p(i), p);
    store3(c.z(i), z);
    const V rc = R * load3(c.com(i));
    const T m = c.mass(i);
    const V mc = m * rc;
    store3(L.mc, mc);
    const V r = p - pp;
    store3(L.r, r);
    const V s = c.dq(i) * z;
    if (i == 0) {
      // The base is at rest: no velocity product, v stays zero. Link 0 turns about its own,
      // fixed axis z = a: A z = R J R^T a = R (J a), and A w = dq_0 A z, so link 0 needs only
      // U's own part A z (kept in L.Ua for pass 2), not A.
      store3(L.cn, V{0.0, 0.0, 0.0});
      store3(L.cf, V{0.0, 0.0, 0.0});
      w = s;
      const V Az = R * c.base_inertia_axis();
      store3(L.Ua, Az);
      store3(L.bn, cross(w, c.dq(i) * Az));
      store3(L.bf, cross(w, cross(w, mc)));
    } else {
      const S3T<T> A = c.inertia_diagonal(i) ? rotate_diagonal_inertia(R, c.J(i, 0, 0), c.J(i, 1, 1), c.J(i, 2, 2))
                                             : rotate_inertia(R, c.Jm(i));  // about p_i
      store_sym3(L.A, A);
      v += cross(w, r);  // p_i lies on joint i's axis: the same for link i-1 and link i
      store3(L.cn, cross(w, s));
      store3(L.cf, cross(v, s));
      w += s;
      const V hf = m * v + cross(w, mc);  // linear momentum
      const V hn = A * w + cross(mc, v);  // angular momentum about p_i
      store3(L.bn, cross(w, hn) + cross(v, hf));
      store3(L.bf, cross(w, hf));
    }
    Rp = R;
    pp = p;
  }
}

// aba_factor (dynamics.hpp): pass 1, then the articulated inertias (tip to base).
template <class Chain>
[[gnu::always_inline]] inline bool aba_factor_kernel(Chain& c) noexcept {
  using T = typename Chain::T;
  using V = V3T<T>;
  using S = S3T<T>;
  using M = M3T<T>;
  const int n = c.n();
  velocity_pass(c);
  // Pass 2 (tip to base): articulated inertias I^A = [A B; B^T C] (the link's own plus what its
  // child hands over); each link hands I^a = I^A - U U^T / D and I^a c, moved from p_i to
  // p_{i-1}, to its parent. Link 0 needs only U_0 = I^A_0 S_0, so link 1 hands over just
  // (F I^a F^T) S_0 instead of the whole matrix.
  S child_A{0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, child_C{0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  M child_B{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  V child_bn{0.0, 0.0, 0.0}, child_bf{0.0, 0.0, 0.0};  // the child's I^a c about p_i
  V child_Ua{0.0, 0.0, 0.0}, child_Ub{0.0, 0.0, 0.0};  // for link 0: the child's (F I^a F^T) S_0
  for (int i = n - 1; i >= 0; --i) {
    ArticulatedLinkT<T>& L = c.link(i);
    const T m = c.mass(i);
    const V z = load3(static_cast<const T*>(c.z(i))), mc = load3(L.mc);
    const V bn = load3(L.bn) + child_bn, bf = load3(L.bf) + child_bf;
    store3(L.bn, bn);
    store3(L.bf, bf);
    if (i == 0) {
      // The link's own U (A z from pass 1; B = m [rc]x, so B^T z = z x mc) plus the child's.
      const V Ua = load3(L.Ua) + child_Ua, Ub = cross(z, mc) + child_Ub;
      store3(L.Ua, Ua);
      store3(L.Ub, Ub);
      const T D = dot(z, Ua) + c.armature(i);
      if (!c.pivot(L, D, i)) return false;
      break;
    }
    if (i == n - 1 && i >= 2) {
      // The tip: I^A is the link's own inertia, so F I^a F^T = (the link's inertia about
      // p_{i-1}: parallel axis) - (F U)(F U)^T / D, cheaper than moving a general I^a.
      const S A = load_sym3(L.A);
      const V Ua = A * z, Ub = cross(z, mc);
      store3(L.Ua, Ua);
      store3(L.Ub, Ub);
      const T D = dot(z, Ua) + c.armature(i);
      if (!c.pivot(L, D, i)) return false;
      const T inv_D = L.inv_D;
      const V cn = load3(L.cn), cf = load3(L.cf), r = load3(L.r);
      tip_bias_moved(A, mc, m, cn, cf, r, Ua, Ub, (dot(Ua, cn) + dot(Ub, cf)) * inv_D, child_bn, child_bf);
      // The link's inertia about p_{i-1}.
      V mcp;
      const S Ap = rotational_inertia_moved(A, mc, m, r, mcp);
      const V Uap = Ua + cross(r, Ub);  // F U
      const V ua = inv_D * Uap, ub = inv_D * Ub;
      child_A = S{Ap.xx - ua.x * Uap.x, Ap.yy - ua.y * Uap.y, Ap.zz - ua.z * Uap.z,
                  Ap.xy - ua.x * Uap.y, Ap.xz - ua.x * Uap.z, Ap.yz - ua.y * Uap.z};
      child_B =
          M{V{0.0, mcp.z, -mcp.y} - Ub.x * ua, V{-mcp.z, 0.0, mcp.x} - Ub.y * ua, V{mcp.y, -mcp.x, 0.0} - Ub.z * ua};
      child_C = S{m - ub.x * Ub.x, m - ub.y * Ub.y, m - ub.z * Ub.z, -ub.x * Ub.y, -ub.x * Ub.z, -ub.y * Ub.z};
      continue;
    }
    const S A = load_sym3(L.A) + child_A;
    const M B{child_B.c0 + V{0.0, mc.z, -mc.y}, child_B.c1 + V{-mc.z, 0.0, mc.x},
              child_B.c2 + V{mc.y, -mc.x, 0.0}};  // + m [rc]x
    const S Cm{child_C.xx + m, child_C.yy + m, child_C.zz + m, child_C.xy, child_C.xz, child_C.yz};
    const V Ua = A * z, Ub = tmul(B, z);
    store3(L.Ua, Ua);
    store3(L.Ub, Ub);
    const T D = dot(z, Ua) + c.armature(i);
    if (!c.pivot(L, D, i)) return false;
    const T inv_D = L.inv_D;
    const V ua = inv_D * Ua, ub = inv_D * Ub;
    const S Aa{A.xx - ua.x * Ua.x, A.yy - ua.y * Ua.y, A.zz - ua.z * Ua.z,
               A.xy - ua.x * Ua.y, A.xz - ua.x * Ua.z, A.yz - ua.y * Ua.z};
    const M Ba{B.c0 - Ub.x * ua, B.c1 - Ub.y * ua, B.c2 - Ub.z * ua};
    const S Ca{Cm.xx - ub.x * Ub.x, Cm.yy - ub.y * Ub.y, Cm.zz - ub.z * Ub.z,
               Cm.xy - ub.x * Ub.y, Cm.xz - ub.x * Ub.z, Cm.yz - ub.y * Ub.z};
    // I^a c, moved to p_{i-1} (moment += r x force).
    const V cn = load3(L.cn), cf = load3(L.cf), r = load3(L.r);
    const V fn = Aa * cn + Ba * cf;
    const V ff = tmul(Ba, cn) + Ca * cf;
    child_bn = fn + cross(r, ff);
    child_bf = ff;
    if (i == 1) {
      // (F I^a F^T) S_0 = F (I^a [z0; z0 x r]), F [n; f] = [n + r x f; f].
      const V z0 = load3(static_cast<const T*>(c.z(0)));
      const V t = cross(z0, r);
      const V yn = Aa * z0 + Ba * t, yf = tmul(Ba, z0) + Ca * t;
      child_Ua = yn + cross(r, yf);
      child_Ub = yf;
      continue;
    }
    // I^a moved to p_{i-1}: F I F^T with F = [1 [r]x; 0 1]:
    //   B' = B + [r]x C,  A' = A + [r]x B^T - B' [r]x,  C' = C.
    const V C0{Ca.xx, Ca.xy, Ca.xz}, C1{Ca.xy, Ca.yy, Ca.yz}, C2{Ca.xz, Ca.yz, Ca.zz};
    const M Bp{Ba.c0 + cross(r, C0), Ba.c1 + cross(r, C1), Ba.c2 + cross(r, C2)};
    // X = [r]x B^T: column j is r x (row j of B).
    const V X0 = cross(r, V{Ba.c0.x, Ba.c1.x, Ba.c2.x});
    const V X1 = cross(r, V{Ba.c0.y, Ba.c1.y, Ba.c2.y});
    const V X2 = cross(r, V{Ba.c0.z, Ba.c1.z, Ba.c2.z});
    // Y = B' [r]x: row j is (row j of B') x r.
    const V Y0 = cross(V{Bp.c0.x, Bp.c1.x, Bp.c2.x}, r);
    const V Y1 = cross(V{Bp.c0.y, Bp.c1.y, Bp.c2.y}, r);
    const V Y2 = cross(V{Bp.c0.z, Bp.c1.z, Bp.c2.z}, r);
    child_A = S{Aa.xx + X0.x - Y0.x, Aa.yy + X1.y - Y1.y, Aa.zz + X2.z - Y2.z,
                Aa.xy + X1.x - Y0.y, Aa.xz + X2.x - Y0.z, Aa.yz + X2.y - Y1.z};
    child_B = Bp;
    child_C = Ca;
  }
  return true;
}

// aba_solve (dynamics.hpp): the force pass, then the accelerations (base to tip).
template <class Chain>
[[gnu::always_inline]] inline void aba_solve_kernel(Chain& c) noexcept {
  using T = typename Chain::T;
  using V = V3T<T>;
  const int n = c.n();
  force_pass(c);
  // Pass 3 (base to tip): accelerations; gravity as an upward acceleration of the base (link
  // 0 has no velocity product and a base at rest).
  V an{0.0, 0.0, 0.0}, af = -c.gravity();
  for (int i = 0; i < n; ++i) {
    const ArticulatedLinkT<T>& L = c.link(i);
    if (i > 0) {
      af = af + cross(an, load3(L.r)) + load3(L.cf);  // moved from p_{i-1} to p_i, plus the velocity product
      an += load3(L.cn);
    }
    const T qdd = (L.u - dot(load3(L.Ua), an) - dot(load3(L.Ub), af)) * L.inv_D;
    an += qdd * load3(static_cast<const T*>(c.z(i)));
    c.set_out(i, qdd, c.Q(i) - c.armature(i) * qdd);
  }
}

// aba_factor_coupled (dynamics.hpp); Chain also provides kappa(k).
template <class Chain>
[[gnu::always_inline]] inline bool aba_factor_coupled_kernel(Chain& c) noexcept {
  using T = typename Chain::T;
  using V = V3T<T>;
  using S = S3T<T>;
  using M = M3T<T>;
  const int n = c.n();
  velocity_pass(c);
  const M zero3{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  M child_A = zero3, child_B = zero3, cE = zero3, child_C = zero3;  // the child's F I^a F^T, about p_i
  V child_bn{0, 0, 0}, child_bf{0, 0, 0};                           // the child's I^a c about p_i
  V cWa{0, 0, 0}, cWb{0, 0, 0};                                     // for link 0: the child's (F I^a F^T)^T S_0
  for (int i = n - 1; i >= 0; --i) {
    ArticulatedLinkT<T>& L = c.link(i);
    const T m = c.mass(i);
    const V z = load3(static_cast<const T*>(c.z(i))), mc = load3(L.mc);
    const V bn = load3(L.bn) + child_bn, bf = load3(L.bf) + child_bf;
    store3(L.bn, bn);
    store3(L.bf, bf);
    if (i == 0) {
      // The base does not move, so q''_0 reads only the linear part of V_0 (gravity); D_0 =
      // z . (I^A_0 S_0)_angular = z . (I^A_0^T S_0)_angular. Link 0's own inertia is symmetric:
      // its A z (pass 1) and B^T z = z x mc.
      const V Wa = load3(L.Ua) + cWa, Wb = cross(z, mc) + cWb;
      store3(L.Va, Wa);
      store3(L.Vb, Wb);
      const T D = dot(z, Wa) + c.armature(i);
      if (!c.pivot(L, D, i)) return false;
      break;
    }
    const V cn = load3(L.cn), cf = load3(L.cf), r = load3(L.r);
    if (i == n - 1 && i >= 2) {
      // The tip: I^A is the link's own (symmetric) inertia I, so U = [A z; z x mc], V = U +
      // kappa [z; 0], and F I^a F^T = (I about p_{i-1}) - (F U)(F V)^T / D, F V = F U + kappa [z; 0].
      const S As = load_sym3(L.A);
      const V Ua = As * z, Ub = cross(z, mc), Va = Ua + c.kappa(i) * z;
      store3(L.Ua, Ua);
      store3(L.Ub, Ub);
      store3(L.Va, Va);
      store3(L.Vb, Ub);
      const T D = dot(z, Ua) + c.armature(i);
      if (!c.pivot(L, D, i)) return false;
      const T inv_D = L.inv_D;
      tip_bias_moved(As, mc, m, cn, cf, r, Ua, Ub, (dot(Va, cn) + dot(Ub, cf)) * inv_D, child_bn, child_bf);
      // I about p_{i-1}.
      V mcp;
      const S Ap = rotational_inertia_moved(As, mc, m, r, mcp);
      const V Uap = Ua + cross(r, Ub), Vap = Uap + c.kappa(i) * z;
      const V ua = inv_D * Uap, ub = inv_D * Ub;
      const M Bp = skew(mcp);
      child_A = minus_outer(full(Ap), ua, Vap);
      child_B = minus_outer(Bp, ua, Ub);
      cE = minus_outer(skew(-mcp), ub, Vap);  // [mcp]x^T
      child_C = minus_outer(M{{m, 0, 0}, {0, m, 0}, {0, 0, m}}, ub, Ub);
      continue;
    }
    const M Bo = skew(mc);  // the link's own B = m [rc]x; its own E = B^T = -B
    const M A = full(load_sym3(L.A)) + child_A, B = child_B + Bo, E = cE - Bo;
    const M C{child_C.c0 + V{m, 0, 0}, child_C.c1 + V{0, m, 0}, child_C.c2 + V{0, 0, m}};
    const V Ua = A * z, Ue = E * z;                             // U = I^A S
    const V Va = tmul(A, z) + c.kappa(i) * z, Vb = tmul(B, z);  // V = I^A^T S + kappa S
    store3(L.Ua, Ua);
    store3(L.Ub, Ue);
    store3(L.Va, Va);
    store3(L.Vb, Vb);
    const T D = dot(z, Ua) + c.armature(i);
    if (!c.pivot(L, D, i)) return false;
    const T inv_D = L.inv_D;
    if (i == 1) {
      // Link 0 needs only I^a c and (F I^a F^T)^T S_0 = F (I^a^T w), w = F^T S_0 = [z0; z0 x r],
      // both without forming I^a: I^a c = I^A c - U (V . c) / D, I^a^T w = I^A^T w - V (U . w) / D.
      const T vc = (dot(Va, cn) + dot(Vb, cf)) * inv_D;
      const V ff = E * cn + C * cf - vc * Ue;
      child_bn = A * cn + B * cf - vc * Ua + cross(r, ff);
      child_bf = ff;
      const V z0 = load3(static_cast<const T*>(c.z(0)));
      const V t = cross(z0, r);
      const T uw = (dot(Ua, z0) + dot(Ue, t)) * inv_D;
      const V yn = tmul(A, z0) + tmul(E, t) - uw * Va, yf = tmul(B, z0) + tmul(C, t) - uw * Vb;
      cWa = yn + cross(r, yf);
      cWb = yf;
      continue;
    }
    const V ua = inv_D * Ua, ue = inv_D * Ue;
    const M Aa = minus_outer(A, ua, Va), Ba = minus_outer(B, ua, Vb);
    const M Ea = minus_outer(E, ue, Va), Ca = minus_outer(C, ue, Vb);
    // I^a c, moved to p_{i-1} (moment += r x force).
    const V ff = Ea * cn + Ca * cf;
    child_bn = Aa * cn + Ba * cf + cross(r, ff);
    child_bf = ff;
    // F I^a F^T, F = [1 [r]x; 0 1]: B' = B + [r]x C, A' = A + [r]x E - B' [r]x, E' = E - C [r]x.
    const M Bp = Ba + cross_left(r, Ca);
    child_A = Aa + cross_left(r, Ea) - cross_right(Bp, r);
    child_B = Bp;
    cE = Ea - cross_right(Ca, r);
    child_C = Ca;
  }
  return true;
}

// aba_solve_coupled (dynamics.hpp).
template <class Chain>
[[gnu::always_inline]] inline void aba_solve_coupled_kernel(Chain& c) noexcept {
  using T = typename Chain::T;
  using V = V3T<T>;
  const int n = c.n();
  force_pass(c);  // as in aba_solve: U hands the force over
  // Pass 3 (base to tip): V reads the acceleration; the joint torque is the link side of joint
  // i's equation, Q_i - armature_i q''_i - kappa_i z_i . (angular acceleration of link i-1).
  V an{0, 0, 0}, af = -c.gravity();
  for (int i = 0; i < n; ++i) {
    const ArticulatedLinkT<T>& L = c.link(i);
    if (i > 0) {
      af = af + cross(an, load3(L.r)) + load3(L.cf);
      an += load3(L.cn);
    }
    const V z = load3(static_cast<const T*>(c.z(i)));
    const T qdd = (L.u - dot(load3(L.Va), an) - dot(load3(L.Vb), af)) * L.inv_D;
    const T tl = c.Q(i) - c.armature(i) * qdd - c.kappa(i) * dot(z, an);
    an += qdd * z;
    c.set_out(i, qdd, tl);
  }
}

}  // namespace mrm::dynamics_kernels
