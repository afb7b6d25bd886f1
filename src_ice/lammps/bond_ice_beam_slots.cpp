/* ----------------------------------------------------------------------
   IceDEM: bond_style ice/beam, the engine side of the per-bond slot state
   (ice_beam_slot_state.h): its view of the atoms, mapping when the bond list
   changed, breaking a bond (and telling the listeners), and the per-bond output.
   See docs/design.md ("The state stores").
------------------------------------------------------------------------- */

#include "bond_ice_beam.h"
#include "bond_ice_beam_kernel.h"

#include "fix_ice_store.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::IceBeamKernel;
using icedem::Vec3;

/* ----------------------------------------------------------------------
   the slot state's view of this rank's atoms, bond list and store
------------------------------------------------------------------------- */

IceBeamBonds<tagint> BondIceBeam::bonds() const
{
  return {atom->nlocal, atom->tag,     atom->x,         atom->quat,          atom->radius,
          atom->rmass,  atom->num_bond, atom->bond_atom, atom->bond_type,     neighbor->bondlist,
          neighbor->nbondlist, store->values};
}

/* ----------------------------------------------------------------------
   map every bondlist entry to its slot if the bond list changed since the
   last map; new bonds take their reference state
------------------------------------------------------------------------- */

void BondIceBeam::map_slots()
{
  if (!slots.stale(neighbor->ago, neighbor->lastcall, neighbor->nbondlist)) return;
  const IceBeamLaws law{E, nu, zeta, sec_a, sec_b, section_kind, timoshenko_flag != 0, dim3 != 0,
                        inertia_factor, {up[0], up[1], up[2]}};
  const IceBeamFault fault = slots.map(bonds(), law, neighbor->lastcall, refresh_constants);
  if (fault) error->one(FLERR, "Bond style ice/beam: {}", fault.message());
  refresh_constants = false;
}

/* ----------------------------------------------------------------------
   break bondlist entry n: bond type 0 in both owned atoms' lists and in the bondlist
------------------------------------------------------------------------- */

void BondIceBeam::break_bond(int n, double ratio)
{
  const int i = neighbor->bondlist[n][0], j = neighbor->bondlist[n][1];
  const tagint *tag = atom->tag;
  slots.mark_broken(bonds(), n);
  if (!breaks.empty() && (j < atom->nlocal || tag[i] < tag[j])) {
    double **x = atom->x;
    const double mid[3] = {0.5 * (x[i][0] + x[j][0]), 0.5 * (x[i][1] + x[j][1]), 0.5 * (x[i][2] + x[j][2])};
    const tagint t1 = tag[i] < tag[j] ? tag[i] : tag[j];
    const tagint t2 = tag[i] < tag[j] ? tag[j] : tag[i];
    for (auto *b : breaks) b->record(static_cast<double>(t1), static_cast<double>(t2), mid, ratio);
  }
}

/* ----------------------------------------------------------------------
   number of broken bonds held by local atoms, each counted at its lower tag
------------------------------------------------------------------------- */

int BondIceBeam::nbroken_local()
{
  return IceBeamSlotState<tagint>::count_broken(bonds());
}

/* ----------------------------------------------------------------------
   state of bondlist entry n for compute ice/beam/local; returns 1 if this
   rank counts the bond (each bond once over all ranks), else 0
------------------------------------------------------------------------- */

int BondIceBeam::local_state(int n, double *out)
{
  map_slots();
  int **bl = neighbor->bondlist;
  const int type = bl[n][2];
  if (type <= 0) return 0;
  const int i = bl[n][0], j = bl[n][1];
  const tagint *tag = atom->tag;
  if (!(j < atom->nlocal || tag[i] < tag[j])) return 0;
  const double *s = slots.state(bonds(), n);
  if (s[R0] == 0.0) return 0;
  const int a = tag[i] < tag[j] ? i : j, b = (a == i) ? j : i;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **quat = atom->quat;
  const bool iso = section_kind[type] != SECTION_RECT || sec_a[type] == sec_b[type];
  Eval e;
  const icedem::Rot3 ra = icedem::rotation_matrix(icedem::quat_from_array(quat[a]));
  const icedem::Rot3 rb = icedem::rotation_matrix(icedem::quat_from_array(quat[b]));
  if (dim3) {
    // without damping the velocities need not be current on ghosts: evaluate elastically
    if (damp_flag)
      evaluate<1, 1, 1>(s, x[a], x[b], ra.m, rb.m, v[a], v[b], omega[a], omega[b], iso, e, false);
    else
      evaluate<1, 0, 1>(s, x[a], x[b], ra.m, rb.m, v[a], v[b], omega[a], omega[b], iso, e, false);
  } else {
    if (damp_flag)
      evaluate<0, 1, 1>(s, x[a], x[b], quat[a], quat[b], v[a], v[b], omega[a], omega[b], iso, e, false);
    else
      evaluate<0, 0, 1>(s, x[a], x[b], quat[a], quat[b], v[a], v[b], omega[a], omega[b], iso, e, false);
  }
  out[0] = static_cast<double>(tag[a]);
  out[1] = static_cast<double>(tag[b]);
  out[2] = icedem::failure_ratio(e.stress, inv_sigma_t[type], inv_tau_s[type]);
  out[3] = e.N;
  out[4] = e.stress.Mmax;
  out[5] = e.stress.V;
  out[6] = e.T;
  return 1;
}
