"""3D ridge-length study: run input_decks/ridge_3d and analyse it (``python -m icedem.ridge``).

After Muchow & Polojärvi (2024) and its ridge-length companion study ("Discrete element
simulations on pressure ridge formation: how the length-inclusion facilitates new research
avenues"): the ridging force per ridge length F/L against the ice pushed δ, its statistics
over a δ window for several realisations per ridge length, where along the ridge the sheet
fails, the ridge's geometry, and how rubble particles come to rest and move again.

* :mod:`icedem.ridge.runs`: one run, fresh or resumed from its restart file; the study's
  realisations; where each run stands.
* :mod:`icedem.ridge.records`: force and energy records, their statistics and the energy budget.
* :mod:`icedem.ridge.rubble`: rest and reactivation, and ridge geometry, from unwrapped dumps.
* :mod:`icedem.ridge.study`: the analysis of all runs (``analyse``): statistics, tables, figures.
"""

from icedem.ridge.records import (energy_budget, first_contact, first_peak_ratio, force_statistics,
                                  read_energy, read_force)
from icedem.ridge.runs import (DECK, REALISATIONS, SIZES, DeckParams, checkpoint, run_dir, run_one,
                               seed_of, status, variables_for)

__all__ = ["DECK", "REALISATIONS", "SIZES", "DeckParams", "checkpoint", "energy_budget",
           "first_contact", "first_peak_ratio", "force_statistics", "read_energy", "read_force", "run_dir", "run_one", "seed_of",
           "status", "variables_for"]
