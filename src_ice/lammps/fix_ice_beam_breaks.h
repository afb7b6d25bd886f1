/* -*- c++ -*- ----------------------------------------------------------
   IceDEM: fix ice/beam/breaks, the record of broken ice/beam bonds.

   fix ID group ice/beam/breaks

   Global scalar: the number of broken ice/beam bonds in the system now
   (bond slots with bond type 0, each bond counted once; survives restarts).
   Global vector (2): [1] breaks recorded since this fix was defined,
   [2] breaks recorded on the last step.
   Local array, one row per break recorded since this fix was defined,
   on the rank that owns the lower-tag atom: tag1 tag2 step time x y z ratio.
   See docs/fix_ice_beam_breaks.md.
------------------------------------------------------------------------- */

#ifndef ICEDEM_FIX_ICE_BEAM_BREAKS_H
#define ICEDEM_FIX_ICE_BEAM_BREAKS_H

#include "fix.h"
#include "ice_beam_breaks.h"

namespace LAMMPS_NS {

class FixIceBeamBreaks : public Fix, public IceBreakListener {
 public:
  static constexpr int NCOLS = 8;

  FixIceBeamBreaks(class LAMMPS *, int, char **);
  ~FixIceBeamBreaks() override;
  int setmask() override;
  void init() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  double memory_usage() override;

  void record(double tag1, double tag2, const double *x, double ratio) override;

 private:
  double **events = nullptr;
  int nevents = 0, maxevents = 0;
  bigint last_step = -1;
  int nlast = 0;
};

}    // namespace LAMMPS_NS

#endif
