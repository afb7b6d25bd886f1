/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: the base of the water fixes ice/buoyancy and
   ice/drag (bookkeeping, not a style), as in the LAMMPS adapter: the checks
   of their construction (units si, per-atom radius and mass, the number of
   arguments), the water density rho_w and level (numbers or v_name), the
   vertical axis (keyword 'axis y|z', default z in 3D and y in 2D), the
   particle shape (keyword 'shape'), and one wording for a keyword that
   lacks values. docs/liggghts.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_FIX_ICE_WATER_H
#define ICEDEM_LIGGGHTS_FIX_ICE_WATER_H

#include "fix.h"
#include "ice_param.h"

namespace LAMMPS_NS {

class FixIceWater : public Fix {
 public:
  const icedem_liggghts::IceShape &particle_shape() const { return shape; }

 protected:
  // style: "Fix ice/..."; nfixed: the arguments before the keywords, counting 'ID group style';
  // usage: the required arguments; level_arg: the index of the water level among them
  FixIceWater(class LAMMPS *, int narg, char **arg, const char *style, int nfixed, const char *usage,
              int level_arg);

  // the shared keywords at arg[iarg] (axis, shape): the index after them, or iarg if none of them
  int parse_water_keyword(int narg, char **arg, int iarg);
  // an error unless keyword arg[iarg] has n values after it (what: their names)
  void need_values(int narg, char **arg, int iarg, int n, const char *what) const;
  // run_style respa is refused (the fixes act on the outer level only)
  void refuse_respa() const;

  const char *ice_style;
  icedem_liggghts::IceParam rho_w, level;
  icedem_liggghts::IceShape shape;
  int dimension = 3;
  int axis = 2;    // vertical axis: 1 (y) or 2 (z)
};

}    // namespace LAMMPS_NS

#endif
