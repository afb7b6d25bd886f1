/* -*- c++ -*- ----------------------------------------------------------
   IceDEM for LIGGGHTS: fix ice/beam/breaks, the record of broken ice/beam
   bonds, with the LAMMPS adapter's syntax and outputs
   (docs/fix_ice_beam_breaks.md):

     fix ID group ice/beam/breaks

   scalar: broken ice/beam bonds in the system now; vector [1] breaks
   recorded since the fix was defined, [2] on the last step; local array,
   one row per break: tag1 tag2 step time x y z ratio.
------------------------------------------------------------------------- */

#ifndef ICEDEM_LIGGGHTS_FIX_ICE_BEAM_BREAKS_H
#define ICEDEM_LIGGGHTS_FIX_ICE_BEAM_BREAKS_H

#include "fix.h"
#include "lammps/ice_beam_breaks.h"

namespace LAMMPS_NS {

class FixIceBeamBreaks : public Fix, public IceBreakListener {
 public:
  static constexpr const char *STYLE = "ice/beam/breaks";
  static constexpr int NCOLS = 8;
  FixIceBeamBreaks(class LAMMPS *, int, char **);
  ~FixIceBeamBreaks();
  int setmask() { return 0; }
  void init();
  double compute_scalar();
  double compute_vector(int);
  double memory_usage();
  void record(double tag1, double tag2, const double *x, double ratio);

 private:
  double **events = nullptr;
  int nevents = 0, maxevents = 0, nlast = 0;
  bigint last_step = -1;
};

}    // namespace LAMMPS_NS

#endif
