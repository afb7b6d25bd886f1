/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: compute ice/beam/local, see compute_ice_beam_local.h
------------------------------------------------------------------------- */

#include "compute_ice_beam_local.h"

#include "bond_ice_beam.h"
#include "ice_compat.h"

#include "atom.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceBeamLocal::ComputeIceBeamLocal(LAMMPS *lmp, int &iarg, int narg, char **arg) :
    Compute(lmp, iarg, narg, arg)
{
  icedem_liggghts::require_si_units(lmp, "Compute ice/beam/local");
  if (iarg != narg)
    icedem_liggghts::fail(lmp, FLERR, "Compute ice/beam/local takes no arguments: compute ID group "
                          "ice/beam/local (got {} extra)", narg - iarg);
  local_flag = 1;
  size_local_cols = BondIceBeam::NLOCAL_OUT;
  size_local_rows = 0;
}

ComputeIceBeamLocal::~ComputeIceBeamLocal()
{
  memory->destroy(rows);
}

void ComputeIceBeamLocal::init()
{
  bond = force->bond ? dynamic_cast<BondIceBeam *>(force->bond) : nullptr;
  if (!bond) icedem_liggghts::fail(lmp, FLERR, "Compute ice/beam/local {} needs bond_style ice/beam", id);
}

void ComputeIceBeamLocal::compute_local()
{
  invoked_local = update->ntimestep;
  const int nb = neighbor->nbondlist;
  if (nb > maxrows) {
    maxrows = nb;
    memory->destroy(rows);
    memory->create(rows, maxrows, BondIceBeam::NLOCAL_OUT, "ice/beam/local:rows");
  }
  int **bl = neighbor->bondlist;
  const int *mask = atom->mask;
  int count = 0;
  for (int n = 0; n < nb; n++)
    if ((mask[bl[n][0]] & groupbit) && (mask[bl[n][1]] & groupbit) && bond->local_state(n, rows[count])) count++;
  size_local_rows = count;
  array_local = rows;
}

double ComputeIceBeamLocal::memory_usage()
{
  return static_cast<double>(maxrows) * BondIceBeam::NLOCAL_OUT * sizeof(double);
}
