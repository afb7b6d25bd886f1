/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: what the adapters need that LIGGGHTS 3.8 (LAMMPS of
   23 Nov 2013) spells differently from current LAMMPS, in one small header
   (docs/liggghts.md):

     format()            "{}" placeholders (and "{:.10g}"-style specs), as
                         LAMMPS's fmt-based messages use; LIGGGHTS's Error
                         takes one const char*
     fail(), warn()      an error (collective) or a warning with a message
                         formatted that way
     number(), integer(), logical(), require_si_units()
                         argument parsing with one wording for every error,
                         as IceInput does in the LAMMPS adapter
     fixes_of_style()    fix lookup by exact style (no get_fix_by_style)
     forward_comm()      pack_comm/unpack_comm instead of the *_forward_comm pair;
                         pack_comm returns the number of values PER ATOM (the
                         engine multiplies it by the atom count), not the total

   The non-central virial needs nothing here: LIGGGHTS 3.8's Pair has
   ev_tally_xyz (force and separation vectors), which the pair styles call as
   in LAMMPS; tests/liggghts/test_contact.py compares the pair virial tensor.
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_COMPAT_H
#define ICEDEM_LIGGGHTS_COMPAT_H

#include "comm.h"
#include "error.h"
#include "fix.h"
#include "lammps.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace icedem_liggghts {

namespace detail {
  inline std::string text_of(const std::string &spec, double v)
  {
    char buf[64];
    if (spec.empty() && std::isfinite(v) && v != 0.0) {
      // the fewest significant digits that read back to the same double, written as fmt's
      // default writes them: fixed notation for decimal exponents -4..15 (1000, 0.01), else 1e+20
      int digits = 1;
      for (; digits < 17; digits++) {
        std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
        if (std::strtod(buf, nullptr) == v) break;
      }
      const int exponent = std::atoi(std::strchr(buf, 'e') + 1);
      if (exponent >= -4 && exponent < 16)
        std::snprintf(buf, sizeof buf, "%.*f", std::max(digits - 1 - exponent, 0), v);
    } else if (spec.empty()) {
      std::snprintf(buf, sizeof buf, "%g", v);
    } else {
      std::snprintf(buf, sizeof buf, ("%" + spec).c_str(), v);
    }
    return buf;
  }
  inline std::string text_of(const std::string &, const std::string &s) { return s; }
  inline std::string text_of(const std::string &, const char *s) { return s ? s : "(null)"; }
  inline std::string text_of(const std::string &, char *s) { return s ? s : "(null)"; }
  template <typename T> std::string text_of(const std::string &, const T &v)
  {
    std::ostringstream out;
    out << v;
    return out.str();
  }

  inline void format_into(std::string &out, const char *f)
  {
    out += f;
  }
  template <typename T, typename... Rest>
  void format_into(std::string &out, const char *f, const T &first, const Rest &...rest)
  {
    const char *open = std::strchr(f, '{');
    const char *close = open ? std::strchr(open, '}') : nullptr;
    if (!open || !close) {    // more arguments than placeholders: a bug in the caller's message
      out += f;
      out += " [unformatted: " + text_of(std::string(), first) + "]";
      return;
    }
    out.append(f, open);
    std::string spec(open + 1, close);
    if (!spec.empty() && spec[0] == ':') spec.erase(0, 1);
    out += text_of(spec, first);
    format_into(out, close + 1, rest...);
  }
}    // namespace detail

// "{}" placeholders filled in order; "{:.4f}" passes ".4f" to printf (numbers only)
template <typename... Args> std::string format(const char *f, const Args &...args)
{
  std::string out;
  detail::format_into(out, f, args...);
  return out;
}

// an error every rank reaches (Error::all), with a formatted message
template <typename... Args>
[[noreturn]] void fail(LAMMPS_NS::LAMMPS *lmp, const char *file, int line, const char *f, const Args &...args)
{
  lmp->error->all(file, line, format(f, args...).c_str());
  std::abort();    // Error::all does not return
}

// an error one rank found (Error::one)
template <typename... Args>
[[noreturn]] void fail_one(LAMMPS_NS::LAMMPS *lmp, const char *file, int line, const char *f, const Args &...args)
{
  lmp->error->one(file, line, format(f, args...).c_str());
  std::abort();
}

template <typename... Args>
void warn(LAMMPS_NS::LAMMPS *lmp, const char *file, int line, const char *f, const Args &...args)
{
  lmp->error->warning(file, line, format(f, args...).c_str());
}

// text that is a whole number in C syntax (strtod reads all of it)
inline bool is_number(const char *text)
{
  if (!text || !*text) return false;
  char *end = nullptr;
  std::strtod(text, &end);
  return end && *end == '\0' && !std::isspace(static_cast<unsigned char>(text[0]));
}

// a finite number; text that is not one, or overflows a double, is an error naming style and argument
inline double number(LAMMPS_NS::LAMMPS *lmp, const std::string &style, const std::string &what, const char *text)
{
  const std::string s = text ? text : "";
  if (!is_number(s.c_str())) fail(lmp, FLERR, "{}: {} must be a number, got '{}'", style, what, s);
  errno = 0;
  const double v = std::strtod(s.c_str(), nullptr);
  if (errno == ERANGE || !std::isfinite(v))
    fail(lmp, FLERR, "{}: {} must be a finite number within the range of a double (about 2.2e-308 to "
         "1.8e308 in magnitude, or 0), got '{}'", style, what, s);
  return v;
}

inline int integer(LAMMPS_NS::LAMMPS *lmp, const std::string &style, const std::string &what, const char *text)
{
  const std::string s = text ? text : "";
  char *end = nullptr;
  errno = 0;
  const long v = s.empty() ? 0 : std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0') fail(lmp, FLERR, "{}: {} must be an integer, got '{}'", style, what, s);
  if (errno == ERANGE || v > INT_MAX || v < INT_MIN)
    fail(lmp, FLERR, "{}: {} must be an integer within the range of an int, got '{}'", style, what, s);
  return static_cast<int>(v);
}

inline bool logical(LAMMPS_NS::LAMMPS *lmp, const std::string &style, const std::string &what, const char *text)
{
  const std::string s = text ? text : "";
  if (s == "yes" || s == "on" || s == "true" || s == "1") return true;
  if (s == "no" || s == "off" || s == "false" || s == "0") return false;
  fail(lmp, FLERR, "{}: {} must be yes or no, got '{}'", style, what, s);
}

// IceDEM's parameters and defaults (g = 9.81 m/s^2, densities) are SI
inline void require_si_units(LAMMPS_NS::LAMMPS *lmp, const std::string &style)
{
  const std::string units = lmp->update->unit_style ? lmp->update->unit_style : "";
  if (units != "si")
    fail(lmp, FLERR, "{} requires 'units si' (its parameters and defaults, such as g = 9.81 m/s^2, are SI), "
         "got 'units {}'", style, units);
}

// the fixes whose style is exactly 'style', in definition order
inline std::vector<LAMMPS_NS::Fix *> fixes_of_style(LAMMPS_NS::Modify *modify, const char *style)
{
  std::vector<LAMMPS_NS::Fix *> found;
  for (int i = 0; i < modify->nfix; i++)
    if (std::strcmp(modify->fix[i]->style, style) == 0) found.push_back(modify->fix[i]);
  return found;
}

// forward communication of a fix's per-atom values to the ghosts (the fix's pack_comm/unpack_comm)
inline void forward_comm(LAMMPS_NS::Comm *comm, LAMMPS_NS::Fix *fix)
{
  comm->forward_comm_fix(fix);
}

}    // namespace icedem_liggghts

#endif
