/* ----------------------------------------------------------------------
   IceDEM: compute ice/energy, see compute_ice_energy.h
------------------------------------------------------------------------- */

#include "compute_ice_energy.h"

#include "fix_ice_energy.h"
#include "ice_param.h"

#include "error.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceEnergy::ComputeIceEnergy(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  IceInput::require_si_units(lmp, "Compute ice/energy");
  if (narg != 3)
    error->all(FLERR, "Compute ice/energy takes no arguments: compute ID all ice/energy (got {} extra)",
               narg - 3);
  if (igroup != 0)
    error->all(FLERR, "Compute ice/energy: the group must be 'all' (every interaction's dissipation is "
               "counted), got '{}'", arg[1]);
  static_assert(FixIceEnergy::NTERM + 1 == NVALUES, "one value per term, and the total");
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 1;
  vector = new double[NVALUES];
  ledger = FixIceEnergy::use(lmp);
}

ComputeIceEnergy::~ComputeIceEnergy()
{
  delete[] vector;
}

void ComputeIceEnergy::init()
{
  ledger = FixIceEnergy::use(lmp);
}

void ComputeIceEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  MPI_Allreduce(ledger->rank_sums(), vector, FixIceEnergy::NTERM, MPI_DOUBLE, MPI_SUM, world);
  vector[NVALUES - 1] = 0.0;
  for (int t = 0; t < FixIceEnergy::NTERM; t++) vector[NVALUES - 1] += vector[t];
}
