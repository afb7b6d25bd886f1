// IceDEM core: the run guard's criteria (no LAMMPS types): non-finite values, the overlap
// bound and runaway kinetic energy. docs/fix_ice_guard.md states them for users.
#ifndef ICEDEM_CORE_GUARD_H
#define ICEDEM_CORE_GUARD_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace icedem {

// True when v is NaN or +-inf: its exponent bits are all set (IEEE 754 binary64). Written on the
// bits, so that it also holds under -ffinite-math-only and vectorises as integer code.
inline bool non_finite(double v)
{
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return (bits & 0x7ff0000000000000ULL) == 0x7ff0000000000000ULL;
}

// True when any of the n values is NaN or +-inf. One pass of integer and/or/add, no branch:
// adding 1 to an all-ones exponent field carries into the sign bit, and only then.
inline bool any_non_finite(const double *v, long n)
{
  std::uint64_t acc = 0;
  for (long k = 0; k < n; ++k) {
    std::uint64_t bits;
    std::memcpy(&bits, v + k, sizeof bits);
    acc |= (bits & 0x7ff0000000000000ULL) + 0x0010000000000000ULL;
  }
  return (acc >> 63) != 0;
}

// Overlap of two discs or spheres as a fraction of the smaller radius: (r_i + r_j - r) / min(r_i, r_j).
inline double overlap_fraction(double ri, double rj, double r)
{
  return (ri + rj - r) / std::min(ri, rj);
}

// One sample of the energy bookkeeping, all in the same units (J).
//   ke     kinetic energy of the watched atoms (translation and rotation)
//   u      energy stored in pair and bond forces
//   w_ext  work done on the watched atoms since a fixed origin by every force that is not a pair
//          or bond force (fixes, moving walls, prescribed motion)
struct EnergySample {
  double ke = 0.0;
  double u = 0.0;
  double w_ext = 0.0;
};

// The runaway criterion's limits.
//   growth       N: the kinetic energy must grow more than N times ...
//   unexplained  f: ... and more than this fraction of the gain must be paid for neither by
//                external work nor by stored energy released
//   ke_min       floor of the reference kinetic energy (J), so that growth from rest is not
//                growth "by N times" of round-off
//   u_frac       a second floor, as a fraction of the stored energy at the reference
struct RunawayLimits {
  double growth = 10.0;
  double unexplained = 0.5;
  double ke_min = 0.0;
  double u_frac = 1.0e-3;
};

// Kinetic energy that the reference must be exceeded N times over: max(ke, ke_min, u_frac * u).
inline double runaway_reference(const EnergySample &ref, const RunawayLimits &lim)
{
  return std::max({ref.ke, lim.ke_min, lim.u_frac * std::max(0.0, ref.u)});
}

// Energy gained by the watched atoms between ref and now that no source pays for:
// dKE - W_ext - (U_ref - U_now) = (KE + U - W_ext)_now - (KE + U - W_ext)_ref.
// Passive pair and bond forces only release what they stored, so in exact dynamics this is
// minus the energy they dissipated (<= 0); a positive value is energy made by the numerics.
inline double unexplained_energy(const EnergySample &ref, const EnergySample &now)
{
  return (now.ke + now.u - now.w_ext) - (ref.ke + ref.u - ref.w_ext);
}

// Runaway kinetic energy between a reference sample and a later one (the caller keeps them at
// most M steps apart): the kinetic energy grew more than N times the reference of
// runaway_reference(), and more than the fraction f of the gain is unexplained.
inline bool runaway(const EnergySample &ref, const EnergySample &now, const RunawayLimits &lim)
{
  const double gain = now.ke - ref.ke;
  if (!(now.ke > lim.growth * runaway_reference(ref, lim))) return false;
  return unexplained_energy(ref, now) > lim.unexplained * gain;
}

// The cheap pre-test on kinetic energy alone, which arms the energy bookkeeping: the kinetic
// energy grew more than N times the smallest value of the window (floored as above, with the
// last known stored energy).
inline bool growth_suspect(double ke_now, double ke_window_min, double u_last, const RunawayLimits &lim)
{
  EnergySample ref;
  ref.ke = ke_window_min;
  ref.u = u_last;
  return ke_now > lim.growth * runaway_reference(ref, lim);
}

}    // namespace icedem

#endif
