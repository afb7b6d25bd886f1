// IceDEM core: the co-rotational elastic beam between two particle centres (no LAMMPS types).
//
// Sources: Euler–Bernoulli / Timoshenko two-node beam element (Przemieniecki, "Theory of Matrix
// Structural Analysis", 1968, §5.6; shear factor Phi = 12EI/(kappa G A L^2)); co-rotational
// formulation after Crisfield, "Non-linear Finite Element Analysis of Solids and Structures",
// vol. 1 (1991) ch. 7 and vol. 2 (1997) ch. 17: the beam deforms relative to the chord between
// the two nodes, so rigid motions cost nothing. Shear coefficients after Cowper (1966).
//
// Kinematics (3D). Particle 1 is the one with the lower atom tag. x = x2 - x1, L = |x|, e = x/L.
// The reference state holds, in each particle's body frame, the bond direction d_i and a unit
// vector p_i normal to it (the section's "height" axis). Now a_i = R_i d_i, b_i = R_i p_i, and
//   elongation     u      = L - L0
//   end rotations  th_i   = e x a_i            (rotation vector of end i relative to the chord)
//   twist          phi    = e . (b1 x b2)      (sin of the twist angle of end 2 relative to 1)
// The energy U = 1/2 k_a u^2 + 1/2 th^T K_b th + 1/2 k_t phi^2 is a function of these measures, and
// the forces and torques are their exact gradients, so the bond is conservative for any rotation.
#ifndef ICEDEM_CORE_BEAM_H
#define ICEDEM_CORE_BEAM_H

#include "beam_section.h"
#include "vec3.h"

#include <cmath>

namespace icedem {


// Rotation matrix of a unit quaternion, R = (w^2 - u.u) 1 + 2 u u^T + 2 w [u]x (rotate() for many vectors).
struct Rot3 {
  double m[9];
};
ICEDEM_HOT Rot3 rotation_matrix(const Quat &q)
{
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, ww = q.w * q.w;
  const double xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return {{ww + xx - yy - zz, 2.0 * (xy - wz), 2.0 * (xz + wy), 2.0 * (xy + wz), ww - xx + yy - zz, 2.0 * (yz - wx),
           2.0 * (xz - wy), 2.0 * (yz + wx), ww - xx - yy + zz}};
}
ICEDEM_HOT Vec3 apply(const Rot3 &r, const double *v)
{
  return {r.m[0] * v[0] + r.m[1] * v[1] + r.m[2] * v[2], r.m[3] * v[0] + r.m[4] * v[1] + r.m[5] * v[2],
          r.m[6] * v[0] + r.m[7] * v[1] + r.m[8] * v[2]};
}

// Reference frame of a bond in the two body frames (3D).
struct BeamRef3 {
  double L0 = 0.0;
  Vec3 d1, d2;    // bond direction e in the body frames of particles 1 and 2
  Vec3 p1, p2;    // section height axis in the body frames
};

// Height axis of the section: the component of `up` normal to e, else of x (or y) when e is along up.
inline Vec3 section_axis(const Vec3 &e, const Vec3 &up)
{
  Vec3 p = up - dot(up, e) * e;
  double n = norm(p);
  if (n < 1e-6) {
    const Vec3 alt = (std::fabs(e.x) < 0.9) ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    p = alt - dot(alt, e) * e;
    n = norm(p);
  }
  return (1.0 / n) * p;
}

// Reference state from the current configuration: L0, and e and p carried into both body frames.
inline BeamRef3 beam_reference_3d(const Vec3 &x, const Quat &q1, const Quat &q2, const Vec3 &up)
{
  BeamRef3 r;
  r.L0 = norm(x);
  const Vec3 e = (1.0 / r.L0) * x;
  const Vec3 p = section_axis(e, up);
  r.d1 = rotate_inverse(q1, e);
  r.d2 = rotate_inverse(q2, e);
  r.p1 = rotate_inverse(q1, p);
  r.p2 = rotate_inverse(q2, p);
  return r;
}

// Deformation measures (see the header comment) and the vectors their gradients need.
struct BeamKinematics3 {
  double L = 0.0, invL = 0.0, u = 0.0, phi = 0.0;
  Vec3 e, a1, a2, b1, b2, th1, th2, b12;    // b12 = b1 x b2
};

ICEDEM_HOT BeamKinematics3 beam_kinematics_3d(const Vec3 &x, const Vec3 &a1, const Vec3 &a2, const Vec3 &b1,
                                          const Vec3 &b2, double L0)
{
  BeamKinematics3 k;
  k.L = norm(x);
  k.invL = 1.0 / k.L;
  k.u = k.L - L0;
  k.e = k.invL * x;
  k.a1 = a1;
  k.a2 = a2;
  k.b1 = b1;
  k.b2 = b2;
  k.th1 = cross(k.e, a1);
  k.th2 = cross(k.e, a2);
  k.b12 = cross(b1, b2);
  k.phi = dot(k.e, k.b12);
  return k;
}

// Generalised forces on the measures: N on u, M_i on th_i, T on phi; tq1x is the extra torque on
// particle 1 from the section axis b1 of an anisotropic (rectangular) section.
struct BeamLoads3 {
  double N = 0.0, T = 0.0;
  Vec3 M1, M2, tq1x;
};

// Forces and torques from generalised loads: exact gradients of the measures.
//   g = N e + P (a1 x M1 + a2 x M2 + T b1 x b2) / L,   P = 1 - e e^T;  F1 = g, F2 = -g
//   tq1 = -[(e.a1) M1 - (a1.M1) e + T((e.b1) b2 - (b1.b2) e)] + tq1x
//   tq2 = -[(e.a2) M2 - (a2.M2) e + T((b1.b2) e - (e.b2) b1)]
struct BeamAction3 {
  Vec3 F1, tq1, tq2;    // F2 = -F1
};

ICEDEM_HOT BeamAction3 beam_action_3d(const BeamKinematics3 &k, const BeamLoads3 &l)
{
  BeamAction3 out;
  Vec3 t = cross(k.a1, l.M1) + cross(k.a2, l.M2) + l.T * k.b12;
  t = t - dot(t, k.e) * k.e;
  out.F1 = l.N * k.e + k.invL * t;
  const double b1b2 = dot(k.b1, k.b2);
  out.tq1 = l.tq1x - (dot(k.e, k.a1) * l.M1 - dot(k.a1, l.M1) * k.e + l.T * (dot(k.e, k.b1) * k.b2 - b1b2 * k.e));
  out.tq2 = -(dot(k.e, k.a2) * l.M2 - dot(k.a2, l.M2) * k.e + l.T * (b1b2 * k.e - dot(k.e, k.b2) * k.b1));
  return out;
}

// Rates of the measures from the relative velocity v = v2 - v1 and the spins w1, w2
// (the same Jacobian as beam_action_3d, transposed).
struct BeamRates3 {
  double du = 0.0, dphi = 0.0;
  Vec3 dth1, dth2;
};

ICEDEM_HOT BeamRates3 beam_rates_3d(const BeamKinematics3 &k, const Vec3 &v, const Vec3 &w1, const Vec3 &w2)
{
  BeamRates3 r;
  r.du = dot(k.e, v);
  const Vec3 de = k.invL * (v - r.du * k.e);
  r.dth1 = cross(de, k.a1) + dot(k.e, k.a1) * w1 - dot(k.e, w1) * k.a1;
  r.dth2 = cross(de, k.a2) + dot(k.e, k.a2) * w2 - dot(k.e, w2) * k.a2;
  const double b1b2 = dot(k.b1, k.b2);
  r.dphi = dot(de, k.b12) + dot(w1, dot(k.e, k.b1) * k.b2 - b1b2 * k.e) +
      dot(w2, b1b2 * k.e - dot(k.e, k.b2) * k.b1);
  return r;
}

// The damping loads alone (see beam_loads_3d): axial c_a du, torsion c_t dphi, and the bending
// modes' symmetric c_s L0^2/4 (dth1+dth2) and antisymmetric c_r (dth2-dth1) parts, which act as
// M1 = sym - anti and M2 = sym + anti.
struct BeamDampingLoads3 {
  double N = 0.0, T = 0.0;
  Vec3 sym, anti;
};

ICEDEM_HOT BeamDampingLoads3 beam_damping_loads_3d(const BeamRates3 &r, const BeamDamping &c, double L0)
{
  BeamDampingLoads3 d;
  d.N = c.c_a * r.du;
  d.T = c.c_t * r.dphi;
  d.sym = (0.25 * c.c_s * L0 * L0) * (r.dth1 + r.dth2);
  d.anti = c.c_r * (r.dth2 - r.dth1);
  return d;
}

// the damping loads as generalised loads (for their forces and torques: beam_action_3d)
ICEDEM_HOT BeamLoads3 as_loads(const BeamDampingLoads3 &d)
{
  BeamLoads3 l;
  l.N = d.N;
  l.T = d.T;
  l.M1 = d.sym - d.anti;
  l.M2 = d.sym + d.anti;
  return l;
}

// Elastic plus damping loads. Bending stiffness: the height-plane constants (I_h) on all of th_i,
// and for a rectangle the difference (I_w - I_h) on the components s_i = th_i . b1 (rotation about
// the section's height axis: bending in the width plane). With dU = m_i ds_i, m_i = dkd s_i + dko s_j,
// the gradient of s_i = e . (a_i x b1) adds m_i b1 to M_i and the torque -b1 x (m_1 th1 + m_2 th2)
// on particle 1 (b1 turns with it), so the rectangle is exactly conservative too.
// Damping: axial c_a du; symmetric mode c_s L0^2/4 (dth1+dth2) on both ends; antisymmetric
// c_r (dth2-dth1) with opposite signs; torsion c_t dphi.
ICEDEM_HOT BeamLoads3 beam_loads_3d(const BeamKinematics3 &k, const BeamRates3 &r, const BeamStiffness &s,
                                const BeamDamping &c, double L0, bool isotropic)
{
  BeamLoads3 l;
  const BeamDampingLoads3 d = beam_damping_loads_3d(r, c, L0);
  l.N = s.k_a * k.u + d.N;
  l.T = s.k_t * k.phi + d.T;
  l.M1 = s.kd_h * k.th1 + s.ko_h * k.th2;
  l.M2 = s.ko_h * k.th1 + s.kd_h * k.th2;
  if (!isotropic) {
    const double s1 = dot(k.th1, k.b1), s2 = dot(k.th2, k.b1);
    const double dd = s.kd_w - s.kd_h, dof = s.ko_w - s.ko_h;
    const double m1 = dd * s1 + dof * s2, m2 = dof * s1 + dd * s2;
    l.M1 = l.M1 + m1 * k.b1;
    l.M2 = l.M2 + m2 * k.b1;
    l.tq1x = -cross(k.b1, m1 * k.th1 + m2 * k.th2);
  }
  l.M1 = l.M1 + d.sym - d.anti;
  l.M2 = l.M2 + d.sym + d.anti;
  return l;
}

// Elastic energy of the bond: 1/2 k_a u^2 + 1/2 th^T K_b th + 1/2 k_t phi^2 (see beam_loads_3d).
ICEDEM_HOT double beam_energy_3d(const BeamKinematics3 &k, const BeamStiffness &s, bool isotropic)
{
  double U = 0.5 * s.k_a * k.u * k.u + 0.5 * s.k_t * k.phi * k.phi;
  U += 0.5 * s.kd_h * (dot(k.th1, k.th1) + dot(k.th2, k.th2)) + s.ko_h * dot(k.th1, k.th2);
  if (!isotropic) {
    const double s1 = dot(k.th1, k.b1), s2 = dot(k.th2, k.b1);
    U += 0.5 * (s.kd_w - s.kd_h) * (s1 * s1 + s2 * s2) + (s.ko_w - s.ko_h) * s1 * s2;
  }
  return U;
}

// ---- 2D: in-plane axial, shear and bending only -------------------------------------------
// Orientation angle of a particle rotating about z: q = (cos(t/2), 0, 0, sin(t/2)).
// Body-frame bond direction d_i (2 components); a_i = R(t_i) d_i; th_i = atan2(e x a_i, e . a_i).
struct BeamKinematics2 {
  double L = 0.0, invL = 0.0, u = 0.0, th1 = 0.0, th2 = 0.0;
  double ex = 0.0, ey = 0.0;
};

// Rotation by a unit quaternion about z applied to (dx, dy): cos t = w^2 - z^2, sin t = 2 w z.
ICEDEM_HOT void rotate_2d(const double *q, double dx, double dy, double &ax, double &ay)
{
  const double c = q[0] * q[0] - q[3] * q[3], s = 2.0 * q[0] * q[3];
  ax = c * dx - s * dy;
  ay = s * dx + c * dy;
}

ICEDEM_HOT BeamKinematics2 beam_kinematics_2d(double dx, double dy, double a1x, double a1y, double a2x,
                                          double a2y, double L0)
{
  BeamKinematics2 k;
  k.L = std::sqrt(dx * dx + dy * dy);
  k.u = k.L - L0;
  k.invL = 1.0 / k.L;
  k.ex = dx * k.invL;
  k.ey = dy * k.invL;
  k.th1 = std::atan2(k.ex * a1y - k.ey * a1x, k.ex * a1x + k.ey * a1y);
  k.th2 = std::atan2(k.ex * a2y - k.ey * a2x, k.ex * a2x + k.ey * a2y);
  return k;
}

// 2D loads: N = k_a u + c_a du; M_i from the element matrix plus modal damping (as in 3D).
// Rates: dth_i = w_i - dbeta, dbeta = (e x v)/L (chord spin).
struct BeamLoads2 {
  double N = 0.0, M1 = 0.0, M2 = 0.0;
};

// The damping loads alone: axial c_a du, and the symmetric and antisymmetric bending parts
// (M1 = sym - anti, M2 = sym + anti)
struct BeamDampingLoads2 {
  double N = 0.0, sym = 0.0, anti = 0.0;
};

ICEDEM_HOT BeamDampingLoads2 beam_damping_loads_2d(const BeamKinematics2 &k, double vx, double vy, double w1,
                                                double w2, const BeamDamping &c, double L0)
{
  BeamDampingLoads2 d;
  const double du = k.ex * vx + k.ey * vy;
  const double dbeta = (k.ex * vy - k.ey * vx) * k.invL;
  const double dth1 = w1 - dbeta, dth2 = w2 - dbeta;
  d.sym = 0.25 * c.c_s * L0 * L0 * (dth1 + dth2);
  d.anti = c.c_r * (dth2 - dth1);
  d.N = c.c_a * du;
  return d;
}

ICEDEM_HOT BeamLoads2 as_loads(const BeamDampingLoads2 &d)
{
  BeamLoads2 l;
  l.N = d.N;
  l.M1 = d.sym - d.anti;
  l.M2 = d.sym + d.anti;
  return l;
}

ICEDEM_HOT BeamLoads2 beam_loads_2d(const BeamKinematics2 &k, double vx, double vy, double w1, double w2,
                                const BeamStiffness &s, const BeamDamping &c, double L0)
{
  BeamLoads2 l;
  const BeamDampingLoads2 d = beam_damping_loads_2d(k, vx, vy, w1, w2, c, L0);
  l.N = s.k_a * k.u + d.N;
  l.M1 = s.kd_h * k.th1 + s.ko_h * k.th2 + d.sym - d.anti;
  l.M2 = s.ko_h * k.th1 + s.kd_h * k.th2 + d.sym + d.anti;
  return l;
}

// 2D action: dU/dx = N e - (M1+M2)/L n with n = (-ey, ex); F1 = dU/dx, F2 = -F1; tq_i = -M_i.
ICEDEM_HOT void beam_action_2d(const BeamKinematics2 &k, const BeamLoads2 &l, double &f1x, double &f1y)
{
  const double v = (l.M1 + l.M2) * k.invL;
  f1x = l.N * k.ex + v * k.ey;
  f1y = l.N * k.ey - v * k.ex;
}

ICEDEM_HOT double beam_energy_2d(const BeamKinematics2 &k, const BeamStiffness &s)
{
  return 0.5 * s.k_a * k.u * k.u + 0.5 * s.kd_h * (k.th1 * k.th1 + k.th2 * k.th2) + s.ko_h * k.th1 * k.th2;
}

// The elastic energy a bond takes when it breaks at step n: its energy half a step before,
// U(n) + dt/2 P(n), with P(n) the power its (no longer applied) elastic forces and torques would
// have at the half-step velocities. Velocity Verlet lets the force of step n-1 act over the half
// step after it, so that is the energy the lattice no longer holds (docs/compute_ice_energy.md).
inline double broken_bond_energy(double U, double power, double dt) { return U + 0.5 * dt * power; }

// ---- Failure --------------------------------------------------------------------------------
// Per-bond section factors of the stresses, computed once with the stiffness: 1/A, c_h/I_h,
// c_w/I_w, alpha_s/A, c_t/J (the loop multiplies, never divides).
struct StressFactors {
  double inv_A = 0.0, h = 0.0, w = 0.0, shear = 0.0, torsion = 0.0;
};
inline StressFactors stress_factors(const Section &s)
{
  return {1.0 / s.A, s.c_h / s.I_h, s.c_w / s.I_w, s.alpha_s / s.A, s.c_t / s.J};
}

// Largest tensile fibre stress sigma and shear stress tau of a bond, at the worse end, with the
// largest end moment |M| and the transverse force V = |M1 + M2|/L (equilibrium of the element):
//   sigma = N/A + |M_h| c_h / I_h + |M_w| c_w / I_w  (a circle: |M| R / I, any direction),
//   tau = alpha_s V / A + |T| c_t / J  (transverse shear plus torsion, added where both peak:
//   conservative). Compression alone (N <= 0, M = 0) gives sigma <= 0 and never breaks.
struct BeamStress {
  double sigma = 0.0, tau = 0.0, Mmax = 0.0, V = 0.0;
};

// 3D: M_h is the moment's part normal to the section's height axis b1 (it bends the height
// plane), M_w its part along b1; iso: a circle or square, where only |M| matters
inline BeamStress beam_stress_3d(const BeamLoads3 &l, const Vec3 &b1, double invL, const StressFactors &f,
                                 bool iso)
{
  BeamStress out;
  out.V = norm(l.M1 + l.M2) * invL;
  const double m1 = dot(l.M1, l.M1), m2 = dot(l.M2, l.M2);
  out.Mmax = std::sqrt(m1 > m2 ? m1 : m2);
  if (iso) {
    out.sigma = l.N * f.inv_A + out.Mmax * f.h;
  } else {
    const double h1 = dot(l.M1, b1), h2 = dot(l.M2, b1);
    const double r1 = m1 - h1 * h1, r2 = m2 - h2 * h2;
    const double s1 = std::sqrt(r1 > 0.0 ? r1 : 0.0) * f.h + std::fabs(h1) * f.w;
    const double s2 = std::sqrt(r2 > 0.0 ? r2 : 0.0) * f.h + std::fabs(h2) * f.w;
    out.sigma = l.N * f.inv_A + (s1 > s2 ? s1 : s2);
  }
  out.tau = out.V * f.shear + std::fabs(l.T) * f.torsion;
  return out;
}

// 2D (vertical section, bending in the plane, no torsion)
inline BeamStress beam_stress_2d(const BeamLoads2 &l, double invL, const StressFactors &f)
{
  BeamStress out;
  const double m1 = std::fabs(l.M1), m2 = std::fabs(l.M2);
  out.Mmax = m1 > m2 ? m1 : m2;
  out.V = std::fabs(l.M1 + l.M2) * invL;
  out.sigma = l.N * f.inv_A + out.Mmax * f.h;
  out.tau = out.V * f.shear;
  return out;
}

// Stress ratio of the bond, max(sigma/sigma_t, tau/tau_s), from the inverse strengths
inline double failure_ratio(const BeamStress &s, double inv_sigma_t, double inv_tau_s)
{
  const double a = s.sigma * inv_sigma_t, b = s.tau * inv_tau_s;
  return a > b ? a : b;
}

// The bond breaks when its stress ratio reaches 1 (tensile fibre stress sigma_t or shear tau_s)
inline bool beam_breaks(double ratio) { return ratio >= 1.0; }

}    // namespace icedem

#endif
