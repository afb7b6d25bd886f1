/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: bond_style ice/beam, internal: one bond evaluated from its slot
   state (ice_beam_slot.h) through the core beam laws.
   Used by the force loop (bond_ice_beam_kernel.cpp), the per-bond output
   (bond_ice_beam_slots.cpp) and the slot state's step bounds
   (ice_beam_slot_state.h), in both engines; not a public header.
------------------------------------------------------------------------- */

#ifndef ICEDEM_BOND_ICE_BEAM_KERNEL_H
#define ICEDEM_BOND_ICE_BEAM_KERNEL_H

#include "core/beam.h"
#include "ice_beam_slot.h"

namespace LAMMPS_NS {
namespace IceBeamKernel {

using icedem::Vec3;

inline icedem::BeamStiffness stiffness_of(const double *s)
{
  return {s[IceBeamSlot::KA], s[IceBeamSlot::KT], s[IceBeamSlot::KDH], s[IceBeamSlot::KOH],
          s[IceBeamSlot::KDW], s[IceBeamSlot::KOW]};
}

inline icedem::StressFactors factors_of(const double *s)
{
  return {s[IceBeamSlot::FA], s[IceBeamSlot::FH], s[IceBeamSlot::FW], s[IceBeamSlot::FS],
          s[IceBeamSlot::FT]};
}

inline icedem::BeamDamping damping_of(const double *s)
{
  return {s[IceBeamSlot::CA], s[IceBeamSlot::CS], s[IceBeamSlot::CR], s[IceBeamSlot::CT]};
}

// Result of evaluating one bond: generalised loads and, for the failure check, the stresses.
struct Eval {
  double N = 0.0, T = 0.0, energy = 0.0;
  icedem::BeamStress stress;                            // sigma, tau, largest end moment, shear force
  double f1[3] = {0.0, 0.0, 0.0};                       // force on particle 1 (lower tag)
  double tq1[3] = {0.0, 0.0, 0.0}, tq2[3] = {0.0, 0.0, 0.0};
  // with want_damping: the damping loads' share of the force on 1 and of the torques
  // (compute ice/energy, docs/compute_ice_energy.md)
  Vec3 fd1, tqd1, tqd2;
};

/* ----------------------------------------------------------------------
   one bond: particle 1 = lower tag. Fills loads, stresses, force on 1 and torques.
------------------------------------------------------------------------- */


template <int DIM3, int DAMP, int STRESS>
ICEDEM_HOT void evaluate(const double *s, const double *x1, const double *x2, const double *q1, const double *q2,
                     const double *v1, const double *v2, const double *w1, const double *w2, bool iso,
                     Eval &out, bool want_energy, bool want_damping = false)
{
  const double L0 = s[IceBeamSlot::R0];
  const icedem::BeamStiffness k = stiffness_of(s);
  if (DIM3) {
    const Vec3 del{x2[0] - x1[0], x2[1] - x1[1], x2[2] - x1[2]};
    // 3D: q1, q2 point at the particles' rotation matrices (row-major 3x3, rotation_matrix())
    const icedem::Rot3 &ra = *reinterpret_cast<const icedem::Rot3 *>(q1);
    const icedem::Rot3 &rb = *reinterpret_cast<const icedem::Rot3 *>(q2);
    const Vec3 a1 = icedem::apply(ra, s + IceBeamSlot::D1);
    const Vec3 b1 = icedem::apply(ra, s + IceBeamSlot::P1);
    const Vec3 a2 = icedem::apply(rb, s + IceBeamSlot::D2);
    const Vec3 b2 = icedem::apply(rb, s + IceBeamSlot::P2);
    const icedem::BeamKinematics3 kin = icedem::beam_kinematics_3d(del, a1, a2, b1, b2, L0);
    icedem::BeamRates3 rates;
    icedem::BeamDamping c;
    if (DAMP) {
      c = damping_of(s);
      const Vec3 v{v2[0] - v1[0], v2[1] - v1[1], v2[2] - v1[2]};
      rates = icedem::beam_rates_3d(kin, v, icedem::from_array(w1), icedem::from_array(w2));
    }
    const icedem::BeamLoads3 l = icedem::beam_loads_3d(kin, rates, k, c, L0, iso);
    out.N = l.N;
    out.T = l.T;
    if (STRESS) out.stress = icedem::beam_stress_3d(l, kin.b1, kin.invL, factors_of(s), iso);
    const icedem::BeamAction3 act = icedem::beam_action_3d(kin, l);
    out.f1[0] = act.F1.x, out.f1[1] = act.F1.y, out.f1[2] = act.F1.z;
    out.tq1[0] = act.tq1.x, out.tq1[1] = act.tq1.y, out.tq1[2] = act.tq1.z;
    out.tq2[0] = act.tq2.x, out.tq2[1] = act.tq2.y, out.tq2[2] = act.tq2.z;
    if (want_energy) out.energy = icedem::beam_energy_3d(kin, k, iso);
    if (DAMP && want_damping) {
      const icedem::BeamAction3 d = icedem::beam_action_3d(kin, icedem::as_loads(icedem::beam_damping_loads_3d(rates, c, L0)));
      out.fd1 = d.F1;
      out.tqd1 = d.tq1;
      out.tqd2 = d.tq2;
    }
  } else {
    const double dx = x2[0] - x1[0], dy = x2[1] - x1[1];
    double a1x, a1y, a2x, a2y;
    icedem::rotate_2d(q1, s[IceBeamSlot::D1], s[IceBeamSlot::D1 + 1], a1x, a1y);
    icedem::rotate_2d(q2, s[IceBeamSlot::D2], s[IceBeamSlot::D2 + 1], a2x, a2y);
    const icedem::BeamKinematics2 kin = icedem::beam_kinematics_2d(dx, dy, a1x, a1y, a2x, a2y, L0);
    icedem::BeamDamping c;
    double vx = 0.0, vy = 0.0, om1 = 0.0, om2 = 0.0;
    if (DAMP) {
      c = damping_of(s);
      vx = v2[0] - v1[0];
      vy = v2[1] - v1[1];
      om1 = w1[2];
      om2 = w2[2];
    }
    const icedem::BeamLoads2 l = icedem::beam_loads_2d(kin, vx, vy, om1, om2, k, c, L0);
    out.N = l.N;
    if (STRESS) out.stress = icedem::beam_stress_2d(l, kin.invL, factors_of(s));
    icedem::beam_action_2d(kin, l, out.f1[0], out.f1[1]);
    out.f1[2] = 0.0;
    out.tq1[0] = out.tq1[1] = out.tq2[0] = out.tq2[1] = 0.0;
    out.tq1[2] = -l.M1;
    out.tq2[2] = -l.M2;
    if (want_energy) out.energy = icedem::beam_energy_2d(kin, k);
    if (DAMP && want_damping) {
      const icedem::BeamLoads2 d = icedem::as_loads(icedem::beam_damping_loads_2d(kin, vx, vy, om1, om2, c, L0));
      icedem::beam_action_2d(kin, d, out.fd1.x, out.fd1.y);
      out.tqd1.z = -d.M1;
      out.tqd2.z = -d.M2;
    }
  }
}

}    // namespace IceBeamKernel
}    // namespace LAMMPS_NS

#endif
