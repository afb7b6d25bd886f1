// IceDEM core: the stability bounds of the ice/beam bond element (no LAMMPS types): its largest
// M^-1 K and M^-1 C eigenvalues, for compute ice/timestep and the bond style's time-step check.
#ifndef ICEDEM_CORE_BEAM_STABILITY_H
#define ICEDEM_CORE_BEAM_STABILITY_H

#include "beam_section.h"

#include <cmath>

namespace icedem {

// Largest eigenvalue omega^2 of one bond element with lumped masses m_i and inertias I_i
// (M^-1 K of the linearised element; the axial, torsion and two bending blocks decouple):
//   axial   k_a (1/m1 + 1/m2),   torsion k_t (1/I1 + 1/I2),
//   bending lambda_max(D G), D = [[kd, ko], [ko, kd]], G = [[s + 1/I1, s], [s, s + 1/I2]],
//           s = (1/m1 + 1/m2)/L^2 (th_i relative to the chord: th_i - (v2 - v1)/L).
// Summed over the bonds of an atom, the maximum over atoms bounds omega_max^2 of the lattice
// (lambda_max(sum A_e) <= max_atoms sum_{e at atom} lambda_max(A_e) for PSD A_e), and the
// velocity-Verlet step is stable for dt < 2/omega_max.
inline double bending_block_omega2(double kd, double ko, double L, double m1, double m2, double I1,
                                   double I2)
{
  const double s = (1.0 / m1 + 1.0 / m2) / (L * L);
  const double g11 = s + 1.0 / I1, g22 = s + 1.0 / I2, g12 = s;
  // P = D G
  const double p11 = kd * g11 + ko * g12, p12 = kd * g12 + ko * g22;
  const double p21 = ko * g11 + kd * g12, p22 = ko * g12 + kd * g22;
  const double tr = p11 + p22, det = p11 * p22 - p12 * p21;
  const double disc = 0.25 * tr * tr - det;
  return 0.5 * tr + std::sqrt(disc > 0.0 ? disc : 0.0);
}

inline double bond_omega2(const BeamStiffness &k, double L0, double m1, double m2, double I1, double I2,
                          bool two_d)
{
  double w2 = k.k_a * (1.0 / m1 + 1.0 / m2);
  const double bh = bending_block_omega2(k.kd_h, k.ko_h, L0, m1, m2, I1, I2);
  if (bh > w2) w2 = bh;
  if (!two_d) {
    const double bw = bending_block_omega2(k.kd_w, k.ko_w, L0, m1, m2, I1, I2);
    if (bw > w2) w2 = bw;
    const double t = k.k_t * (1.0 / I1 + 1.0 / I2);
    if (t > w2) w2 = t;
  }
  return w2;
}

// Largest eigenvalue of M^-1 C of one bond element (damping rate, 1/s): the damping matrices have
// the stiffness matrices' block form, with kd -> c_s L^2/4 + c_r and ko -> c_s L^2/4 - c_r on the
// end rotations (beam_loads_3d), c_a on the axial and c_t on the twist coordinate.
inline double bond_damping_rate(const BeamDamping &c, double L0, double m1, double m2, double I1, double I2,
                                bool two_d)
{
  double g = c.c_a * (1.0 / m1 + 1.0 / m2);
  const double cd = 0.25 * c.c_s * L0 * L0 + c.c_r, co = 0.25 * c.c_s * L0 * L0 - c.c_r;
  const double b = bending_block_omega2(cd, co, L0, m1, m2, I1, I2);
  if (b > g) g = b;
  if (!two_d) {
    const double t = c.c_t * (1.0 / I1 + 1.0 / I2);
    if (t > g) g = t;
  }
  return g;
}

}    // namespace icedem

#endif
