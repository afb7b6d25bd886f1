#!/bin/bash
# one process at a time: the feed-in check, then the study's L = 10 m realisations
cd "$(dirname "$0")/../../.."
R=input_decks/ridge_3d/results
for a in 60 30; do
  d=$R/feed_check/active$a; mkdir -p $d
  if ! grep -q "ridge_3d: done" $d/log.lammps 2>/dev/null; then
    (cd $d && nice -n 10 ../../../../../scripts/lmp-ice -in ../../../in.ridge_3d -var L 4 -var sheet_len 60 -var active_len $a -var delta 5 -var thermo_every 2000 -log log.lammps -screen none)
  fi
done
scripts/python-ice -m icedem.ridge study --size full --lengths 10 --realisations 2 --nice 10
