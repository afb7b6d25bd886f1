/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: the one place that reaches private members of
   LIGGGHTS's classes. Nothing else in src_ice/liggghts does.

   Why: LIGGGHTS 3.8 registers fixes and computes in Modify::fix_map and
   Modify::compute_map, which are private, and it has no plugin command.
   Its bond-list builder (Neighbor::bond_build) is private too, and
   bond_style ice/beam must switch it to the partial builder.
   The launcher (ice_liggghts.cpp) must add IceDEM's styles to those maps
   without editing LIGGGHTS's headers or rebuilding the library.

   How: C++ lets an explicit template instantiation name a private member
   ([temp.explicit]/14 in C++17: "the usual access checking rules do not
   apply to names used to specify explicit instantiations"). The
   instantiation below passes &Modify::fix_map as a template argument to
   PrivateMember, whose friend function member_of() then hands the
   pointer-to-member back to ordinary code. No header is edited, no macro
   redefines 'private', and the program stays well-formed.

   If LIGGGHTS changes its layout (renames a member, changes its type),
   the explicit instantiation stops compiling here: the member type named
   in each tag must be exactly the member's. tests/liggghts/test_layout.py
   also runs ice-liggghts -ice-layout, which reads each map through this
   file and checks that it holds LIGGGHTS's own styles (fix gravity, fix
   nve/sphere, compute ke), so a map that moved, or an ABI that no longer
   matches the headers, fails loudly instead of corrupting memory.
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_PRIVATE_ACCESS_H
#define ICEDEM_LIGGGHTS_PRIVATE_ACCESS_H

#include "modify.h"
#include "neighbor.h"

#include <map>
#include <string>

namespace icedem_liggghts {

// The creators' types, spelled as in modify.h (there they are private typedefs, which may not be
// named here; these aliases name the same types).
using FixCreator = LAMMPS_NS::Fix *(*) (LAMMPS_NS::LAMMPS *, int, char **);
using ComputeCreator = LAMMPS_NS::Compute *(*) (LAMMPS_NS::LAMMPS *, int, int, char **);
using FixMap = std::map<std::string, FixCreator>;
using ComputeMap = std::map<std::string, ComputeCreator>;

// A tag names one private member by its pointer-to-member type; member_of(Tag{}) returns it.
template <typename Tag, typename Tag::type Member> struct PrivateMember {
  friend typename Tag::type member_of(Tag) { return Member; }
};

struct ModifyFixMap {
  using type = FixMap *LAMMPS_NS::Modify::*;
  friend type member_of(ModifyFixMap);
};
struct ModifyComputeMap {
  using type = ComputeMap *LAMMPS_NS::Modify::*;
  friend type member_of(ModifyComputeMap);
};

// Neighbor::bond_build, the bond-list builder Neighbor::init() chose, and Neighbor::bond_partial,
// the builder that skips bonds of type <= 0 (bond_style ice/beam breaks bonds mid-run)
using BondBuilder = void (LAMMPS_NS::Neighbor::*)();
struct NeighborBondBuild {
  using type = BondBuilder LAMMPS_NS::Neighbor::*;
  friend type member_of(NeighborBondBuild);
};
struct NeighborBondPartial {
  using type = BondBuilder;
  friend type member_of(NeighborBondPartial);
};

template struct PrivateMember<ModifyFixMap, &LAMMPS_NS::Modify::fix_map>;
template struct PrivateMember<ModifyComputeMap, &LAMMPS_NS::Modify::compute_map>;
template struct PrivateMember<NeighborBondBuild, &LAMMPS_NS::Neighbor::bond_build>;
template struct PrivateMember<NeighborBondPartial, &LAMMPS_NS::Neighbor::bond_partial>;

// the registries the launcher adds IceDEM's styles to
inline FixMap &fix_map(LAMMPS_NS::Modify *modify)
{
  return *(modify->*member_of(ModifyFixMap{}));
}
inline ComputeMap &compute_map(LAMMPS_NS::Modify *modify)
{
  return *(modify->*member_of(ModifyComputeMap{}));
}

// build the bond list with the partial builder from now on (Neighbor::init() chooses it only
// when some bond type is already <= 0)
inline void use_partial_bond_list(LAMMPS_NS::Neighbor *neighbor)
{
  neighbor->*member_of(NeighborBondBuild{}) = member_of(NeighborBondPartial{});
}

}    // namespace icedem_liggghts

#endif
