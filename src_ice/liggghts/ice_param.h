/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: IceParam, a style parameter that is a number or
   v_name (an equal-style variable evaluated when the style asks), and
   IceShape, the 'shape sphere | shape column H rho_i' keyword of the water
   fixes. The same meaning, keywords and error wording as the LAMMPS
   adapter's (docs/fix_ice_buoyancy.md), written against LIGGGHTS's
   Variable and Error (ice_compat.h).
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_ICE_PARAM_H
#define ICEDEM_LIGGGHTS_ICE_PARAM_H

#include "ice_compat.h"

#include "input.h"
#include "variable.h"

#include <string>
#include <vector>

namespace icedem_liggghts {

class IceParam {
 public:
  enum Bound { ANY, NONNEGATIVE, POSITIVE };

  // read "number" or "v_name"; a number is range-checked here
  void parse(LAMMPS_NS::LAMMPS *lmp, const std::string &style, const std::string &what, const char *arg,
             Bound bound = ANY)
  {
    style_name = style;
    label = what;
    range = bound;
    set = true;
    const std::string text(arg);
    if (text.compare(0, 2, "v_") == 0) {
      var_name = text.substr(2);
      if (var_name.empty()) fail(lmp, FLERR, "{}: {} needs a variable name after v_, got '{}'", style, what, text);
      ivar = -1;
      return;
    }
    if (!is_number(arg)) fail(lmp, FLERR, "{}: {} must be a number or v_name, got '{}'", style, what, text);
    value_ = number(lmp, style, what, arg);
    ivar = -2;
    check(lmp, value_);
  }
  // look the variable up (at init: variables may be defined after the fix)
  void init(LAMMPS_NS::LAMMPS *lmp)
  {
    if (ivar == -2) return;
    std::vector<char> name(var_name.begin(), var_name.end());
    name.push_back('\0');
    ivar = lmp->input->variable->find(name.data());
    if (ivar < 0) fail(lmp, FLERR, "{}: variable {} for {} does not exist", style_name, var_name, label);
    if (!lmp->input->variable->equalstyle(ivar))
      fail(lmp, FLERR, "{}: variable {} for {} is not equal-style", style_name, var_name, label);
  }
  // current value; a variable is evaluated and checked (finite, in range)
  double value(LAMMPS_NS::LAMMPS *lmp) const
  {
    if (ivar == -2) return value_;
    if (ivar < 0) fail(lmp, FLERR, "{}: variable {} for {} used before init", style_name, var_name, label);
    const double v = lmp->input->variable->compute_equal(ivar);
    check(lmp, v);
    return v;
  }
  bool is_variable() const { return ivar != -2; }
  bool is_set() const { return set; }
  double constant() const { return value_; }
  void set_constant(double v)
  {
    value_ = v;
    ivar = -2;
    set = true;
  }
  std::string text() const { return ivar == -2 ? format("{}", value_) : "v_" + var_name; }

 private:
  void check(LAMMPS_NS::LAMMPS *lmp, double v) const
  {
    const std::string source = ivar == -2 ? std::string() : format(" (variable {})", var_name);
    if (!std::isfinite(v)) fail(lmp, FLERR, "{}: {} must be a finite number, got {}{}", style_name, label, v, source);
    if (range == POSITIVE && !(v > 0.0))
      fail(lmp, FLERR, "{}: {} must be > 0, got {}{}", style_name, label, v, source);
    if (range == NONNEGATIVE && !(v >= 0.0))
      fail(lmp, FLERR, "{}: {} must be >= 0, got {}{}", style_name, label, v, source);
  }
  std::string style_name, label, var_name;
  double value_ = 0.0;
  int ivar = -2;    // -2: a number; >= 0: the variable's index (after init)
  Bound range = ANY;
  bool set = false;
};

class IceShape {
 public:
  // the keyword at arg[iarg] == "shape" and its values; returns the index after them
  int parse(LAMMPS_NS::LAMMPS *lmp, const std::string &style, int narg, char **arg, int iarg)
  {
    static const char *const expected = "'sphere' or 'column H rho_i'";
    if (iarg + 1 >= narg) fail(lmp, FLERR, "{}: keyword shape needs a value: {}", style, expected);
    const std::string kind = arg[iarg + 1];
    if (kind == "sphere") {
      column = false;
      return iarg + 2;
    }
    if (kind != "column") fail(lmp, FLERR, "{}: unknown shape '{}'; expected {}", style, kind, expected);
    if (iarg + 3 >= narg)
      fail(lmp, FLERR, "{}: shape column needs 2 values (H rho_i), got {}", style, narg - iarg - 2);
    column = true;
    column_height.parse(lmp, style, "column height H (keyword shape)", arg[iarg + 2], IceParam::POSITIVE);
    column_rho.parse(lmp, style, "column ice density rho_i (keyword shape)", arg[iarg + 3], IceParam::POSITIVE);
    return iarg + 4;
  }
  void init(LAMMPS_NS::LAMMPS *lmp)
  {
    if (!column) return;
    column_height.init(lmp);
    column_rho.init(lmp);
  }
  bool is_column() const { return column; }
  double height(LAMMPS_NS::LAMMPS *lmp) const { return column_height.value(lmp); }
  double rho_ice(LAMMPS_NS::LAMMPS *lmp) const { return column_rho.value(lmp); }
  bool same_as(LAMMPS_NS::LAMMPS *lmp, const IceShape &other) const
  {
    if (column != other.column) return false;
    return !column || (height(lmp) == other.height(lmp) && rho_ice(lmp) == other.rho_ice(lmp));
  }
  std::string describe(LAMMPS_NS::LAMMPS *lmp) const
  {
    return column ? format("column H = {}, rho_i = {}", height(lmp), rho_ice(lmp)) : std::string("sphere");
  }

 private:
  bool column = false;
  IceParam column_height, column_rho;
};

}    // namespace icedem_liggghts

#endif
