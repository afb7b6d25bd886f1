// Closed forms that the core tests compare the laws against (test side only: production code
// never calls them). Each is an independent statement of a known result, with its source.
#ifndef ICEDEM_TESTS_CORE_REFERENCE_H
#define ICEDEM_TESTS_CORE_REFERENCE_H

#include "core/buoyancy.h"
#include "core/constants.h"
#include "core/vec3.h"

#include <algorithm>
#include <cmath>

namespace icedem {

// ---- rotations ----
// q = (cos(a/2), sin(a/2) r/a), a = |r|: the unit quaternion of the rotation vector r
inline Quat from_rotvec(const Vec3 &r)
{
  const double a = norm(r);
  if (a == 0.0) return {};
  const double s = std::sin(0.5 * a) / a;
  return {std::cos(0.5 * a), s * r.x, s * r.y, s * r.z};
}

// ---- contact ----
// e = exp(-zeta pi / sqrt(1 - zeta^2)): restitution of a linear spring-dashpot contact, zeta < 1
// (e.g. Schwager & Poeschel 2007); contact ends when the overlap returns to zero
inline double restitution_linear(double zeta)
{
  return zeta >= 1.0 ? 0.0 : std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
}

// t_c = pi / (omega_0 sqrt(1 - zeta^2)): duration of that contact, omega_0 = sqrt(k/m*)
inline double contact_duration_linear(double zeta, double k, double m)
{
  return kPi / (std::sqrt(k / m) * std::sqrt(1.0 - zeta * zeta));
}

// a^2 = r1^2 - x^2, x = (d^2 + r1^2 - r2^2) / (2d): squared radius of the circle (3D) or half
// chord (2D) where two spheres/discs at centre distance d intersect (lens geometry)
inline double contact_radius_sq(double r1, double r2, double d)
{
  const double x = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
  return std::max(0.0, r1 * r1 - x * x);
}

// ---- beam ----
// Closed forms of beam theory that the tests and the lattice builder compare against.
// Cantilever tip deflection under an end load P: P L^3/(3EI) + P L/(kappa G A) (Timoshenko 1921).
constexpr double cantilever_deflection(double P, double L, double E, double I, double G, double kappa,
                                       double A, bool timoshenko)
{
  return P * L * L * L / (3.0 * E * I) + (timoshenko ? P * L / (kappa * G * A) : 0.0);
}
// Twist of a shaft under an end torque T: T L / (G J).
constexpr double torsion_angle(double T, double L, double G, double J) { return T * L / (G * J); }

// ---- drag ----
// Closed-form coast-down of m dv/dt = -c |v| v: v(t) = v0 / (1 + c |v0| t / m).
inline double coast_down_velocity(double v0, double c_over_m, double t)
{
  return v0 / (1.0 + c_over_m * std::fabs(v0) * t);
}

// Terminal speed of m g = c v^2: v_t = sqrt(m g / c).
inline double terminal_speed(double force, double c)
{
  return std::sqrt(force / c);
}

// Explicit stability limit of quadratic drag, dt_max = m / (c |du|) (forward Euler overshoots beyond it).
inline double explicit_drag_limit(double mass, double c, double du)
{
  return mass / (c * std::fabs(du));
}

// ---- buoyancy ----
// Floating draft: the h in [0, 2r] with Vsub(h) = (rho_i/rho_w) Vfull, by bisection on the monotone Vsub.
inline double floating_draft(int dimension, double r, double density_ratio)
{
  const double target = std::clamp(density_ratio, 0.0, 1.0) * full_measure(dimension, r);
  double lo = 0.0, hi = 2.0 * r;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * r; ++it) {
    const double mid = 0.5 * (lo + hi);
    (submerged_measure(dimension, r, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Floating draft of a column: A d rho_w = A H rho_i, so d = H rho_i / rho_w (clamped to [0, H]; Archimedes).
inline double column_draft(double height, double density_ratio)
{
  return height * std::clamp(density_ratio, 0.0, 1.0);
}

}    // namespace icedem

#endif
