/* ----------------------------------------------------------------------
   IceDEM: compute ice/timestep, see compute_ice_timestep.h
------------------------------------------------------------------------- */

#include "compute_ice_timestep.h"

#include "bond_ice_beam.h"
#include "fix_ice_buoyancy.h"
#include "ice_param.h"
#include "pair_ice_base.h"

#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
// the limit of a mode that is absent (no intact bond, no contact style, no floating particle)
constexpr double NO_LIMIT = 1e300;
enum Limit { BONDS, CONTACTS, HEAVE, NLIMITS };
}    // namespace

ComputeIceTimestep::ComputeIceTimestep(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  IceInput::require_si_units(lmp, "Compute ice/timestep");
  if (narg == 4 && strcmp(arg[3], "all") == 0)
    every_style = true;
  else if (narg != 3)
    error->all(FLERR,
               "Compute ice/timestep takes no argument but the keyword 'all': compute ID group ice/timestep "
               "[all] (got '{}')",
               arg[3]);
  scalar_flag = 1;
  extscalar = 0;
  if (every_style) {
    vector_flag = 1;
    size_vector = NLIMITS;
    extvector = 0;
    vector = new double[NLIMITS];
  }
}

ComputeIceTimestep::~ComputeIceTimestep()
{
  delete[] vector;
}

void ComputeIceTimestep::init()
{
  bond = force->bond ? dynamic_cast<BondIceBeam *>(force->bond) : nullptr;
  if (!every_style) {
    if (!bond) error->all(FLERR, "Compute ice/timestep {} needs bond_style ice/beam (or the keyword 'all')", id);
    return;
  }
  // pair_match looks inside pair_style hybrid too
  pairs.clear();
  for (const char *style : {"ice/contact", "ice/floe"})
    if (auto *p = dynamic_cast<PairIceBase *>(force->pair_match(style, 1))) pairs.push_back(p);
  floats.clear();
  for (auto *fix : modify->get_fix_by_style("^ice/buoyancy$"))
    if (auto *f = dynamic_cast<FixIceBuoyancy *>(fix)) floats.push_back(f);
}

void ComputeIceTimestep::compute_vector()
{
  invoked_vector = update->ntimestep;
  vector[BONDS] = bond ? bond->critical_timestep() : NO_LIMIT;
  vector[CONTACTS] = NO_LIMIT;
  for (auto *p : pairs) vector[CONTACTS] = std::min(vector[CONTACTS], p->critical_step());
  vector[HEAVE] = NO_LIMIT;
  for (auto *f : floats) vector[HEAVE] = std::min(vector[HEAVE], f->critical_heave_step());
}

double ComputeIceTimestep::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (!every_style) {
    scalar = bond->critical_timestep();
    return scalar;
  }
  compute_vector();
  scalar = *std::min_element(vector, vector + NLIMITS);
  return scalar;
}
