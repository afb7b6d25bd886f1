/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: the particle-shape keyword shared by fix ice/buoyancy and
   fix ice/drag (one parser, one meaning):

     shape sphere             sphere cap in 3D, disc segment in 2D (default)
     shape column H rho_i     a vertical prism (3D) or unit-depth rectangle (2D)
                              of height H centred on the particle, footprint
                              A = m / (rho_i H)

   H and rho_i are numbers or v_name. docs/fix_ice_buoyancy.md
------------------------------------------------------------------------- */

#ifndef ICEDEM_ICE_SHAPE_H
#define ICEDEM_ICE_SHAPE_H

#include "ice_param.h"

#include <string>

namespace LAMMPS_NS {

class LAMMPS;

class IceShape {
 public:
  enum Kind { SPHERE, COLUMN };

  // parse the keyword at arg[iarg] == "shape" and its values; returns the index after them
  int parse(LAMMPS *lmp, const std::string &style, int narg, char **arg, int iarg);
  // look up variables (at init: variables may be defined after the fix)
  void init(LAMMPS *lmp);
  Kind kind() const { return type; }
  bool is_column() const { return type == COLUMN; }
  // column height H and ice density rho_i, now (a variable is evaluated and range-checked)
  double height(LAMMPS *lmp) const { return column_height.value(lmp); }
  double rho_ice(LAMMPS *lmp) const { return column_rho.value(lmp); }
  // the same shape now: the same kind and, for columns, the same H and rho_i (variables evaluated)
  bool same_as(LAMMPS *lmp, const IceShape &other) const;
  // "sphere", or "column H = .., rho_i = .." with the current values
  std::string describe(LAMMPS *lmp) const;

 private:
  Kind type = SPHERE;
  IceParam column_height, column_rho;
};

}    // namespace LAMMPS_NS

#endif
