/* ----------------------------------------------------------------------
   IceDEM: IceInput and IceParam, see ice_param.h
------------------------------------------------------------------------- */

#include "ice_param.h"

#include "error.h"
#include "input.h"
#include "lammps.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>

using namespace LAMMPS_NS;

double IceInput::number(LAMMPS *lmp, const std::string &style, const std::string &what, const char *text)
{
  const std::string s = text ? text : "";
  if (!utils::is_double(s)) lmp->error->all(FLERR, "{}: {} must be a number, got '{}'", style, what, s);
  errno = 0;
  char *end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (errno == ERANGE || !std::isfinite(v))
    lmp->error->all(FLERR, "{}: {} must be a finite number within the range of a double "
                    "(about 2.2e-308 to 1.8e308 in magnitude, or 0), got '{}'", style, what, s);
  return v;
}

int IceInput::integer(LAMMPS *lmp, const std::string &style, const std::string &what, const char *text)
{
  const std::string s = text ? text : "";
  if (!utils::is_integer(s)) lmp->error->all(FLERR, "{}: {} must be an integer, got '{}'", style, what, s);
  errno = 0;
  const long v = std::strtol(s.c_str(), nullptr, 10);
  if (errno == ERANGE || v > INT_MAX || v < INT_MIN)
    lmp->error->all(FLERR, "{}: {} must be an integer within the range of an int, got '{}'", style, what, s);
  return static_cast<int>(v);
}

bool IceInput::logical(LAMMPS *lmp, const std::string &style, const std::string &what, const char *text)
{
  const std::string s = utils::lowercase(text ? text : "");
  if (s == "yes" || s == "on" || s == "true" || s == "1") return true;
  if (s == "no" || s == "off" || s == "false" || s == "0") return false;
  lmp->error->all(FLERR, "{}: {} must be yes or no, got '{}'", style, what, text ? text : "");
  return false;
}

void IceInput::require_si_units(LAMMPS *lmp, const std::string &style)
{
  const std::string units = lmp->update->unit_style ? lmp->update->unit_style : "";
  if (units != "si")
    lmp->error->all(FLERR, "{} requires 'units si' (its parameters and defaults, such as g = 9.81 "
                    "m/s^2, are SI), got 'units {}'", style, units);
}

/* ---------------------------------------------------------------------- */

void IceParam::parse(LAMMPS *lmp, const std::string &style, const std::string &what, const char *arg,
                     Bound bound)
{
  style_name = style;
  label = what;
  range = bound;
  set = true;
  const std::string text(arg);
  if (utils::strmatch(text, "^v_")) {
    var_name = text.substr(2);
    if (var_name.empty())
      lmp->error->all(FLERR, "{}: {} needs a variable name after v_, got '{}'", style, what, text);
    ivar = -1;
    return;
  }
  if (!utils::is_double(text))
    lmp->error->all(FLERR, "{}: {} must be a number or v_name, got '{}'", style, what, text);
  number = IceInput::number(lmp, style, what, arg);
  ivar = -2;
  check(lmp, number);
}

void IceParam::init(LAMMPS *lmp)
{
  if (ivar == -2) return;
  ivar = lmp->input->variable->find(var_name.c_str());
  if (ivar < 0)
    lmp->error->all(FLERR, "{}: variable {} for {} does not exist", style_name, var_name, label);
  if (!lmp->input->variable->equalstyle(ivar))
    lmp->error->all(FLERR, "{}: variable {} for {} is not equal-style", style_name, var_name, label);
}

double IceParam::value(LAMMPS *lmp) const
{
  if (ivar == -2) return number;
  if (ivar < 0) lmp->error->all(FLERR, "{}: variable {} for {} used before init", style_name, var_name, label);
  const double v = lmp->input->variable->compute_equal(ivar);
  check(lmp, v);
  return v;
}

std::string IceParam::text() const
{
  return ivar == -2 ? fmt::format("{}", number) : "v_" + var_name;
}

// an equal-style variable has the same value on every rank, so these errors are collective
void IceParam::check(LAMMPS *lmp, double v) const
{
  const std::string source = ivar == -2 ? std::string("") : fmt::format(" (variable {})", var_name);
  if (!std::isfinite(v))
    lmp->error->all(FLERR, "{}: {} must be a finite number, got {}{}", style_name, label, v, source);
  if (range == POSITIVE && !(v > 0.0))
    lmp->error->all(FLERR, "{}: {} must be > 0, got {}{}", style_name, label, v, source);
  if (range == NONNEGATIVE && !(v >= 0.0))
    lmp->error->all(FLERR, "{}: {} must be >= 0, got {}{}", style_name, label, v, source);
}
