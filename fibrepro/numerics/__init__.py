"""Numerical studies of the rod-chain integrators (book page "Numerics and performance").

* :mod:`.stability`: the largest stable step of each integrator over stiffness, number of
  rods and initial orientation, with the invariants of each run;
* :mod:`.dt_check`: the thesis variant's ensembles at the thesis's own step against the
  larger steps the ensembles use, and whether any verdict changes.
"""
