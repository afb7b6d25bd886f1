/* ----------------------------------------------------------------------
   IceDEM: bond_style ice/beam, the force loop: every intact bond through the
   core beam law, breaking, and the choice of the loop's instance at init.
   See bond_ice_beam.h and docs/bond_ice_beam.md.
------------------------------------------------------------------------- */

#include "bond_ice_beam.h"
#include "bond_ice_beam_kernel.h"

#include "fix_ice_energy.h"
#include "fix_ice_store.h"
#include "fix_ice_velocities.h"
#include "ice_dispatch.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::IceBeamKernel;
using icedem::Vec3;

/* ---------------------------------------------------------------------- */

void BondIceBeam::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  map_slots();

  if (need_check) {
    need_check = false;
    bigint nreset = slots.take_resets(), all_reset = 0;
    MPI_Allreduce(&nreset, &all_reset, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (all_reset > 0 && comm->me == 0)
      error->warning(FLERR,
                     "Bond style ice/beam: {} bond slots held the state of another bond (a bond list "
                     "reordered, e.g. by delete_bonds remove); those bonds took a new reference state",
                     all_reset);
  }
  if (dtcheck_flag && update->whichflag == 1 && update->dt != dt_checked) check_time_step();

  // the dashpots see atom->v and atom->omega, except at the setup of a run that continues the
  // last evaluation, where they see the velocities of that evaluation (fix_ice_velocities.h)
  vel = atom->v;
  omg = atom->omega;
  if (velocities && update->setupflag) velocities->setup_velocities(vel, omg);

  (this->*kernel[evflag ? 1 : 0])(eflag);
}

/* ----------------------------------------------------------------------
   the bond loop, one instantiation per (2D/3D, break, damping, energy/virial),
   each compiled twice: for the baseline x86-64 and for AVX2+FMA. The choice is
   made once in init_style (select_kernel), the same on every rank.
------------------------------------------------------------------------- */

#if defined(__GNUC__) && defined(__x86_64__)
#define ICEDEM_HAVE_AVX2_CLONE 1
#define ICEDEM_TARGET_AVX2 __attribute__((target("avx2,fma")))
#else
#define ICEDEM_HAVE_AVX2_CLONE 0
#define ICEDEM_TARGET_AVX2
#endif

template <int DIM3, int BREAK, int DAMP, int EVFLAG> void BondIceBeam::eval(int eflag)
{
  eval_body<DIM3, BREAK, DAMP, EVFLAG>(eflag);
}

template <int DIM3, int BREAK, int DAMP, int EVFLAG> ICEDEM_TARGET_AVX2 void BondIceBeam::eval_avx2(int eflag)
{
  eval_body<DIM3, BREAK, DAMP, EVFLAG>(eflag);
}

void BondIceBeam::select_kernel()
{
  // AVX2+FMA only where every rank has it: both owners of a bond must round alike
  int mine = 0;
#if ICEDEM_HAVE_AVX2_CLONE
  if (simd_flag) mine = (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) ? 1 : 0;
#endif
  int all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, world);
  const bool v = all != 0;
  const int choice = (dim3 << 3) | (break_flag << 2) | (damp_flag << 1) | (v ? 1 : 0);
  if (choice != last_choice && comm->me == 0)
    utils::logmesg(lmp, "Bond style ice/beam: {} loop, break {}, damping {}, {} build\n", dim3 ? "3D" : "2D",
                   break_flag ? "yes" : "no", damp_flag ? "on" : "off", v ? "AVX2+FMA" : "baseline");
  last_choice = choice;
  // [evflag]: the loop with and without energy and virial tallies
  for (int ev = 0; ev < 2; ev++)
    kernel[ev] = ice_dispatch<5>(choice * 2 + ev, [](auto I) {
      constexpr int b = decltype(I)::value;
      return ice_bit<1>(b) ? &BondIceBeam::eval_avx2<ice_bit<4>(b), ice_bit<3>(b), ice_bit<2>(b), ice_bit<0>(b)>
                           : &BondIceBeam::eval<ice_bit<4>(b), ice_bit<3>(b), ice_bit<2>(b), ice_bit<0>(b)>;
    });
}

// the rotation matrix of every owned and ghost atom of an intact bond, once per step (each atom
// has several bonds; most atoms of a scene may have none: frozen floes, loose rubble)
ICEDEM_HOT double **BondIceBeam::frame_matrices()
{
  double **quat = atom->quat;
  const int nall = atom->nlocal + atom->nghost;
  if (nall > maxrot) {
    maxrot = atom->nmax > nall ? atom->nmax : nall;
    memory->destroy(rotm);
    memory->create(rotm, maxrot, 9, "bond:rotm");
    rot_done.resize(maxrot);
  }
  std::fill(rot_done.begin(), rot_done.begin() + nall, 0);
  int **bl = neighbor->bondlist;
  const int nb = neighbor->nbondlist;
  for (int n = 0; n < nb; n++) {
    if (bl[n][2] <= 0) continue;
    for (int end = 0; end < 2; end++) {
      const int k = bl[n][end];
      if (rot_done[k]) continue;
      rot_done[k] = 1;
      const icedem::Rot3 r = icedem::rotation_matrix(icedem::quat_from_array(quat[k]));
      for (int c = 0; c < 9; c++) rotm[k][c] = r.m[c];
    }
  }
  return rotm;
}

// the elastic energy a breaking bond takes with it (compute ice/energy): its elastic loads alone,
// and their power at the half-step velocities
template <int DIM3, int BREAK>
ICEDEM_HOT void BondIceBeam::book_break_energy(const double *s, int a, int b, double **orient, bool iso)
{
  double **x = atom->x, **v = vel, **omega = omg;
  Eval el;
  evaluate<DIM3, 0, BREAK>(s, x[a], x[b], orient[a], orient[b], v[a], v[b], omega[a], omega[b], iso, el, true);
  double power = 0.0;
  for (int k = 0; k < 3; k++)
    power += el.f1[k] * (v[a][k] - v[b][k]) + el.tq1[k] * omega[a][k] + el.tq2[k] * omega[b][k];
  ledger->add(FixIceEnergy::BOND_BREAK, icedem::broken_bond_energy(el.energy, power, update->dt));
}

template <int DIM3, int BREAK, int DAMP, int EVFLAG>
ICEDEM_HOT void BondIceBeam::eval_body(int eflag)
{
  int **bl = neighbor->bondlist;
  const int nb = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  const tagint *tag = atom->tag;
  double **x = atom->x, **v = vel, **omega = omg, **quat = atom->quat;
  double **f = atom->f, **torque = atom->torque;
  double **vals = store->values;
  const int *slot = slots.slots();
  const int *kind = section_kind;
  double **orient = DIM3 ? frame_matrices() : quat;

  for (int n = 0; n < nb; n++) {
    const int type = bl[n][2];
    if (type <= 0) continue;
    const int i = bl[n][0], j = bl[n][1];
    const double *s = &vals[i][slot[n] * NV];
    const bool i_first = tag[i] < tag[j];
    const int a = i_first ? i : j, b = i_first ? j : i;
    const bool iso = DIM3 ? (iso_all || kind[type] != SECTION_RECT || sec_a[type] == sec_b[type]) : true;

    Eval e;
    evaluate<DIM3, DAMP, BREAK>(s, x[a], x[b], orient[a], orient[b], v[a], v[b], omega[a], omega[b], iso, e,
                                EVFLAG && eflag, DAMP && ledger);
    if (BREAK) {
      const double ratio = icedem::failure_ratio(e.stress, inv_sigma_t[type], inv_tau_s[type]);
      if (icedem::beam_breaks(ratio)) {
        // the elastic energy the bond takes with it, counted by the lower-ID atom's owner
        if (ledger && (j < nlocal || i_first)) book_break_energy<DIM3, BREAK>(s, a, b, orient, iso);
        break_bond(n, ratio);
        continue;
      }
    }

    // force on i (f1 acts on particle 1 = a)
    const double sgn = i_first ? 1.0 : -1.0;
    const double fi0 = sgn * e.f1[0], fi1 = sgn * e.f1[1], fi2 = sgn * e.f1[2];
    const double *tqi = i_first ? e.tq1 : e.tq2;
    const double *tqj = i_first ? e.tq2 : e.tq1;
    f[i][0] += fi0;
    f[i][1] += fi1;
    f[i][2] += fi2;
    for (int k = 0; k < 3; k++) torque[i][k] += tqi[k];
    if (newton_bond || j < nlocal) {
      f[j][0] -= fi0;
      f[j][1] -= fi1;
      f[j][2] -= fi2;
      for (int k = 0; k < 3; k++) torque[j][k] += tqj[k];
    }
    if (DAMP && ledger) {    // the dashpots' forces on owned atoms (compute ice/energy)
      ledger->add_work(FixIceEnergy::WORK_BOND, i, sgn * e.fd1, i_first ? e.tqd1 : e.tqd2);
      if (j < nlocal) ledger->add_work(FixIceEnergy::WORK_BOND, j, -sgn * e.fd1, i_first ? e.tqd2 : e.tqd1);
    }
    if (EVFLAG)
      ev_tally_xyz(i, j, nlocal, newton_bond, e.energy, fi0, fi1, fi2, x[i][0] - x[j][0], x[i][1] - x[j][1],
                   x[i][2] - x[j][2]);
  }
}
