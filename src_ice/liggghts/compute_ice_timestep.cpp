/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: compute ice/timestep, see compute_ice_timestep.h
------------------------------------------------------------------------- */

#include "compute_ice_timestep.h"

#include "bond_ice_beam.h"
#include "ice_compat.h"

#include "force.h"
#include "update.h"

using namespace LAMMPS_NS;

ComputeIceTimestep::ComputeIceTimestep(LAMMPS *lmp, int &iarg, int narg, char **arg) :
    Compute(lmp, iarg, narg, arg)
{
  icedem_liggghts::require_si_units(lmp, "Compute ice/timestep");
  if (iarg != narg)
    icedem_liggghts::fail(lmp, FLERR, "Compute ice/timestep takes no arguments: compute ID group ice/timestep "
                          "(got {} extra)", narg - iarg);
  scalar_flag = 1;
  extscalar = 0;
}

void ComputeIceTimestep::init()
{
  bond = force->bond ? dynamic_cast<BondIceBeam *>(force->bond) : nullptr;
  if (!bond) icedem_liggghts::fail(lmp, FLERR, "Compute ice/timestep {} needs bond_style ice/beam", id);
}

double ComputeIceTimestep::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  scalar = bond->critical_timestep();
  return scalar;
}
