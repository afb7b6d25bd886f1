// IceDEM core: the stability limits of the explicit time step, shared by bonds, contacts and
// the buoyancy heave (no LAMMPS types).
#ifndef ICEDEM_CORE_TIMESTEP_H
#define ICEDEM_CORE_TIMESTEP_H

#include <algorithm>
#include <cmath>

namespace icedem {

// Stability limit of the explicit (velocity-Verlet) step for a mode of frequency omega and damping
// rate gamma = c/m: dt < (2/omega)(sqrt(1+zeta^2) - zeta), zeta = gamma/(2 omega), which is
// dt < 2 / (sqrt(omega^2 + gamma^2/4) + gamma/2) (Belytschko, Liu & Moran, "Nonlinear Finite
// Elements", 2000, §6.3.3). It decreases in both arguments, so upper bounds give a safe step.
inline double critical_step(double omega2, double gamma)
{
  return 2.0 / (std::sqrt(omega2 + 0.25 * gamma * gamma) + 0.5 * gamma);
}

// Critical step of a contact mode, dt <= min(critical_step, 1/gamma): velocity Verlet with the dashpot on
// half-step velocities has the amplification matrix [[1-W^2, 1-G], [-W^2, 1-G]] (W = omega dt,
// G = gamma dt), spectral radius <= 1 iff dt <= critical_step, and determinant 1 - G >= 0 iff
// dt <= 1/gamma, beyond which a contact's first step (no spring force yet) reverses the approach
// velocity on the dashpot alone (derivation in docs/pair_ice_contact.md). Decreasing in both arguments.
inline double contact_critical_step(double omega2, double gamma)
{
  const double dt = critical_step(omega2, gamma);
  return gamma > 0.0 ? std::min(dt, 1.0 / gamma) : dt;
}

}    // namespace icedem

#endif
