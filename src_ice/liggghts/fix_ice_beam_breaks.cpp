/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: fix ice/beam/breaks, see fix_ice_beam_breaks.h
------------------------------------------------------------------------- */

#include "fix_ice_beam_breaks.h"

#include "ice_compat.h"

#include "bond.h"
#include "force.h"
#include "memory.h"
#include "update.h"

using namespace LAMMPS_NS;

FixIceBeamBreaks::FixIceBeamBreaks(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
  icedem_liggghts::require_si_units(lmp, "Fix ice/beam/breaks");
  if (narg != 3)
    icedem_liggghts::fail(lmp, FLERR, "Fix ice/beam/breaks takes no arguments: fix ID group ice/beam/breaks "
                          "(got {} extra)", narg - 3);
  scalar_flag = vector_flag = local_flag = 1;
  extscalar = extvector = 0;
  size_vector = 2;
  global_freq = local_freq = 1;
  size_local_cols = NCOLS;
  size_local_rows = 0;
  array_local = nullptr;
}

FixIceBeamBreaks::~FixIceBeamBreaks()
{
  memory->destroy(events);
}

void FixIceBeamBreaks::init()
{
  if (!force->bond || !dynamic_cast<IceBreakSource *>(force->bond))
    icedem_liggghts::fail(lmp, FLERR, "Fix ice/beam/breaks {} needs bond_style ice/beam", id);
}

void FixIceBeamBreaks::record(double tag1, double tag2, const double *x, double ratio)
{
  if (nevents == maxevents) {
    maxevents += 1024;
    memory->grow(events, maxevents, NCOLS, "ice/beam/breaks:events");
  }
  const double row[NCOLS] = {tag1, tag2, static_cast<double>(update->ntimestep), update->get_cur_time(),
                             x[0], x[1], x[2], ratio};
  for (int c = 0; c < NCOLS; c++) events[nevents][c] = row[c];
  nevents++;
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
  auto *bond = force->bond ? dynamic_cast<IceBreakSource *>(force->bond) : nullptr;
  double mine = bond ? bond->nbroken_local() : 0.0, all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double FixIceBeamBreaks::compute_vector(int n)
{
  double mine = n == 0 ? nevents : (last_step == update->ntimestep ? nlast : 0), all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double FixIceBeamBreaks::memory_usage()
{
  return static_cast<double>(maxevents) * NCOLS * sizeof(double);
}
