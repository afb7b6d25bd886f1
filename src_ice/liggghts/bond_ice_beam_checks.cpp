/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: bond_style ice/beam, its set-up checks: orientation integrator, ghost cutoff, time step (see bond_ice_beam.h).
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

/* ----------------------------------------------------------------------
   every bonded particle a time integrator moves must be turned by fix
   ice/orient, or its bonds would resist no rotation (the LAMMPS adapter
   asks the same of fix nve/bpm/sphere)
------------------------------------------------------------------------- */

void BondIceBeam::check_orientation_integration()
{
  int moved = 0;
  for (int k = 0; k < modify->nfix; k++)
    if (modify->fix[k]->time_integrate) moved |= modify->fix[k]->groupbit;
  const int turned = orient->groupbit;
  const int *mask = atom->mask;
  bigint nbad = 0;
  int first = MAXTAGINT;
  std::vector<char> counted(atom->nlocal, 0);    // each particle once
  auto check = [&](int i) {
    if (!(mask[i] & moved) || (mask[i] & turned) || counted[i]) return;
    counted[i] = 1;
    nbad++;
    if (atom->tag[i] < first) first = atom->tag[i];
  };
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      check(i);
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j >= 0 && j < atom->nlocal) check(j);
    }
  bigint nbad_all = 0;
  MPI_Allreduce(&nbad, &nbad_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nbad_all == 0) return;
  int first_all = 0;
  MPI_Allreduce(&first, &first_all, 1, MPI_INT, MPI_MIN, world);
  fail(lmp, FLERR, "{}: {} bonded particle(s) (e.g. atom {}) are moved by a time integrator but not turned by "
       "fix {} {}, so their bonds would resist no rotation; put them in its group", STYLE,
       static_cast<long long>(nbad_all), first_all, orient->id, FixIceOrient::STYLE);
}

/* ----------------------------------------------------------------------
   LIGGGHTS 3.8 sizes the ghost shell by the neighbour cutoff alone (current
   LAMMPS adds the bond length): a bond longer than it loses its partner once
   the two owners are on different ranks ("Bond atoms missing"). Checked at
   every setup, collectively.
------------------------------------------------------------------------- */

void BondIceBeam::check_ghost_cutoff()
{
  const double longest = 1.5 * equilibrium_distance(0);
  double cut = std::fmin(comm->cutghost[0], comm->cutghost[1]);
  if (dim3) cut = std::fmin(cut, comm->cutghost[2]);
  if (comm->nprocs > 1 && longest > cut)
    fail(lmp, FLERR, "{}: the longest bond ({:.6g}) is longer than the ghost cutoff ({:.6g}), so a bond between "
         "two ranks would lose its partner; LIGGGHTS does not extend the cutoff for bonds: add 'communicate single "
         "vel yes cutoff {:.6g}' (1.5 times the longest bond)", STYLE, longest, cut, 1.5 * longest);
}

void BondIceBeam::check_time_step()
{
  const double dtc = critical_timestep();
  if (update->dt > dtc)
    fail(lmp, FLERR, "{}: timestep {:.10g} exceeds the critical time step {:.10g} (ratio {:.4f}) of the bonded "
         "lattice (2/omega_max over axial, shear, bending and torsion modes); reduce the timestep or use "
         "'bond_style ice/beam dtcheck no'", STYLE, update->dt, dtc, update->dt / dtc);
  dt_checked = update->dt;
}

// 2/sqrt(max over atoms of the sum over its bonds of omega^2) (core/beam.h bond_omega2). Collective.
double BondIceBeam::critical_timestep()
{
  if (!store) fail(lmp, FLERR, "{}: critical time step needs a run or 'run 0' first", STYLE);
  map_slots();
  double mine[2], all[2] = {0.0, 0.0};
  slots.step_bounds(bonds(), atom->nlocal + atom->nghost, dt_inertia_factor, dim3 != 0, mine);
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_MAX, world);
  return all[0] > 0.0 ? icedem::critical_step(all[0], all[1]) : NO_BONDS_DT;
}
