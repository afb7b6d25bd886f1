/* ----------------------------------------------------------------------
   IceDEM plugin: the one place where every IceDEM style is registered
   with LAMMPS. Add a style by including its header and adding one line
   to lammpsplugin_init() below.
------------------------------------------------------------------------- */

#include "plugin_api.h"

#include "lammps.h"

#include "fix_ice_buoyancy.h"
#include "fix_ice_drag.h"
#include "fix_ice_guard.h"
#include "bond_ice_beam.h"
#include "compute_ice_beam_local.h"
#include "compute_ice_energy.h"
#include "compute_ice_timestep.h"
#include "fix_ice_beam_breaks.h"
#include "fix_ice_energy.h"
#include "fix_ice_store.h"
#include "fix_ice_velocities.h"
#include "pair_ice_contact.h"
#include "pair_ice_floe.h"

using namespace LAMMPS_NS;

namespace {

// factory for pair, bond and command styles (constructor takes LAMMPS*)
template <class Style> void *create_v1(void *lmp)
{
  return new Style(static_cast<LAMMPS *>(lmp));
}

// factory for fix and compute styles (constructor takes LAMMPS*, narg, arg)
template <class Style> void *create_v2(void *lmp, int narg, char **arg)
{
  return new Style(static_cast<LAMMPS *>(lmp), narg, arg);
}

struct Registrar {
  lammpsplugin_regfunc register_plugin;
  void *lmp;
  void *handle;

  template <class Style> void with_lmp(const char *style, const char *name, const char *info) const
  {
    lammpsplugin_t plugin = make(style, name, info);
    plugin.creator.v1 = &create_v1<Style>;
    register_plugin(&plugin, lmp);
  }

  template <class Style> void with_args(const char *style, const char *name, const char *info) const
  {
    lammpsplugin_t plugin = make(style, name, info);
    plugin.creator.v2 = &create_v2<Style>;
    register_plugin(&plugin, lmp);
  }

  lammpsplugin_t make(const char *style, const char *name, const char *info) const
  {
    lammpsplugin_t plugin{};
    plugin.version = ICEDEM_LAMMPS_VERSION;
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    plugin.author = "IceDEM developers";
    plugin.handle = handle;
    return plugin;
  }
};

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  const Registrar reg{reinterpret_cast<lammpsplugin_regfunc>(regfunc), lmp, handle};
  reg.with_args<FixIceStore>("fix", "ICE/STORE", "internal per-atom store of IceDEM bond and contact state");
  reg.with_args<FixIceVelocities>("fix", "ICE/VELOCITIES", "internal record of the velocities of the last force evaluation");
  reg.with_args<FixIceEnergy>("fix", "ICE/ENERGY", "internal ledger of the energy each IceDEM style dissipates");
  reg.with_args<FixIceBuoyancy>("fix", "ice/buoyancy", "Archimedes force on partly submerged ice particles");
  reg.with_args<FixIceDrag>("fix", "ice/drag", "implicit quadratic water and air drag on ice particles");
  reg.with_lmp<BondIceBeam>("bond", "ice/beam", "breakable co-rotational beam bond between bpm/sphere particles");
  reg.with_args<ComputeIceTimestep>("compute", "ice/timestep", "critical time step of the ice/beam lattice");
  reg.with_args<ComputeIceBeamLocal>("compute", "ice/beam/local", "per-bond stress ratio and loads of ice/beam bonds");
  reg.with_args<ComputeIceEnergy>("compute", "ice/energy", "energy dissipated by each IceDEM mechanism, cumulative");
  reg.with_args<FixIceBeamBreaks>("fix", "ice/beam/breaks", "count and record of broken ice/beam bonds");
  reg.with_args<FixIceGuard>("fix", "ice/guard", "run guard: stops on NaN, runaway kinetic energy and overlaps beyond the pair law's bound");
  reg.with_lmp<PairIceContact>("pair", "ice/contact", "ice-block contact: elastic-plastic normal force, Coulomb friction with history");
  reg.with_lmp<PairIceFloe>("pair", "ice/floe", "floe-scale ridging contact: compressive failure at K_Ic h^1.5, then a hydrostatic slip surface");
}
