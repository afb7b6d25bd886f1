/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: reading style arguments, with one wording for every argument
   error ("<style>: <argument> must be ..., got '<text>'").

   IceInput: numbers, integers and yes/no values of pair, bond, fix and
   compute styles, and the units check every IceDEM style makes.
   IceParam: a style parameter that is a number or v_name (an equal-style
   variable evaluated when the style asks). Shared by the float fixes.
------------------------------------------------------------------------- */

#ifndef ICEDEM_ICE_PARAM_H
#define ICEDEM_ICE_PARAM_H

#include <string>

namespace LAMMPS_NS {

class LAMMPS;

namespace IceInput {
  // a finite number: text that is not a number, or whose value overflows or underflows a double,
  // is an error naming the style and the argument
  double number(LAMMPS *lmp, const std::string &style, const std::string &what, const char *text);
  // an integer
  int integer(LAMMPS *lmp, const std::string &style, const std::string &what, const char *text);
  // yes/no (also on/off, true/false, 1/0, as LAMMPS accepts)
  bool logical(LAMMPS *lmp, const std::string &style, const std::string &what, const char *text);
  // IceDEM's parameters and defaults (g = 9.81 m/s^2, densities, strengths) are SI: any other
  // units is an error naming the style
  void require_si_units(LAMMPS *lmp, const std::string &style);
}    // namespace IceInput

class IceParam {
 public:
  enum Bound { ANY, NONNEGATIVE, POSITIVE };

  // read "number" or "v_name"; a number is range-checked here; errors name style, argument and value
  void parse(LAMMPS *lmp, const std::string &style, const std::string &what, const char *arg,
             Bound bound = ANY);
  // look the variable up (at init: variables may be defined after the fix)
  void init(LAMMPS *lmp);
  // current value; a variable is evaluated and checked (finite, in range)
  double value(LAMMPS *lmp) const;
  bool is_variable() const { return ivar != -2; }
  bool is_set() const { return set; }
  double constant() const { return number; }
  void set_constant(double v)
  {
    number = v;
    ivar = -2;
    set = true;
  }
  // what the user gave: the number, or v_name
  std::string text() const;

 private:
  void check(LAMMPS *lmp, double v) const;
  std::string style_name, label, var_name;
  double number = 0.0;
  int ivar = -2;    // -2: a number; >= 0: variable index (after init)
  Bound range = ANY;
  bool set = false;
};

}    // namespace LAMMPS_NS

#endif
