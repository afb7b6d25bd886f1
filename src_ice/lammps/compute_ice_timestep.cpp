/* ----------------------------------------------------------------------
   IceDEM: compute ice/timestep, see compute_ice_timestep.h
------------------------------------------------------------------------- */

#include "compute_ice_timestep.h"

#include "bond_ice_beam.h"
#include "ice_param.h"

#include "error.h"
#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceTimestep::ComputeIceTimestep(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  IceInput::require_si_units(lmp, "Compute ice/timestep");
  if (narg != 3)
    error->all(FLERR, "Compute ice/timestep takes no arguments: compute ID group ice/timestep (got {} extra)",
               narg - 3);
  scalar_flag = 1;
  extscalar = 0;
}

void ComputeIceTimestep::init()
{
  bond = force->bond ? dynamic_cast<BondIceBeam *>(force->bond) : nullptr;
  if (!bond) error->all(FLERR, "Compute ice/timestep {} needs bond_style ice/beam", id);
}

double ComputeIceTimestep::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  scalar = bond->critical_timestep();
  return scalar;
}
