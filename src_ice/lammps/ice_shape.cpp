/* ----------------------------------------------------------------------
   IceDEM: IceShape, see ice_shape.h
------------------------------------------------------------------------- */

#include "ice_shape.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

using namespace LAMMPS_NS;

int IceShape::parse(LAMMPS *lmp, const std::string &style, int narg, char **arg, int iarg)
{
  static const char *const expected = "'sphere' or 'column H rho_i'";
  if (iarg + 1 >= narg)
    lmp->error->all(FLERR, "{}: keyword shape needs a value: {}", style, expected);
  const std::string kind = arg[iarg + 1];
  if (kind == "sphere") {
    type = SPHERE;
    return iarg + 2;
  }
  if (kind != "column")
    lmp->error->all(FLERR, "{}: unknown shape '{}'; expected {}", style, kind, expected);
  if (iarg + 3 >= narg)
    lmp->error->all(FLERR, "{}: shape column needs 2 values (H rho_i), got {}", style, narg - iarg - 2);
  type = COLUMN;
  column_height.parse(lmp, style, "column height H (keyword shape)", arg[iarg + 2], IceParam::POSITIVE);
  column_rho.parse(lmp, style, "column ice density rho_i (keyword shape)", arg[iarg + 3], IceParam::POSITIVE);
  return iarg + 4;
}

void IceShape::init(LAMMPS *lmp)
{
  if (type != COLUMN) return;
  column_height.init(lmp);
  column_rho.init(lmp);
}

bool IceShape::same_as(LAMMPS *lmp, const IceShape &other) const
{
  if (type != other.type) return false;
  if (type != COLUMN) return true;
  return height(lmp) == other.height(lmp) && rho_ice(lmp) == other.rho_ice(lmp);
}

std::string IceShape::describe(LAMMPS *lmp) const
{
  if (type != COLUMN) return "sphere";
  return fmt::format("column H = {}, rho_i = {}", height(lmp), rho_ice(lmp));
}
