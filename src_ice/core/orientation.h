/* -*- c++ -*- ----------------------------------------------------------
   IceDEM core: the orientation of a spherical particle turned by its
   angular velocity over one step, for hosts whose integrators do not
   carry a quaternion (LIGGGHTS: fix ice/orient, docs/liggghts.md).
   Engine-free.
------------------------------------------------------------------------- */

#ifndef ICEDEM_CORE_ORIENTATION_H
#define ICEDEM_CORE_ORIENTATION_H

#include <cmath>

namespace icedem {

namespace detail {
  // wq = (0, w) q, the quaternion product of the pure quaternion of w with q
  inline void spin_times(const double *w, const double *q, double *wq)
  {
    wq[0] = -(w[0] * q[1] + w[1] * q[2] + w[2] * q[3]);
    wq[1] = q[0] * w[0] + w[1] * q[3] - w[2] * q[2];
    wq[2] = q[0] * w[1] + w[2] * q[1] - w[0] * q[3];
    wq[3] = q[0] * w[2] + w[0] * q[2] - w[1] * q[1];
  }
  inline void normalise(double *q)
  {
    const double n = 1.0 / std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int k = 0; k < 4; k++) q[k] *= n;
  }
}    // namespace detail

// q (w, i, j, k) advanced over dt by dq/dt = 1/2 (0, w) q at constant w: Richardson
// extrapolation of one explicit step of dt and two of dt/2, each renormalised (second order;
// the scheme of LAMMPS's fix nve/bpm/sphere, so both hosts turn a particle alike).
// half_dt = dt / 2.
inline void turn_by_spin(double *q, const double *w, double half_dt)
{
  double wq[4], full[4], half[4];
  detail::spin_times(w, q, wq);
  for (int k = 0; k < 4; k++) {
    full[k] = q[k] + half_dt * wq[k];
    half[k] = q[k] + 0.5 * half_dt * wq[k];
  }
  detail::normalise(full);
  detail::normalise(half);
  detail::spin_times(w, half, wq);
  for (int k = 0; k < 4; k++) half[k] += 0.5 * half_dt * wq[k];
  detail::normalise(half);
  for (int k = 0; k < 4; k++) q[k] = 2.0 * half[k] - full[k];
  detail::normalise(q);
}

}    // namespace icedem

#endif
