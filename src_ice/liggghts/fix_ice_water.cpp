/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: the base of the water fixes, see fix_ice_water.h
------------------------------------------------------------------------- */

#include "fix_ice_water.h"

#include "atom.h"
#include "domain.h"
#include "update.h"

#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace icedem_liggghts;

FixIceWater::FixIceWater(LAMMPS *lmp, int narg, char **arg, const char *style_name, int nfixed,
                         const char *usage, int level_arg) :
    Fix(lmp, narg, arg), ice_style(style_name)
{
  require_si_units(lmp, ice_style);
  if (narg < nfixed)
    fail(lmp, FLERR, "{}: missing argument(s); expected '{}', got {} argument(s) after the style", ice_style,
         usage, narg - 3);
  if (!atom->radius_flag || !atom->rmass_flag)
    fail(lmp, FLERR, "{} requires per-atom radius and mass (atom_style sphere); atom style {} has none",
         ice_style, atom->atom_style);
  dimension = domain->dimension;
  axis = dimension == 3 ? 2 : 1;
  rho_w.parse(lmp, ice_style, "water density rho_w (arg 4)", arg[3], IceParam::POSITIVE);
  level.parse(lmp, ice_style, format("water level (arg {})", level_arg + 1), arg[level_arg]);
}

void FixIceWater::need_values(int narg, char **arg, int iarg, int n, const char *what) const
{
  if (iarg + n >= narg)
    fail(lmp, FLERR, "{}: keyword {} needs {} value(s) ({}), got {}", ice_style, arg[iarg], n, what,
         narg - iarg - 1);
}

void FixIceWater::refuse_respa() const
{
  if (update->integrate_style && std::strncmp(update->integrate_style, "respa", 5) == 0)
    fail(lmp, FLERR, "{} does not support run_style respa", ice_style);
}

int FixIceWater::parse_water_keyword(int narg, char **arg, int iarg)
{
  const std::string key = arg[iarg];
  if (key == "axis") {
    need_values(narg, arg, iarg, 1, "y or z");
    const std::string a = arg[iarg + 1];
    if (a == "z" && dimension == 2)
      fail(lmp, FLERR, "{}: axis z is not allowed in a 2d simulation (the vertical is y)", ice_style);
    if (a == "y") axis = 1;
    else if (a == "z") axis = 2;
    else fail(lmp, FLERR, "{}: axis must be y or z, got '{}'", ice_style, a);
    return iarg + 2;
  }
  if (key == "shape") return shape.parse(lmp, ice_style, narg, arg, iarg);
  return iarg;
}
