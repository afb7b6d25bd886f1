/* ----------------------------------------------------------------------
   IceDEM: the base of the water fixes, see fix_ice_water.h
------------------------------------------------------------------------- */

#include "fix_ice_water.h"

#include "ice_cite.h"

#include "atom.h"
#include "domain.h"
#include "error.h"

#include <string>

using namespace LAMMPS_NS;

FixIceWater::FixIceWater(LAMMPS *lmp, int narg, char **arg, const char *style_name, int nfixed,
                         const char *usage, int level_arg) :
    Fix(lmp, narg, arg), style(style_name)
{
  IceInput::require_si_units(lmp, style);
  IceCite::add(lmp, IceCite::WATER);
  if (narg < nfixed)
    error->all(FLERR, "{}: missing argument(s); expected '{}', got {} argument(s) after the style",
               style, usage, narg - 3);
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "{} requires per-atom radius and mass (atom_style sphere or bpm/sphere); "
               "atom style {} has none", style, atom->atom_style);
  dimension = domain->dimension;
  axis = dimension == 3 ? 2 : 1;
  rho_w.parse(lmp, style, "water density rho_w (arg 4)", arg[3], IceParam::POSITIVE);
  level.parse(lmp, style, fmt::format("water level (arg {})", level_arg + 1), arg[level_arg]);
}

void FixIceWater::need_values(int narg, char **arg, int iarg, int n, const char *what) const
{
  if (iarg + n >= narg)
    error->all(FLERR, "{}: keyword {} needs {} value(s) ({}), got {}", style, arg[iarg], n, what,
               narg - iarg - 1);
}

int FixIceWater::parse_water_keyword(int narg, char **arg, int iarg)
{
  const std::string key = arg[iarg];
  if (key == "axis") {
    need_values(narg, arg, iarg, 1, "y or z");
    const std::string a = arg[iarg + 1];
    if (a == "z" && dimension == 2)
      error->all(FLERR, "{}: axis z is not allowed in a 2d simulation (the vertical is y)", style);
    if (a == "y") axis = 1;
    else if (a == "z") axis = 2;
    else error->all(FLERR, "{}: axis must be y or z, got '{}'", style, a);
    return iarg + 2;
  }
  if (key == "shape") return shape.parse(lmp, style, narg, arg, iarg);
  return iarg;
}
