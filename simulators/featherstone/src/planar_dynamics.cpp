// The planar pipeline on flat arrays (planar_dynamics.hpp).
//
// Reference: Featherstone, Rigid Body Dynamics Algorithms (RBDA), 2008, §2.16 (planar vectors),
// §4.4 (jcalc) and Table 7.1 (ABA); the planar algebra and its exactness are those of
// planar_aba.cpp. Everything is in F (world axes, origin o at body 0's origin), so kinematics
// need no coordinate changes:
//   pose      R_i = R_λ Rz(φ_i) R_J(q_i),  p_i = p_λ + R_λ r_i + R_λ Rz(φ_i) t_J(q_i)
//   subspace  revolute about ±z: S = ±[1; r_y; -r_x] (r = p_i - o); prismatic along the joint
//             frame's d: [0; d]; Planar: [0; e_x], [0; e_y] of the joint frame, then [1; r_y; -r_x]
//   velocity  v_i = v_λ + S q̇
//   product   c_i = Ṡ q̇: a column fixed in body i turns at v_i × (rotation), one fixed in the joint
//             frame at v_λ × (the Planar joint's translations); m1 × m2 = [0; ω1 ẑ×v2 - ω2 ẑ×v1]
// Why flat: the Eigen path spends most of its instructions packing and unpacking 3-vectors and
// reading each body's constants from several of Model's vectors; here a body's constants are one
// record, its state another, and every product is written on scalars.
#include "stuntman/featherstone/planar_dynamics.hpp"

#include "stuntman/featherstone/planar_aba.hpp"
#include "stuntman/featherstone/sincos.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stuntman::fs {

PlanarDynamics::PlanarDynamics(const Model& model) {
  if (!model.planar || !isPlanar(model) || model.gravity.z() != 0.0) {
    throw std::invalid_argument("featherstone: PlanarDynamics needs a planar model under in-plane gravity");
  }
  links_.resize(static_cast<size_t>(model.nBodies));
  nodes_.resize(static_cast<size_t>(model.nBodies));
  for (int i = 0; i < model.nBodies; ++i) {
    const Joint& j = model.joints[i];
    Link& L = links_[static_cast<size_t>(i)];
    switch (j.type) {
      case JointType::Revolute:
        L.kind = Kind::Revolute;
        L.ay = j.axes[0].z();
        break;
      case JointType::Prismatic:
        L.kind = Kind::Prismatic;
        L.ax = j.axes[0].x();
        L.ay = j.axes[0].y();
        break;
      case JointType::Planar: L.kind = Kind::Planar; break;
      default: L.kind = Kind::Fixed; break;
    }
    L.parent = model.parent[i];
    L.iq = j.idxQ;
    L.iv = j.idxV;
    // E = Rz(φ)^T
    L.tc = model.X_tree[i].E(0, 0);
    L.ts = model.X_tree[i].E(0, 1);
    L.tx = model.X_tree[i].r.x();
    L.ty = model.X_tree[i].r.y();
    L.tz = model.X_tree[i].r.z();
    L.m = model.I[i].m;
    L.comX = model.com[i].x();
    L.comY = model.com[i].y();
    L.izz = model.inertiaAtCom[i](2, 2);
    for (int k = 0; k < j.nv; ++k) L.armature[k] = model.armature[j.idxV + k];
  }
  gx_ = model.gravity.x();
  gy_ = model.gravity.y();
  // The bodies are kept by depth in the tree (then by index): parents still come before their
  // children, and bodies at one depth, independent of each other, come together, so that the
  // recursions' chains through the parents (the division in pass 2 above all) overlap instead of
  // queueing one limb after the other; the passes then run straight through the arrays.
  std::vector<int> depth(static_cast<size_t>(model.nBodies), 0);
  for (int i = 0; i < model.nBodies; ++i)
    if (model.parent[i] >= 0) depth[static_cast<size_t>(i)] = depth[static_cast<size_t>(model.parent[i])] + 1;
  std::vector<int> order(static_cast<size_t>(model.nBodies));
  for (int i = 0; i < model.nBodies; ++i) order[static_cast<size_t>(i)] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&depth](int a, int b) { return depth[static_cast<size_t>(a)] < depth[static_cast<size_t>(b)]; });
  slot_.assign(static_cast<size_t>(model.nBodies), 0);
  std::vector<Link> sorted(links_.size());
  for (int o = 0; o < model.nBodies; ++o) {
    const int i = order[static_cast<size_t>(o)];
    slot_[static_cast<size_t>(i)] = o;
    sorted[static_cast<size_t>(o)] = links_[static_cast<size_t>(i)];
    sorted[static_cast<size_t>(o)].body = i;
  }
  for (Link& L : sorted)
    if (L.parent >= 0) L.parent = slot_[static_cast<size_t>(L.parent)];
  links_ = std::move(sorted);
  for (int o = 0; o < model.nBodies; ++o)
    if (o == 0 || depth[static_cast<size_t>(order[static_cast<size_t>(o)])] !=
                      depth[static_cast<size_t>(order[static_cast<size_t>(o - 1)])])
      levels_.push_back(o);
  levels_.push_back(model.nBodies);
  for (int k = 0; k < model.nBodies; ++k) {
    Link& L = links_[static_cast<size_t>(k)];
    if (L.kind == Kind::Revolute) L.iAngle = L.iq;
    else if (L.kind == Kind::Planar) L.iAngle = L.iq + 2;
    else continue;
    rotating_.push_back(k);
  }
  // Room for an even count (sinCos2 takes pairs; a spare lane computes sin 0).
  angles_.assign(rotating_.size() + 1, 0.0);
  sines_.assign(rotating_.size() + 1, 0.0);
  cosines_.assign(rotating_.size() + 1, 1.0);
}

void PlanarDynamics::kinematics(const double* q, const double* v) {
  const size_t nb = links_.size();
  // The joints' rotations first, in a loop of their own, two at a time: the angles are
  // independent of each other, so their (long) series overlap here instead of stalling the
  // recursion below.
  const size_t nr = rotating_.size();
  for (size_t r = 0; r < nr; ++r) angles_[r] = q[links_[static_cast<size_t>(rotating_[r])].iAngle];
  for (size_t r = 0; r < nr; r += 2) sinCos2(&angles_[r], &sines_[r], &cosines_[r]);
  for (size_t r = 0; r < nr; ++r) {
    const Link& L = links_[static_cast<size_t>(rotating_[r])];
    Node& n = nodes_[static_cast<size_t>(rotating_[r])];
    n.sq = L.kind == Kind::Revolute ? L.ay * sines_[r] : sines_[r];
    n.cq = cosines_[r];
  }
  for (size_t i = 0; i < nb; ++i) {
    const Link& L = links_[i];
    Node& n = nodes_[i];
    double pc = 1.0, ps = 0.0, px = 0.0, py = 0.0, pz = 0.0, pw = 0.0, pvx = 0.0, pvy = 0.0;
    if (L.parent >= 0) {
      const Node& P = nodes_[static_cast<size_t>(L.parent)];
      pc = P.c;
      ps = P.s;
      px = P.x;
      py = P.y;
      pz = P.z;
      pw = P.w;
      pvx = P.vx;
      pvy = P.vy;
    }
    // The joint frame: rotation R_λ Rz(φ), origin p_λ + R_λ r.
    const double jc = pc * L.tc - ps * L.ts, js = ps * L.tc + pc * L.ts;
    double x = px + (pc * L.tx - ps * L.ty), y = py + (ps * L.tx + pc * L.ty);
    double c = jc, s = js;
    const double* qi = q + L.iq;
    const double* qd = v + L.iv;
    // The joint's displacement in the joint frame, then o once body 0 is placed.
    const double sq = n.sq, cq = n.cq;
    if (L.kind == Kind::Prismatic) {
      const double tx = L.ax * qi[0], ty = L.ay * qi[0];
      x += jc * tx - js * ty;
      y += js * tx + jc * ty;
    } else if (L.kind == Kind::Planar) {
      x += jc * qi[0] - js * qi[1];
      y += js * qi[0] + jc * qi[1];
    }
    if (L.kind == Kind::Revolute || L.kind == Kind::Planar) {
      c = jc * cq - js * sq;
      s = js * cq + jc * sq;
    }
    if (i == 0) {
      ox_ = x;
      oy_ = y;
    }
    const double rx = x - ox_, ry = y - oy_;
    n.c = c;
    n.s = s;
    n.x = x;
    n.y = y;
    n.z = pz + L.tz;

    double w = pw, vx = pvx, vy = pvy, cx = 0.0, cy = 0.0;
    switch (L.kind) {
      case Kind::Revolute: {
        const double a = L.ay;
        n.S[0] = a;
        n.S[1] = a * ry;
        n.S[2] = -a * rx;
        const double jw = n.S[0] * qd[0], jx = n.S[1] * qd[0], jy = n.S[2] * qd[0];
        w += jw;
        vx += jx;
        vy += jy;
        cx = -w * jy + jw * vy;
        cy = w * jx - jw * vx;
        break;
      }
      case Kind::Prismatic: {
        const double dx = jc * L.ax - js * L.ay, dy = js * L.ax + jc * L.ay;
        n.S[0] = 0.0;
        n.S[1] = dx;
        n.S[2] = dy;
        const double jx = dx * qd[0], jy = dy * qd[0];
        vx += jx;
        vy += jy;
        cx = -w * jy;
        cy = w * jx;
        break;
      }
      case Kind::Planar: {
        const double S[9] = {0.0, jc, js, 0.0, -js, jc, 1.0, ry, -rx};
        for (int k = 0; k < 9; ++k) n.S[k] = S[k];
        const double lx = jc * qd[0] - js * qd[1], ly = js * qd[0] + jc * qd[1];
        const double jw = qd[2], jx = ry * qd[2], jy = -rx * qd[2];
        // v_λ × (translation) + v_i × (rotation)
        cx = -pw * ly;
        cy = pw * lx;
        w += jw;
        vx += lx + jx;
        vy += ly + jy;
        cx += -w * jy + jw * vy;
        cy += w * jx - jw * vx;
        break;
      }
      case Kind::Fixed: break;
    }
    n.w = w;
    n.vx = vx;
    n.vy = vy;
    n.cx = cx;
    n.cy = cy;

  }
}

// Pass 2 for a 1-DOF joint, in two halves (accelerations runs the first for a whole depth level,
// then the second: the divisions of a level are then in flight together). The joint's own terms:
// U = A S, D = S^T U + armature, u = τ - S^T p.
[[gnu::always_inline]] inline void PlanarDynamics::jointTerms(int i, const double* tau) {
  const Link& L = links_[static_cast<size_t>(i)];
  Node& n = nodes_[static_cast<size_t>(i)];
  const double* A = n.A;
  const double* S = n.S;
  const double U0 = A[0] * S[0] + A[1] * S[1] + A[2] * S[2];
  const double U1 = A[1] * S[0] + A[3] * S[1] + A[4] * S[2];
  const double U2 = A[2] * S[0] + A[4] * S[1] + A[5] * S[2];
  n.Dinv[0] = 1.0 / (S[0] * U0 + S[1] * U1 + S[2] * U2 + L.armature[0]);
  n.u[0] = tau[L.iv] - (S[0] * n.p[0] + S[1] * n.p[1] + S[2] * n.p[2]);
  n.U[0] = U0;
  n.U[1] = U1;
  n.U[2] = U2;
}

// The parent takes A - U U^T / D and p + A c + U (u - U^T c) / D.
[[gnu::always_inline]] inline void PlanarDynamics::toParent(int i) {
  const Link& L = links_[static_cast<size_t>(i)];
  if (L.parent < 0) return;
  const Node& n = nodes_[static_cast<size_t>(i)];
  Node& P = nodes_[static_cast<size_t>(L.parent)];
  // Everything read before anything is written: P and n are both Nodes, so after each store to
  // P the compiler would reload n's entries.
  const double a0 = n.A[0], a1 = n.A[1], a2 = n.A[2], a3 = n.A[3], a4 = n.A[4], a5 = n.A[5];
  const double p0 = n.p[0], p1 = n.p[1], p2 = n.p[2], cx = n.cx, cy = n.cy;
  const double U0 = n.U[0], U1 = n.U[1], U2 = n.U[2], Dinv = n.Dinv[0];
  const double k0 = U0 * Dinv, k1 = U1 * Dinv, k2 = U2 * Dinv;
  const double e = n.u[0] - (U1 * cx + U2 * cy);  // c = [0; c_x; c_y]
  P.p[0] += p0 + (a1 * cx + a2 * cy) + k0 * e;
  P.p[1] += p1 + (a3 * cx + a4 * cy) + k1 * e;
  P.p[2] += p2 + (a4 * cx + a5 * cy) + k2 * e;
  P.A[0] += a0 - k0 * U0;
  P.A[1] += a1 - k0 * U1;
  P.A[2] += a2 - k0 * U2;
  P.A[3] += a3 - k1 * U1;
  P.A[4] += a4 - k1 * U2;
  P.A[5] += a5 - k2 * U2;
}

// Pass 2 for the 3-DOF Planar joint (a character's root: once per evaluation), on loops.
void PlanarDynamics::backwardPlanar(int i, const double* tau) {
  const Link& L = links_[static_cast<size_t>(i)];
  Node& n = nodes_[static_cast<size_t>(i)];
  const double* a = n.A;
  const double A[3][3] = {{a[0], a[1], a[2]}, {a[1], a[3], a[4]}, {a[2], a[4], a[5]}};
  // S = [s0 s1 s2] = [0 0 1; jc -js r_y; js jc -r_x] (kinematics): U = A S and D = S^T U on its
  // nonzero entries, D's upper triangle (D is symmetric).
  const double jc = n.S[1], js = n.S[2], ry = n.S[7], mrx = n.S[8];
  double* U = n.U;
  U[0] = a[1] * jc + a[2] * js;
  U[1] = a[3] * jc + a[4] * js;
  U[2] = a[4] * jc + a[5] * js;
  U[3] = a[2] * jc - a[1] * js;
  U[4] = a[4] * jc - a[3] * js;
  U[5] = a[5] * jc - a[4] * js;
  U[6] = a[0] + a[1] * ry + a[2] * mrx;
  U[7] = a[1] + a[3] * ry + a[4] * mrx;
  U[8] = a[2] + a[4] * ry + a[5] * mrx;
  const double d00 = jc * U[1] + js * U[2] + L.armature[0], d01 = jc * U[4] + js * U[5], d02 = jc * U[7] + js * U[8];
  const double d11 = jc * U[5] - js * U[4] + L.armature[1], d12 = jc * U[8] - js * U[7];
  const double d22 = U[6] + ry * U[7] + mrx * U[8] + L.armature[2];
  n.u[0] = tau[L.iv] - (jc * n.p[1] + js * n.p[2]);
  n.u[1] = tau[L.iv + 1] - (jc * n.p[2] - js * n.p[1]);
  n.u[2] = tau[L.iv + 2] - (n.p[0] + ry * n.p[1] + mrx * n.p[2]);
  // D⁻¹ by cofactors (D is symmetric positive definite, and so is its inverse).
  const double c00 = d11 * d22 - d12 * d12, c01 = d12 * d02 - d01 * d22, c02 = d01 * d12 - d11 * d02;
  const double inv = 1.0 / (d00 * c00 + d01 * c01 + d02 * c02);
  double* Di = n.Dinv;  // column-major
  Di[0] = c00 * inv;
  Di[1] = Di[3] = c01 * inv;
  Di[2] = Di[6] = c02 * inv;
  Di[4] = (d00 * d22 - d02 * d02) * inv;
  Di[5] = Di[7] = (d01 * d02 - d00 * d12) * inv;
  Di[8] = (d00 * d11 - d01 * d01) * inv;
  if (L.parent < 0) return;
  // K = U D⁻¹ (3×3, columns); the parent takes A - K U^T and p + A c + K (u - U^T c).
  double K[9];
  for (int l = 0; l < 3; ++l)
    for (int r = 0; r < 3; ++r) K[3 * l + r] = n.U[r] * Di[3 * l] + n.U[3 + r] * Di[3 * l + 1] + n.U[6 + r] * Di[3 * l + 2];
  double e[3];
  for (int k = 0; k < 3; ++k) e[k] = n.u[k] - (n.U[3 * k + 1] * n.cx + n.U[3 * k + 2] * n.cy);
  Node& P = nodes_[static_cast<size_t>(L.parent)];
  for (int r = 0; r < 3; ++r) P.p[r] += n.p[r] + (A[r][1] * n.cx + A[r][2] * n.cy) + (K[r] * e[0] + K[3 + r] * e[1] + K[6 + r] * e[2]);
  const int idx[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
  for (int k = 0; k < 6; ++k) {
    const int r = idx[k][0], col = idx[k][1];
    P.A[k] += a[k] - (K[r] * n.U[col] + K[3 + r] * n.U[3 + col] + K[6 + r] * n.U[6 + col]);
  }
}

void PlanarDynamics::accelerations(const double* tau, const double* forces, std::ptrdiff_t stride, double* qdd) {
  const int nb = bodyCount();
  // Pass 1's rest, each body on its own (so they overlap): A_i = I_i, the rigid inertia in F
  // (centre of mass R com + r, Ī_zz by the parallel axis theorem), and p_i = v_i ×* I_i v_i - f_i
  // (the world moment moved to o). m ×* f = [v_x f_y - v_y f_x; -ω f_y; ω f_x] needs only the
  // force part of I v, [m v_x - h_y ω; m v_y + h_x ω].
  for (int i = 0; i < nb; ++i) {
    const Link& L = links_[static_cast<size_t>(i)];
    Node& n = nodes_[static_cast<size_t>(i)];
    const double m = L.m;
    const double gx = n.c * L.comX - n.s * L.comY + (n.x - ox_), gy = n.s * L.comX + n.c * L.comY + (n.y - oy_);
    const double hx = m * gx, hy = m * gy;
    n.A[0] = L.izz + m * (gx * gx + gy * gy);
    n.A[1] = -hy;
    n.A[2] = hx;
    n.A[3] = m;
    n.A[4] = 0.0;
    n.A[5] = m;
    const double f1 = m * n.vx - hy * n.w, f2 = m * n.vy + hx * n.w;
    n.p[0] = n.vx * f2 - n.vy * f1;
    n.p[1] = -n.w * f2;
    n.p[2] = n.w * f1;
    if (forces) {
      const double* f = forces + L.body * stride;
      n.p[0] -= f[2] - (ox_ * f[4] - oy_ * f[3]);
      n.p[1] -= f[3];
      n.p[2] -= f[4];
    }
  }
  // Pass 2, leaves to root, a depth level at a time: every joint's own terms, then what the
  // parents take (same order, so the same sums).
  for (size_t l = levels_.size() - 1; l-- > 0;) {
    const int first = levels_[l], last = levels_[l + 1];
    for (int i = last - 1; i >= first; --i) {
      const Kind kind = links_[static_cast<size_t>(i)].kind;
      if (kind == Kind::Revolute || kind == Kind::Prismatic) jointTerms(i, tau);
    }
    for (int i = last - 1; i >= first; --i) {
      const Link& L = links_[static_cast<size_t>(i)];
      switch (L.kind) {
        case Kind::Revolute:
        case Kind::Prismatic: toParent(i); break;
        case Kind::Planar: backwardPlanar(i, tau); break;
        case Kind::Fixed:
          if (L.parent >= 0) {
            // Carried rigidly: the parent takes A and p + A c.
            const Node& n = nodes_[static_cast<size_t>(i)];
            Node& P = nodes_[static_cast<size_t>(L.parent)];
            const double* A = n.A;
            P.p[0] += n.p[0] + (A[1] * n.cx + A[2] * n.cy);
            P.p[1] += n.p[1] + (A[3] * n.cx + A[4] * n.cy);
            P.p[2] += n.p[2] + (A[4] * n.cx + A[5] * n.cy);
            for (int k = 0; k < 6; ++k) P.A[k] += A[k];
          }
          break;
      }
    }
  }
  // Pass 3, root to leaves, from the base acceleration -a_g: a' = a_λ + c, q̈ = D⁻¹(u - U^T a'),
  // a = a' + S q̈.
  for (int i = 0; i < nb; ++i) {
    const Link& L = links_[static_cast<size_t>(i)];
    Node& n = nodes_[static_cast<size_t>(i)];
    double a0 = 0.0, a1 = -gx_, a2 = -gy_;
    if (L.parent >= 0) {
      const Node& P = nodes_[static_cast<size_t>(L.parent)];
      a0 = P.a[0];
      a1 = P.a[1];
      a2 = P.a[2];
    }
    a1 += n.cx;
    a2 += n.cy;
    switch (L.kind) {
      case Kind::Revolute:
      case Kind::Prismatic: {
        const double qddi = n.Dinv[0] * (n.u[0] - (n.U[0] * a0 + n.U[1] * a1 + n.U[2] * a2));
        qdd[L.iv] = qddi;
        a0 += n.S[0] * qddi;
        a1 += n.S[1] * qddi;
        a2 += n.S[2] * qddi;
        break;
      }
      case Kind::Planar: {
        double r[3];
        for (int k = 0; k < 3; ++k) r[k] = n.u[k] - (n.U[3 * k] * a0 + n.U[3 * k + 1] * a1 + n.U[3 * k + 2] * a2);
        double x[3];
        for (int k = 0; k < 3; ++k) x[k] = n.Dinv[k] * r[0] + n.Dinv[3 + k] * r[1] + n.Dinv[6 + k] * r[2];
        for (int k = 0; k < 3; ++k) {
          qdd[L.iv + k] = x[k];
          a0 += n.S[3 * k] * x[k];
          a1 += n.S[3 * k + 1] * x[k];
          a2 += n.S[3 * k + 2] * x[k];
        }
        break;
      }
      case Kind::Fixed: break;
    }
    n.a[0] = a0;
    n.a[1] = a1;
    n.a[2] = a2;
  }
}

}  // namespace stuntman::fs
