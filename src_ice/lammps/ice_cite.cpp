/* ----------------------------------------------------------------------
   IceDEM: citation entries, see ice_cite.h
------------------------------------------------------------------------- */

#include "ice_cite.h"

#include "citeme.h"
#include "lammps.h"

using namespace LAMMPS_NS;

namespace {

constexpr const char *BEAM_TEXT =
    "bond_style ice/beam (IceDEM): co-rotational Euler-Bernoulli/Timoshenko beam bonds\n\n"
    "@Book{Crisfield1991,\n"
    " author = {M. A. Crisfield},\n"
    " title = {Non-linear Finite Element Analysis of Solids and Structures, Vol. 1},\n"
    " publisher = {Wiley}, year = 1991}\n\n"
    "@Book{Przemieniecki1968,\n"
    " author = {J. S. Przemieniecki},\n"
    " title = {Theory of Matrix Structural Analysis},\n"
    " publisher = {McGraw-Hill}, year = 1968}\n\n";

constexpr const char *BLOCK_CONTACT_TEXT =
    "pair_style ice/contact (IceDEM): ice-block contact with a plastic pressure limit\n\n"
    "@Article{Hopkins1999,\n"
    " author = {M. A. Hopkins and J. Tuhkuri and M. Lensu},\n"
    " title = {Rafting and ridging of thin ice sheets},\n"
    " journal = {J. Geophys. Res.}, year = 1999, volume = 104, number = {C6},\n"
    " pages = {13605--13613}}\n\n"
    "@Article{CundallStrack1979,\n"
    " author = {P. A. Cundall and O. D. L. Strack},\n"
    " title = {A discrete numerical model for granular assemblies},\n"
    " journal = {G\\'eotechnique}, year = 1979, volume = 29, pages = {47--65}}\n\n";

constexpr const char *FLOE_CONTACT_TEXT =
    "pair_style ice/floe (IceDEM): floe contacts with compressive failure\n\n"
    "@Misc{Damsgaard2021,\n"
    " author = {A. Damsgaard and O. Sergienko and A. Adcroft},\n"
    " title = {Floe-scale ridging in discrete element models for sea ice},\n"
    " note = {Workshop slides}, year = 2021}\n\n"
    "@Article{Damsgaard2018,\n"
    " author = {A. Damsgaard and A. Adcroft and O. Sergienko},\n"
    " title = {Application of discrete element methods to approximate sea ice dynamics},\n"
    " journal = {J. Adv. Model. Earth Syst.}, year = 2018, volume = 10, pages = {2228--2244}}\n\n";

constexpr const char *WATER_TEXT =
    "fix ice/buoyancy, fix ice/drag (IceDEM): buoyancy and quadratic drag of ice blocks\n\n"
    "@Article{MuchowPolojarvi2024,\n"
    " author = {M. Muchow and A. Poloj\\\"arvi},\n"
    " journal = {The Cryosphere}, year = 2024, volume = 18, pages = {4765}}\n\n";

}    // namespace

void IceCite::add(LAMMPS *lmp, Work work)
{
  if (!lmp->citeme) return;
  switch (work) {
    case BEAM: lmp->citeme->add(BEAM_TEXT); break;
    case BLOCK_CONTACT: lmp->citeme->add(BLOCK_CONTACT_TEXT); break;
    case FLOE_CONTACT: lmp->citeme->add(FLOE_CONTACT_TEXT); break;
    case WATER: lmp->citeme->add(WATER_TEXT); break;
  }
}
