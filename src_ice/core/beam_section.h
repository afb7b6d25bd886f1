// IceDEM core: the section, stiffness and damping constants of the ice/beam bond (no LAMMPS
// types): the two-node beam element's constants from a cross-section (Przemieniecki 1968, sec. 5.6;
// Timoshenko shear after Cowper 1966), and its modal damping. The beam law is core/beam.h.
#ifndef ICEDEM_CORE_BEAM_SECTION_H
#define ICEDEM_CORE_BEAM_SECTION_H

#include "constants.h"

#include <cmath>

namespace icedem {

// Cross-section properties: area, second moments about the two principal axes, torsion constant,
// shear coefficient, extreme-fibre distances and the torsion stress radius.
struct Section {
  double A = 0.0;      // area
  double I_h = 0.0;    // second moment for bending that bends the height axis (h-plane bending)
  double I_w = 0.0;    // second moment for bending in the width plane
  double J = 0.0;      // torsion constant
  double kappa = 0.0;  // Timoshenko shear coefficient
  double c_h = 0.0;    // extreme fibre distance along the height axis
  double c_w = 0.0;    // extreme fibre distance along the width axis
  double c_t = 0.0;    // radius of the torsional shear stress: tau = T c_t / J
  double alpha_s = 0.0;  // peak/mean shear stress ratio of a transverse force: tau = alpha V / A
};

// Solid circle of radius R: A = pi R^2, I = pi R^4/4, J = pi R^4/2; Cowper kappa = 6(1+nu)/(7+6nu).
inline Section circle_section(double R, double nu)
{
  Section s;
  s.A = kPi * R * R;
  s.I_h = s.I_w = 0.25 * kPi * R * R * R * R;
  s.J = 0.5 * kPi * R * R * R * R;
  s.kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
  s.c_h = s.c_w = s.c_t = R;
  s.alpha_s = 4.0 / 3.0;    // peak shear of a solid circle (Jourawski)
  return s;
}

// Torsion constant of a solid a x b rectangle, a >= b: J = a b^3 [1/3 - 0.21 (b/a)(1 - b^4/(12 a^4))]
// (Roark's Formulas for Stress and Strain, 7th ed., table 10.7 case 4).
inline double rect_torsion_constant(double a, double b)
{
  if (a < b) {
    const double t = a;
    a = b;
    b = t;
  }
  const double r = b / a;
  return a * b * b * b * (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0));
}

// Solid rectangle, width W (in-plane) and height H (along p): I_h = W H^3/12, I_w = H W^3/12,
// Cowper kappa = 10(1+nu)/(12+11nu); torsion stress radius min(W,H) (thin-strip bound, Roark).
inline Section rect_section(double W, double H, double nu)
{
  Section s;
  s.A = W * H;
  s.I_h = W * H * H * H / 12.0;
  s.I_w = H * W * W * W / 12.0;
  s.J = rect_torsion_constant(W, H);
  s.kappa = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
  s.c_h = 0.5 * H;
  s.c_w = 0.5 * W;
  s.c_t = (W < H) ? W : H;
  s.alpha_s = 1.5;    // peak shear of a rectangle (Jourawski)
  return s;
}

// Shear modulus of an isotropic solid: G = E / (2(1+nu)).
constexpr double shear_modulus(double E, double nu) { return E / (2.0 * (1.0 + nu)); }

// Timoshenko shear factor Phi = 12 E I / (kappa G A L^2) (Przemieniecki §5.6); 0 for Euler–Bernoulli.
constexpr double timoshenko_phi(double E, double I, double G, double kappa, double A, double L)
{
  return 12.0 * E * I / (kappa * G * A * L * L);
}

// Stiffness constants of one bond of reference length L0.
struct BeamStiffness {
  double k_a = 0.0;         // axial EA/L0
  double k_t = 0.0;         // torsion GJ/L0
  double kd_h = 0.0;        // bending, h-plane: diagonal (4+Phi) EI/(L0 (1+Phi))
  double ko_h = 0.0;        //   off-diagonal (2-Phi) EI/(L0 (1+Phi))
  double kd_w = 0.0;        // bending, w-plane, the same with I_w
  double ko_w = 0.0;
};

// Two-node beam element in the chord frame: [M1; M2] = EI/(L(1+Phi)) [[4+Phi, 2-Phi], [2-Phi, 4+Phi]] [th1; th2].
inline BeamStiffness beam_stiffness(double E, double nu, const Section &s, double L0, bool timoshenko)
{
  BeamStiffness k;
  const double G = shear_modulus(E, nu);
  k.k_a = E * s.A / L0;
  k.k_t = G * s.J / L0;
  const double ph = timoshenko ? timoshenko_phi(E, s.I_h, G, s.kappa, s.A, L0) : 0.0;
  const double pw = timoshenko ? timoshenko_phi(E, s.I_w, G, s.kappa, s.A, L0) : 0.0;
  k.kd_h = (4.0 + ph) * E * s.I_h / (L0 * (1.0 + ph));
  k.ko_h = (2.0 - ph) * E * s.I_h / (L0 * (1.0 + ph));
  k.kd_w = (4.0 + pw) * E * s.I_w / (L0 * (1.0 + pw));
  k.ko_w = (2.0 - pw) * E * s.I_w / (L0 * (1.0 + pw));
  return k;
}

// Damping coefficients of one bond: c = 2 zeta sqrt(k m_eff) for each mode.
struct BeamDamping {
  double c_a = 0.0;    // axial, on dL/dt, with m_eff = m1 m2/(m1+m2)
  double c_s = 0.0;    // symmetric (shear) end-rotation mode, on L^2 d/dt (th1+th2)/2 , k = 12EI/(L^3(1+Phi))
  double c_r = 0.0;    // antisymmetric (bending) mode, on d/dt (th2-th1), k = EI/L, I_red = I1 I2/(I1+I2)
  double c_t = 0.0;    // torsion, on dphi/dt, k = GJ/L, I_red
};

// Reduced mass or inertia of two bodies: m1 m2/(m1 + m2).
constexpr double reduced(double a, double b) { return a * b / (a + b); }

// Modal damping 2 zeta sqrt(k m) per mode. Bending: in 3D the stiffer of the two planes (the
// damping is isotropic); in 2D the h-plane, the only one beam_loads_2d bends.
inline BeamDamping beam_damping(double zeta, const BeamStiffness &k, double L0, double m1, double m2,
                                double I1, double I2, bool two_d)
{
  BeamDamping c;
  const double m = reduced(m1, m2), I = reduced(I1, I2);
  // symmetric mode: U = (kd+ko) th^2 = 1/2 k_s (L th)^2 with k_s = 2(kd+ko)/L^2
  const bool h_plane = two_d || k.kd_h > k.kd_w;
  const double kd = h_plane ? k.kd_h : k.kd_w;
  const double ko = h_plane ? k.ko_h : k.ko_w;
  const double k_s = 2.0 * (kd + ko) / (L0 * L0);
  // antisymmetric mode: th2 = -th1 = D/2, U = 1/4 (kd-ko) D^2 = 1/2 k_r D^2
  const double k_r = 0.5 * (kd - ko);
  c.c_a = 2.0 * zeta * std::sqrt(k.k_a * m);
  c.c_s = 2.0 * zeta * std::sqrt(k_s * m);
  c.c_r = 2.0 * zeta * std::sqrt(k_r * I);
  c.c_t = 2.0 * zeta * std::sqrt(k.k_t * I);
  return c;
}

}    // namespace icedem

#endif
