"""MDAnalysis post-processing of IceDEM decks.

Each step has a command-line entry point (``python -m icedem.analysis.<step> --help``):

* :mod:`~icedem.analysis.readers`   data and dump files as MDAnalysis Universes; summary
* :mod:`~icedem.analysis.record`    a two-floe record: peak force, post-failure force, stages
* :mod:`~icedem.analysis.fit`       K_Ic from peak force against thickness, F = K h^(3/2)
* :mod:`~icedem.analysis.snapshots` pictures of dump frames, coloured by broken bonds
* :mod:`~icedem.analysis.localisation` floe-scale field: direction-independent localisation
  measures (D2min, ridged volume, failed-contact clustering) with nulls (a library, no CLI)
"""
