"""Numerical studies of the rod-chain integrators (book page "Numerics and performance").

Modules
-------
stability
    One run of an integrator on one fibre, the 1-2-5 ladder of fixed steps and the
    largest stable step of each integrator, with the invariants of each run.
stability_map
    The map over stiffness, number of rods and initial orientation as xarray Datasets
    (one Snakemake job per integrator and ``Nr``) and the long rechecks.
stability_tables
    The merged map as the Numerics page's tables (kept apart so that restyling them does
    not rerun the map).
stability_findings
    The thesis's claim on its time step (Sec. 3.1), decided on the map.
dt_check
    The thesis variant's ensembles at the thesis's own step against the larger steps the
    ensembles use, and whether any verdict changes.
work_precision
    The work-precision benchmark's summary as the page's table.
plots
    The page's figures: the stability map and the work-precision diagram.
"""
