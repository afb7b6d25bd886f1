/* ----------------------------------------------------------------------
   IceDEM: fix ice/beam/breaks, see fix_ice_beam_breaks.h
------------------------------------------------------------------------- */

#include "fix_ice_beam_breaks.h"

#include "ice_param.h"

#include "bond.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

FixIceBeamBreaks::FixIceBeamBreaks(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  IceInput::require_si_units(lmp, "Fix ice/beam/breaks");
  if (narg != 3)
    error->all(FLERR, "Fix ice/beam/breaks takes no arguments: fix ID group ice/beam/breaks (got {} extra)",
               narg - 3);
  scalar_flag = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = 2;
  extvector = 0;
  global_freq = 1;
  local_flag = 1;
  size_local_cols = NCOLS;
  size_local_rows = 0;
  local_freq = 1;
  array_local = nullptr;
}

FixIceBeamBreaks::~FixIceBeamBreaks()
{
  memory->destroy(events);
}

int FixIceBeamBreaks::setmask()
{
  return 0;
}

void FixIceBeamBreaks::init()
{
  if (!force->bond || !dynamic_cast<IceBreakSource *>(force->bond))
    error->all(FLERR, "Fix ice/beam/breaks {} needs bond_style ice/beam", id);
}

void FixIceBeamBreaks::record(double tag1, double tag2, const double *x, double ratio)
{
  if (nevents == maxevents) {
    maxevents += 1024;
    memory->grow(events, maxevents, NCOLS, "ice/beam/breaks:events");
  }
  double *row = events[nevents++];
  row[0] = tag1;
  row[1] = tag2;
  row[2] = static_cast<double>(update->ntimestep);
  row[3] = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  row[4] = x[0];
  row[5] = x[1];
  row[6] = x[2];
  row[7] = ratio;
  array_local = events;
  size_local_rows = nevents;
  if (update->ntimestep != last_step) {
    last_step = update->ntimestep;
    nlast = 0;
  }
  nlast++;
}

double FixIceBeamBreaks::compute_scalar()
{
  auto bond = force->bond ? dynamic_cast<IceBreakSource *>(force->bond) : nullptr;
  double mine = bond ? bond->nbroken_local() : 0.0, all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double FixIceBeamBreaks::compute_vector(int n)
{
  double mine = 0.0, all = 0.0;
  if (n == 0) mine = nevents;
  else mine = (last_step == update->ntimestep) ? nlast : 0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double FixIceBeamBreaks::memory_usage()
{
  return static_cast<double>(maxevents) * NCOLS * sizeof(double);
}
