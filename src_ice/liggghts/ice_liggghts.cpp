/* ----------------------------------------------------------------------
   IceDEM for LIGGGHTS: the launcher ice-liggghts. Stock LIGGGHTS has no
   plugin command, so this program links libliggghts, creates the LAMMPS
   object as LIGGGHTS's own main() does, adds IceDEM's styles to the
   engine's registries, and then reads the input (-in file, or stdin).

     mpirun -np N ice-liggghts -in in.deck [any LIGGGHTS command-line option]
     ice-liggghts -ice-layout     check the registries the launcher relies on, then exit

   docs/liggghts.md
------------------------------------------------------------------------- */

#include "bond_ice_beam.h"
#include "compute_ice_beam_local.h"
#include "compute_ice_timestep.h"
#include "fix_ice_beam_breaks.h"
#include "fix_ice_buoyancy.h"
#include "fix_ice_drag.h"
#include "fix_ice_orient.h"
#include "fix_ice_velocities.h"
#include "ice_private_access.h"
#include "pair_ice_contact.h"
#include "pair_ice_floe.h"

#include "bond.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <cstdio>
#include <cstring>
#include <dlfcn.h>
#include <mpi.h>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

template <typename T> Fix *create_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

// LIGGGHTS's compute creators take the index of the first argument after the style
template <typename T> Compute *create_compute(LAMMPS *lmp, int iarg, int narg, char **arg)
{
  return new T(lmp, iarg, narg, arg);
}

template <typename T> Pair *create_pair(LAMMPS *lmp)
{
  return new T(lmp);
}

// IceDEM's styles, as LIGGGHTS's style_*.h files would list them
void register_styles(LAMMPS *lmp)
{
  auto &fixes = icedem_liggghts::fix_map(lmp->modify);
  fixes["ice/buoyancy"] = &create_fix<FixIceBuoyancy>;
  fixes["ice/drag"] = &create_fix<FixIceDrag>;
  fixes[FixIceOrient::STYLE] = &create_fix<FixIceOrient>;
  fixes[FixIceBeamBreaks::STYLE] = &create_fix<FixIceBeamBreaks>;
  auto &computes = icedem_liggghts::compute_map(lmp->modify);
  computes["ice/timestep"] = &create_compute<ComputeIceTimestep>;
  computes["ice/beam/local"] = &create_compute<ComputeIceBeamLocal>;
  fixes[FixIceVelocities::STYLE] = &create_fix<FixIceVelocities>;
  fixes[FixIceStore::STYLE] = &create_fix<FixIceStore>;
  // Force::pair_map is public
  (*lmp->force->pair_map)["ice/contact"] = &create_pair<PairIceContact>;
  (*lmp->force->pair_map)["ice/floe"] = &create_pair<PairIceFloe>;
}

// -ice-layout: each registry read through ice_private_access.h must hold LIGGGHTS's own styles and,
// after register_styles(), IceDEM's; prints one line per check and returns the number that failed
int check_layout(LAMMPS *lmp)
{
  auto &fixes = icedem_liggghts::fix_map(lmp->modify);
  auto &computes = icedem_liggghts::compute_map(lmp->modify);
  struct Check {
    const char *what;
    bool ok;
  };
  const Check checks[] = {
      {"Modify::fix_map holds fix gravity", fixes.count("gravity") == 1 && fixes["gravity"] != nullptr},
      {"Modify::fix_map holds fix nve/sphere", fixes.count("nve/sphere") == 1 && fixes["nve/sphere"] != nullptr},
      {"Modify::fix_map holds fix ice/buoyancy", fixes.count("ice/buoyancy") == 1},
      {"Modify::fix_map holds fix ice/drag", fixes.count("ice/drag") == 1},
      {"Force::pair_map holds pair_style ice/contact", lmp->force->pair_map->count("ice/contact") == 1},
      {"Force::pair_map holds pair_style ice/floe", lmp->force->pair_map->count("ice/floe") == 1},
      {"Modify::fix_map holds fix ice/orient", fixes.count("ice/orient") == 1},
      {"Modify::compute_map holds compute ke", computes.count("ke") == 1 && computes["ke"] != nullptr},
      {"Modify::compute_map holds compute pair/gran/local",
       computes.count("pair/gran/local") == 1 && computes["pair/gran/local"] != nullptr},
  };
  // the interposed bond factory hands names that are not IceDEM's on to LIGGGHTS's own
  int sflag = 0;
  Bond *harmonic = lmp->force->new_bond("harmonic", nullptr, sflag);
  const bool bonds_ok = harmonic != nullptr;
  delete harmonic;
  int failed = bonds_ok ? 0 : 1;
  if (lmp->comm->me == 0)
    std::printf("ice-liggghts layout: Force::new_bond passes bond_style harmonic to LIGGGHTS: %s\n",
                bonds_ok ? "ok" : "FAILED");
  for (const auto &c : checks) {
    if (lmp->comm->me == 0) std::printf("ice-liggghts layout: %s: %s\n", c.what, c.ok ? "ok" : "FAILED");
    failed += c.ok ? 0 : 1;
  }
  if (lmp->comm->me == 0)
    std::printf("ice-liggghts layout: %zu fixes, %zu computes registered; %d check(s) failed\n", fixes.size(),
                computes.size(), failed);
  return failed;
}

}    // namespace

/* ----------------------------------------------------------------------
   Bond styles: LIGGGHTS 3.8 has no bond registry; Force::new_bond is a
   compiled-in chain of names. The library calls it through its PLT, and
   this executable exports its symbols (-rdynamic), so the definition here
   takes the call: IceDEM's bond styles are made here, every other name goes
   on to the library's own function (the next definition, RTLD_NEXT).
   Creating the bond style (bond_style, read_restart) is rare, so the lookup
   is done each time. tests/liggghts/test_beam.py runs bond_style harmonic
   beside ice/beam.
------------------------------------------------------------------------- */

Bond *Force::new_bond(const char *style, const char *suffix, int &sflag)
{
  if (std::strcmp(style, "ice/beam") == 0) {
    sflag = 0;
    return new BondIceBeam(lmp);
  }
  using Next = Bond *(*) (Force *, const char *, const char *, int &);
  // the library's Force::new_bond(const char*, const char*, int&), by its Itanium C++ name
  auto next = reinterpret_cast<Next>(dlsym(RTLD_NEXT, "_ZN9LAMMPS_NS5Force8new_bondEPKcS2_Ri"));
  if (!next) error->all(FLERR, "ice-liggghts: LIGGGHTS's own Force::new_bond was not found (docs/liggghts.md)");
  return next(this, style, suffix, sflag);
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  // our own option is taken out before LIGGGHTS parses the command line
  bool layout = false;
  std::vector<char *> args;
  for (int i = 0; i < argc; i++) {
    if (std::strcmp(argv[i], "-ice-layout") == 0) layout = true;
    else args.push_back(argv[i]);
  }
  if (layout) {
    static char log_none[] = "-log", none[] = "none", screen_flag[] = "-screen";
    args.insert(args.end(), {log_none, none, screen_flag, none});
  }
  args.push_back(nullptr);
  int nargs = static_cast<int>(args.size()) - 1;

  auto *lmp = new LAMMPS(nargs, args.data(), MPI_COMM_WORLD);
  register_styles(lmp);
  int status = 0;
  if (layout) status = check_layout(lmp) == 0 ? 0 : 1;
  else lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return status;
}
