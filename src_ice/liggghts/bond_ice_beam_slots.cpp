/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: bond_style ice/beam, the engine side of the per-bond
   slot state (lammps/ice_beam_slot_state.h): its view of the atoms, mapping,
   breaking (and telling the listeners), local output (see bond_ice_beam.h).
------------------------------------------------------------------------- */

#include "bond_ice_beam.h"

#include "fix_ice_beam_breaks.h"
#include "fix_ice_orient.h"
#include "fix_ice_store.h"
#include "fix_ice_velocities.h"
#include "ice_compat.h"
#include "ice_private_access.h"
#include "lammps/bond_ice_beam_kernel.h"

#include "core/beam_stability.h"
#include "core/timestep.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using icedem::Vec3;
using icedem_liggghts::fail;
using icedem_liggghts::fail_one;

// the slot state's view of this rank's atoms, bond list and store
IceBeamBonds<int> BondIceBeam::bonds() const
{
  return {atom->nlocal,   atom->tag,       atom->x,         orient->quat(),     atom->radius, atom->rmass,
          atom->num_bond, atom->bond_atom, atom->bond_type, neighbor->bondlist, neighbor->nbondlist,
          store->values};
}

// map every bondlist entry to its slot if the bond list changed; new bonds take their reference state
void BondIceBeam::map_slots()
{
  if (!slots.stale(neighbor->ago, neighbor->lastcall, neighbor->nbondlist)) return;
  const IceBeamLaws law{E, nu, zeta, sec_a, sec_b, section_kind, timoshenko_flag != 0, dim3 != 0,
                        inertia_factor, {up[0], up[1], up[2]}};
  const IceBeamFault fault = slots.map(bonds(), law, neighbor->lastcall, refresh_constants);
  if (fault) fail_one(lmp, FLERR, "{}: {}", STYLE, fault.message());
  refresh_constants = false;
}

// bond type 0 in the bondlist and in both owned atoms' lists; each break told once to the listeners
void BondIceBeam::break_bond(int n, double ratio)
{
  const int i = neighbor->bondlist[n][0], j = neighbor->bondlist[n][1];
  slots.mark_broken(bonds(), n);
  const int *tag = atom->tag;
  if (!breaks.empty() && (j < atom->nlocal || tag[i] < tag[j])) {
    double **x = atom->x;
    const double mid[3] = {0.5 * (x[i][0] + x[j][0]), 0.5 * (x[i][1] + x[j][1]), 0.5 * (x[i][2] + x[j][2])};
    for (auto *b : breaks) b->record(std::fmin(tag[i], tag[j]), std::fmax(tag[i], tag[j]), mid, ratio);
  }
}

int BondIceBeam::nbroken_local()
{
  return IceBeamSlotState<int>::count_broken(bonds());
}

// one row of compute ice/beam/local; each bond counted once over all ranks
int BondIceBeam::local_state(int n, double *out)
{
  map_slots();
  int **bl = neighbor->bondlist;
  const int type = bl[n][2], i = bl[n][0], j = bl[n][1];
  const int *tag = atom->tag;
  if (type <= 0 || !(j < atom->nlocal || tag[i] < tag[j])) return 0;
  const double *s = slots.state(bonds(), n);
  if (s[R0] == 0.0) return 0;
  const int a = tag[i] < tag[j] ? i : j, b = (a == i) ? j : i;
  double **x = atom->x, **v = atom->v, **omega = atom->omega, **quat = orient->quat();
  const bool iso = section_kind[type] != SECTION_RECT || sec_a[type] == sec_b[type];
  IceBeamKernel::Eval e;
  if (dim3) {
    const icedem::Rot3 ra = icedem::rotation_matrix(icedem::quat_from_array(quat[a]));
    const icedem::Rot3 rb = icedem::rotation_matrix(icedem::quat_from_array(quat[b]));
    // without damping the ghosts' velocities need not be current: evaluate elastically
    if (damp_flag) IceBeamKernel::evaluate<1, 1, 1>(s, x[a], x[b], ra.m, rb.m, v[a], v[b], omega[a], omega[b], iso, e, false);
    else IceBeamKernel::evaluate<1, 0, 1>(s, x[a], x[b], ra.m, rb.m, v[a], v[b], omega[a], omega[b], iso, e, false);
  } else {
    if (damp_flag) IceBeamKernel::evaluate<0, 1, 1>(s, x[a], x[b], quat[a], quat[b], v[a], v[b], omega[a], omega[b], iso, e, false);
    else IceBeamKernel::evaluate<0, 0, 1>(s, x[a], x[b], quat[a], quat[b], v[a], v[b], omega[a], omega[b], iso, e, false);
  }
  const double row[NLOCAL_OUT] = {static_cast<double>(tag[a]), static_cast<double>(tag[b]),
                                  icedem::failure_ratio(e.stress, 1.0 / sigma_t[type], 1.0 / tau_s[type]),
                                  e.N, e.stress.Mmax, e.stress.V, e.T};
  std::memcpy(out, row, sizeof(row));
  return 1;
}
