"""Every figure's ``judge`` pushed across each of its thresholds.

Each figure has a measured base (``BASE``) on which every one of its criteria clearly
holds. A row of ``CROSSINGS`` (the table ``tests/data/judge_crossings.yaml``) moves one
measured number to just above and just below the value where a criterion flips, and to
NaN, and states the verdict the finding must then have. The boundary values are the
thresholds the modules state, derived by hand from the criteria (not read from the
modules), so a changed threshold fails here. The Monte Carlo / numerical interval of a
verdict is checked on ``common`` itself.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import get_args

import pytest
import yaml

import fibrepro.figures.common as fc
from fibrepro.figures.common import Quantity as Q
from fibrepro.figures.registry import figure_module
from fibrepro.numerics import stability_findings

VARIANTS = ("thesis", "corrected")
#: the corrected variant with slender-body drag, a model of the shear figures
SLENDER = "corrected, slender-body"
HOLDS, NOT, UND, REF = "holds", "does not hold", "undecided", "reference-dependent"


def both(**values: float) -> dict[str, Q]:
    """The same numbers for both variants."""
    return {f"{v}/{k}": Q(x) for v in VARIANTS for k, x in values.items()}


def plain(**values: float) -> dict[str, Q]:
    return {k: Q(x) for k, x in values.items()}


STIFF = {"stiffness_0": Q(2e5), "stiffness_1": Q(1e4), "stiffness_2": Q(5e3),
         "bent_200000": Q(0.0), "bent_10000": Q(1.0), "bent_5000": Q(1.0), "span": Q(800.0)}

BASE = {
    "fig_validation_continuum": plain(rate_difference=1e-6, threshold_difference=1e-7,
                                      rates_compared=100.0, first_is_even=1.0, mu_1=123.5,
                                      mu_2=510.1),
    "fig_validation_growth": {
        **plain(**{"corrected/error": 5e-4, "corrected/order_min": 1.9,
                   "corrected/order_max": 2.0, "corrected/fit_deviation": 1e-5,
                   "corrected/fit_stderr": 1e-6, "thesis/fit_deviation": 1e-3,
                   "thesis/small_seed_deviation": 1e-3,
                   "thesis/small_seed_atan2_deviation": 1e-3, "corrected/inertia_excess": 0.02,
                   "corrected/threshold_error": 1.6e-4, "corrected/threshold_order": 1.9,
                   "corrected/threshold_fit_deviation": 1e-8,
                   "thesis/threshold_deviation": 1e-7, "mu1": 123.5,
                   "corrected/held_deviation": 1e-3, "corrected/held_error": 5e-3,
                   "corrected/held_stderr": 2e-4, "held_Nr": 20.0,
                   "threshold_Nr_max": 123.52, "Nr_max": 80.0, "Re_max": 0.1})},
    "fig_validation_shear": {**plain(growth_factor=10.0, thesis_dt_change=1e-4,
                                     **{"corrected/from_quasi_static": 0.05}),
                             **both(over_eq_3_1=0.5, over_steady=0.5),
                             **plain(**{f"{SLENDER}/over_eq_3_1": 0.2,
                                        f"{SLENDER}/over_steady": 0.5,
                                        f"{SLENDER}/from_quasi_static": 0.05,
                                        f"{SLENDER}/over_beads": 0.3})},
    "fig_validation_orbits": {**both(bent_above_eq_3_1=0.0, not_run=0.0),
                              **plain(runs=32.0, **{
                                  f"{SLENDER}/bent_above_eq_3_1": 0.0,
                                  f"{SLENDER}/not_run": 0.0,
                                  f"{SLENDER}/shortening_over_beads": 0.1,
                                  f"{SLENDER}/classes_changed": 3.0})},
    "fig_validation_drag": plain(**{
        "corrected/rigid_deviation": 1.5e-4, "beads_rigid_deviation": 7e-5,
        "corrected/eq_2_8_gap": 0.17, "corrected/eq_2_8_gap_falls": 1.0,
        "beads_eq_2_8_ratio": 1.7, "corrected/growth_error": 5e-3,
        "corrected/growth_order": 1.7, "corrected/period_ratio_min": 0.4,
        "corrected/period_ratio_max": 0.6, "Nr_max": 80.0}),
    "fig_3_1": {**plain(span=50.0, bent=0.0),
                **both(closure=0.01, C_variation=0.01, distance_eq_2_8=0.01,
                       distance_chain=0.01)},
    "fig_3_2": {**plain(a_rc=21.13, b_rc=4.75, a_bent=0.0, b_bent=1.0),
                **both(a_period=30.0, a_estimates=3.0, a_spread=0.01, a_distance_eq_2_8=0.01,
                       a_distance_chain=0.01, a_shortening_eq_2_8=0.0,
                       a_shortening_chain=0.0, b_period=60.0, b_estimates=3.0,
                       b_spread=0.01, b_distance_eq_2_8=1.0, b_distance_chain=1.0,
                       b_shortening_eq_2_8=0.3, b_shortening_chain=0.3)},
    "fig_3_3": {**plain(rc=4.71, contour_length=60.0, bent=1.0),
                **both(max_A_over_L=0.3, t_max_A_over_L=10.0, max_bending_angle=90.0,
                       min_length=0.3, max_out_of_plane=4.0, t_max_out_of_plane=12.0)},
    "fig_3_4": {**plain(period=4 * math.pi, span=40.0, eq_2_10_gap=0.5),
                **both(spread=1e-12, period_gap=1e-6, jeffery_distance=1e-6)},
    "fig_3_5": {**plain(bent=1.0, jeffery_doubles=0.0, jeffery_a22=0.06, jeffery_drift=0.0,
                        jeffery_spacing_eq_2_8=100.0, jeffery_spacing_chain=130.0),
                **both(spacing=60.0, shortening_eq_2_8=0.4, shortening_chain=0.5,
                       drift=0.3, late_a22=0.01, doubles=3.0)},
    "fig_3_6": {**plain(diameter=2.0, bent=1.0),
                **both(min_length=0.2, t_min_length=5.0, rebound=0.4, closest=0.5,
                       overlap_frames=3.0, pass_throughs=2.0, pass_throughs_run=4.0)},
    "fig_4_3": {**STIFF,
                **both(first_period_200000=270.0, first_period_10000=250.0,
                       first_period_5000=225.0, C_ratio_200000=1.0, C_ratio_10000=0.2,
                       C_ratio_5000=5.0, C0_200000=1.0, C0_10000=1.0, C0_5000=1.0,
                       distance_eq_2_8=0.01, distance_chain=0.01)},
    "fig_4_4": {**STIFF,
                **both(peak_200000=0.001, peak_10000=0.1, peak_5000=0.2,
                       peak_listing_200000=0.001, peak_listing_10000=0.1,
                       peak_listing_5000=0.2, flexed_200000=0.0, flexed_10000=0.4,
                       flexed_5000=0.2)},
    "fig_4_5": {**plain(stiffness_2e5=2e5, stiffness_1e4=1e4, stiffness_5e3=5e3,
                        bent_2e5=0.0, bent_1e4=1.0, bent_5e3=1.0, jeffery_drift_2e5=0.0,
                        jeffery_drift_1e4=0.0, jeffery_drift_5e3=0.0),
                **both(**{f"{c}_{k}": x for c in ("2e5", "1e4", "5e3") for k, x in (
                    ("spacing", 130.0), ("late_a22", 0.1), ("late_a33", 0.3),
                    ("gap_eq_2_8", 0.01), ("gap_chain", 0.01))}),
                **both(**{"2e5_drift": 0.0, "1e4_drift": -0.3, "5e3_drift": 0.3})},
    "fig_4_7": plain(E11_smallest_rise=0.01, E11_reached=0.99, ar_plateau=300.0,
                     E11_range=1.0, E22_range_ratio=0.01, nu12_range_ratio=0.01,
                     listing_pole_ar=float("nan"), listing_error=0.01),
    "fig_4_8": plain(E11_largest_step=-0.01, E11_loss=0.8, **{"E11_loss_0.05": 0.3},
                     E11_range=1.0, E22_range_ratio=0.01, nu12_min_inside=5.0,
                     nu12_min=0.3, A_over_L_nu12_min=0.1),
    "fig_4_10": both(a11_0=1 / 3, departure=0.0),
    "fig_4_11": {**plain(stiffness_5e3=5e3, bent_5e3=1.0),
                 **both(**{f"5e3_{k}": x for k, x in (
                     ("corr_E11_a11", 0.99), ("corr_E22_a22", 0.99), ("E11_up", 200.0),
                     ("E11_down", 0.0), ("E11_share_up", 1.0), ("E11_largest_relative", 0.2),
                     ("E22_up", 80.0), ("E22_down", 0.0), ("E22_share_up", 1.0),
                     ("E22_largest_relative", 0.1), ("corr_E11_gap_waviness", 0.95),
                     ("nu12_largest_relative", 0.01), ("frames", 300.0))})},
    "fig_4_12": {**plain(bent=1.0), **both(maxima=4.0, largest=0.3, t_largest=100.0)},
    "fig_tensor_models": both(
        ibof_gap_se=1.0, ibof_gap=0.01, a4_se=0.05, ibof_margin=0.03,
        **{f"half_ratio_{c}": x for c, x in (("linear", 3.0), ("quadratic", 2.0),
                                             ("hybrid", 2.0), ("ibof", 1.2),
                                             ("exact", 1.1))},
        **{f"a4_error_{c}": x for c, x in (("linear", 0.16), ("quadratic", 0.05),
                                           ("hybrid", 0.047), ("ibof", 0.01), ("exact", 0.01))},
        **{f"fit_ratio_{m}": 0.5 for m in ("folgar_tucker", "rsc", "strautins_latz")},
        folgar_tucker_C_I_2e3=0.0, rsc_C_I_2e3=0.0, rsc_kappa_rsc_2e3=1.0,
        strautins_latz_k_bend_2e3=0.0, voigt_reuss_gap=0.15, ci_flexible_minus_rigid=0.01,
        **{f"stiffness_error_{c}": x for c, x in (("linear", 0.2), ("quadratic", 0.2),
                                                  ("hybrid", 0.2), ("ibof", 0.005),
                                                  ("exact", 0.005))}),
    "fig_period_vs_stiffness": {**plain(grid_points=27.0), **both(moved=0.0),
                                **both(smallest_change=0.0, largest_change=-0.1,
                                       onset_gap=-0.1, points=27.0)},
    "numerics": {**plain(t_end=1000.0),
                 **both(runs=24.0, unstable=0.0, smallest_stable_step=1e-3)},
}

#: (figure, part of the claim, measured key, boundary, verdict just above, just below,
#: at NaN): the table tests/data/judge_crossings.yaml
CROSSINGS = [(figure, *row) for figure, rows in yaml.safe_load(
    (Path(__file__).parent / "data" / "judge_crossings.yaml").read_text(encoding="utf-8")
).items() for row in rows]


def judge(figure: str, measured: dict[str, Q]) -> list[fc.Finding]:
    module = stability_findings if figure == "numerics" else figure_module(figure)
    return module.judge(measured)


def finding(found: list[fc.Finding], claim: str, key: str) -> fc.Finding:
    variant = key.split("/", 1)[0] if "/" in key else None
    hits = [f for f in found if claim in f.claim and variant in (None, f.variant)]
    assert hits, (claim, key, [f.claim for f in found])
    return hits[0]


@pytest.mark.parametrize("figure", list(BASE))
def test_the_base_holds_everywhere(figure):
    found = judge(figure, BASE[figure])
    assert found and all(f.verdict == HOLDS for f in found), [
        (f.claim, f.variant, f.verdict) for f in found if f.verdict != HOLDS]


@pytest.mark.parametrize(("figure", "claim", "key", "boundary", "above", "below", "nan"),
                         CROSSINGS, ids=[f"{r[0]}-{r[2]}-{r[3]:g}" for r in CROSSINGS])
def test_crossing_a_threshold_flips_the_verdict(figure, claim, key, boundary, above, below,
                                                nan):
    step = 1e-6 * max(abs(boundary), 1e-3)
    for value, expected in ((boundary + step, above), (boundary - step, below),
                            (float("nan"), nan)):
        measured = {**BASE[figure], key: Q(value)}
        got = finding(judge(figure, measured), claim, key).verdict
        assert got == expected, (key, value, got)


def test_the_shear_onset_of_the_thesis_variant_is_converged_only_if_dt_says_so():
    for change, expected in ((1e-3, "yes"), (0.1, "no"), (float("nan"), "no")):
        measured = {**BASE["fig_validation_shear"], "thesis_dt_change": Q(change)}
        found = judge("fig_validation_shear", measured)
        assert {f.converged for f in found if f.variant == "thesis"} == {expected}
        assert {f.converged for f in found if f.variant == "corrected"} <= {"yes", "n/a"}


def test_every_verdict_value_occurs():
    seen = {row[k] for row in CROSSINGS for k in (4, 5, 6)}
    assert seen == set(get_args(fc.Verdict))


def test_same_direction_drifts_are_not_different_directions():
    measured = {**BASE["fig_4_3"], "thesis/C_ratio_10000": Q(5.0)}
    assert finding(judge("fig_4_3", measured), "different directions",
                   "thesis/x").verdict == NOT


def test_a_non_converged_verdict_says_so():
    found = judge("fig_3_5", BASE["fig_3_5"])
    thesis = [f for f in found if f.variant == "thesis"]
    corrected = [f for f in found if f.variant == "corrected"]
    assert {f.converged for f in thesis} == {"no"}
    assert {f.reading for f in thesis} == {"holds at the thesis's dt, not converged"}
    assert {f.reading for f in corrected} == {HOLDS}


def test_the_interval_combines_monte_carlo_and_numerical_error():
    q = Q(0.114, se=0.019, num=0.0)
    assert q.interval == pytest.approx((0.114 - 2 * 0.019, 0.114 + 2 * 0.019))
    assert fc.above(q, 0.1) == UND  # clears 0.1 by 0.7 SE: not enough
    assert fc.above(Q(0.3, se=0.03, num=0.04), 0.2) == UND  # 2 * 0.05 = 0.1 reaches 0.2
    assert fc.above(Q(0.31, se=0.03, num=0.04), 0.2) == HOLDS
    assert fc.below(Q(-0.161, se=0.024), -0.1) == HOLDS
    assert fc.below(Q(0.05, se=0.019), -0.1) == NOT


def test_references_disagreeing_or_undecided():
    assert fc.by_reference({"eq_2_8": HOLDS, "chain": HOLDS})[0] == HOLDS
    assert fc.by_reference({"eq_2_8": NOT, "chain": HOLDS})[0] == REF
    assert fc.by_reference({"eq_2_8": UND, "chain": HOLDS})[0] == UND
    assert "Eq. 2.8's cylinder: does not hold" in fc.by_reference(
        {"eq_2_8": NOT, "chain": HOLDS})[1]


def test_converged_only_where_the_thesis_variant_folds():
    assert fc.converged("corrected", fc.bends(2e3, 30)) == "yes"
    assert fc.converged("thesis", fc.bends(2e3, 30)) == "no"
    assert fc.converged("thesis", fc.bends(1e2, 30)) == "no"  # below Eq. 3.1's range
    assert fc.converged("thesis", fc.bends(2e5, 30)) == "yes"  # the checked stiff fibre
    assert fc.converged("thesis", fc.bends(1e4, 4)) == "yes"  # below its rc


def test_fig_4_11_is_judged_on_every_ensemble():
    one = BASE["fig_4_11"]
    two = {**one, **{k.replace("5e3", "2e3"): q for k, q in one.items()},
           "stiffness_2e3": Q(2e3), "thesis/2e3_corr_E11_a11": Q(0.5)}
    found = judge("fig_4_11", two)
    assert len(found) == 2 * len(judge("fig_4_11", one)) == 2 * 2 * 5
    soft = [f for f in found if "= 2000]" in f.claim]
    assert len(soft) == 10 and all("[ensemble" in f.claim for f in found)
    assert finding(soft, "follows a11", "thesis/x").verdict == NOT
    assert finding([f for f in found if "= 5000]" in f.claim], "follows a11",
                   "thesis/x").verdict == HOLDS


def test_the_numerical_error_from_a_refined_run():
    # first order, step halved: the error of q(h) is 2 |q(h) - q(h/2)| (Richardson)
    assert fc.refined(1.0, 0.9, 2.0).num == pytest.approx(0.2)
    assert fc.refined(1.0, 1.1, 10.0).num == pytest.approx(0.1 / 0.9)
    assert fc.refined(1.0, 0.9, 2.0, order=2).num == pytest.approx(0.1 / 0.75)
    assert math.isnan(fc.refined(1.0, float("nan"), 2.0).num)
    with pytest.raises(ValueError, match="ratio"):
        fc.refined(1.0, 0.9, 1.0)
    assert fc.converged_from(Q(1.0, 0.0, 0.01)) == "yes"
    assert fc.converged_from(Q(1.0, 0.0, 0.0101)) == "no"
    assert fc.converged_from(Q(0.0, 0.05, 0.04)) == "yes"  # below the sampling error
    assert fc.converged_from(Q(1.0, 0.0, float("nan"))) == "no"
    assert fc.converged_from(Q(float("nan"), 0.0, float("nan"))) == "n/a"  # not measured
    assert fc.converged_from(Q(1e-6, 0.0, 2e-5)) == "no"
    assert fc.converged_from(Q(1e-6, 0.0, 2e-5), resolution=1e-4) == "yes"
    assert fc.least_converged("yes", "n/a", "no") == "no"
    assert fc.least_converged("n/a", "n/a") == "n/a"


@pytest.mark.parametrize("figure", list(BASE))
def test_no_non_converged_row_reads_as_plain(figure):
    """Every row of every figure, converged or not: a "no" never reads holds / does not
    hold without saying so."""
    import dataclasses

    for f in judge(figure, BASE[figure]):
        g = dataclasses.replace(f, converged="no")
        assert g.reading not in (HOLDS, NOT)
        assert f.converged in get_args(fc.Converged)


def test_a_numerical_error_widens_the_derived_criteria():
    """Fig. 4.4: the rise 0.1 -> 0.2 of the largest A/L is 1.0; an error of 0.06 in the
    softer peak carries 0.06 / 0.1 = 0.6 into it, so 2 x 0.6 reaches below 0: undecided;
    an error of 0.2 in the time in flexure makes 0.4 - 0.2 = 0.2 undecided too."""
    rise = {**BASE["fig_4_4"], "corrected/peak_5000": Q(0.2, 0.0, 0.06)}
    assert finding(judge("fig_4_4", rise), "largest waviness", "corrected/x").verdict == UND
    assert finding(judge("fig_4_4", rise), "largest waviness",
                   "corrected/x").estimate.num == pytest.approx(0.6)
    flex = {**BASE["fig_4_4"], "corrected/flexed_5000": Q(0.2, 0.0, 0.2)}
    assert finding(judge("fig_4_4", flex), "more time", "corrected/x").verdict == UND
    assert finding(judge("fig_4_4", flex), "more time", "corrected/x").converged == "no"


# ----------------------------------------------------------- ensembles: the dt check's error
def _with_check(status: str = "", column: str = "check", values=(0.076, 0.114),
                refined: int = 1, name: str = "drift"):
    """An ensemble figure's artifact carrying one dt-check row (step_error.attach's
    layout): ``name`` at dt = 0.01 (the ensembles' run) and 0.001 (the check)."""
    import numpy as np
    import xarray as xr

    from fibrepro.figures import step_error as se

    ds = xr.Dataset(attrs={se.STATUS: status, se.COLUMN: "" if status else column})
    if status:
        return ds
    return ds.assign(
        step_error_quantity=("step_error_row", [name]),
        step_error_value=(("step_error_row", "step_error_run"), [list(values)]),
        step_error_step=(("step_error_row", "step_error_run"), [[0.01, 0.001]]),
        step_error_refined=("step_error_row", np.array([refined], dtype=np.int8)),
    ).assign_coords(step_error_run=["ensembles", "check"])


NAN = float("nan")
#: (case, artifact arguments, build value, expected num, start of num_from)
STEP_ERRORS = [
    ("build at the check's step", {}, 0.114, 0.038, "dt check"),
    ("build at the ensembles' step", {"column": "ensembles"}, 0.076, 0.038, "dt check"),
    ("the check's value at the build's step differs: stale", {}, 0.2, 0.0,
     "not estimated: the published dt check is stale"),
    ("case not rerun", {"refined": 0}, 0.114, 0.0, "not estimated: the dt check did not"),
    ("number not in the check", {"name": "spacing"}, 0.114, 0.0,
     "not estimated: the dt check has no such"),
    ("not measured at the other step", {"values": (NAN, 0.114)}, 0.114, NAN, "dt check"),
    ("no published check", {"status": "not estimated: no published dt check (x)"}, 0.114,
     0.0, "not estimated: no published"),
]


@pytest.mark.parametrize(("case", "kwargs", "value", "num", "source"), STEP_ERRORS,
                         ids=[r[0] for r in STEP_ERRORS])
def test_the_dt_check_gives_the_ensembles_numerical_error(case, kwargs, value, num, source):
    from fibrepro.figures import step_error as se

    m = {"bent": Q(1.0), "thesis/drift": Q(value, 0.019), "corrected/drift": Q(0.3, 0.02)}
    got = se.apply(m, _with_check(**kwargs))
    q = got["thesis/drift"]
    assert q.value == value and q.se == 0.019
    assert (math.isnan(q.num) and math.isnan(num)) or q.num == pytest.approx(num), case
    assert q.num_from.startswith(source), q.num_from
    assert got["corrected/drift"].num == 0.0
    assert got["corrected/drift"].num_from == se.CORRECTED
    assert got["bent"] == m["bent"]  # no variant: left alone
    # an artifact of no ensemble figure: nothing changes
    assert se.apply(m, _with_check().drop_attrs()) == m


#: Fig. 3.5's drift toward C = infinity (threshold 0.1 rad) measured at 0.3 +- 0.019 with
#: the dt check's value at the other step: (that value, verdict, converged, reading). The
#: error is |other - 0.3|; the interval 0.3 -+ 2 hypot(0.019, error); converged when the
#: error is at most the SE (0.019) or 1 % of 0.3.
DRIFT_WITH_ERROR = [
    (0.3, HOLDS, "yes", HOLDS),              # no difference
    (0.309, HOLDS, "yes", HOLDS),            # 0.009 < SE
    (0.25, HOLDS, "no", "holds at the thesis's dt, not converged"),  # 0.3 - 0.107 > 0.1
    (0.2, UND, "no", UND),                   # 0.3 - 0.204 < 0.1
    (NAN, UND, "no", UND),                   # unknown error: undecided, not converged
]


@pytest.mark.parametrize(("other", "verdict", "converged", "reading"), DRIFT_WITH_ERROR)
def test_the_dt_check_error_decides_converged_and_widens_the_interval(other, verdict,
                                                                       converged, reading):
    from fibrepro.figures import step_error as se

    ds = _with_check(values=(other, 0.3))
    m = {**BASE["fig_3_5"], "thesis/drift": Q(0.3, 0.019)}
    found = se.settle(judge("fig_3_5", se.apply(m, ds)), ds)
    f = finding(found, "shear plane", "thesis/x")
    assert (f.verdict, f.converged, f.reading) == (verdict, converged, reading), other
    assert f.estimate.num_from.startswith("dt check")
    # the corrected variant: not estimated, its converged from the judge
    g = finding(found, "shear plane", "corrected/x")
    assert g.estimate.num_from == se.CORRECTED and g.converged == "yes"
    # without a check the thesis variant keeps the judge's rule (it folds: not converged)
    bare = _with_check(status="not estimated: no published dt check (x)")
    h = finding(se.settle(judge("fig_3_5", se.apply(m, bare)), bare), "shear plane",
                "thesis/x")
    assert h.converged == "no" and h.estimate.num == 0.0
    assert h.estimate.num_from.startswith("not estimated")


#: Fig. 3.5's drift toward C = infinity (threshold 0.1 rad) of the corrected variant,
#: 0.3 +- 0.019, with the tolerance check's subsample values (subset x run: the build's
#: tolerance, a tenth of it): (values, verdict, converged). num = 10/9 of the largest
#: change over the subsample and its halves; converged when num <= SE (0.019) or 1 % of
#: 0.3; the interval 0.3 -+ 2 hypot(0.019, num) against 0.1.
CORRECTED_DRIFT = [
    ([[0.3, 0.3], [0.3, 0.3], [0.3, 0.3]], HOLDS, "yes"),          # num 0
    ([[0.3, 0.31], [0.3, 0.31], [0.3, 0.31]], HOLDS, "yes"),       # num 0.011 < SE
    ([[0.3, 0.3], [0.3, 0.36], [0.3, 0.24]], HOLDS, "no"),         # halves: num 0.067
    ([[0.3, 0.21], [0.3, 0.21], [0.3, 0.21]], UND, "no"),          # num 0.1: 0.3 - 0.204
    ([[NAN, 0.3], [0.3, 0.3], [0.3, 0.3]], HOLDS, "yes"),          # not on the subsample
]


@pytest.mark.parametrize(("values", "verdict", "converged"), CORRECTED_DRIFT)
def test_the_tolerance_check_decides_the_corrected_variants_converged(values, verdict,
                                                                      converged):
    import numpy as np

    from fibrepro.figures import step_error as se
    from fibrepro.numerics import tol_check as tc

    ds = tc.attach(_with_check(values=(0.3, 0.3)), ["drift"], np.array([values]), 10.0, 50)
    m = {**BASE["fig_3_5"], "corrected/drift": Q(0.3, 0.019)}
    found = se.settle(judge("fig_3_5", se.apply(m, ds)), ds)
    g = finding(found, "shear plane", "corrected/x")
    assert (g.verdict, g.converged) == (verdict, converged), values
    if np.isnan(values[0][0]):  # stated, and the judge's converged stands
        assert g.estimate.num == 0 and g.estimate.num_from.startswith("not estimated")
    else:
        assert g.estimate.num_from.startswith(tc.FROM_TOLERANCE)
        assert g.reading == (verdict if converged == "yes" else
                             f"{verdict} at its tolerance, not converged"
                             if verdict != UND else UND)


def test_a_start_value_stays_not_applicable_and_a_combined_estimate_says_so():
    from fibrepro.figures import step_error as se

    ds = _with_check(values=(0.34, 0.34), name="departure")
    m = {**BASE["fig_4_10"], "thesis/departure": Q(0.34, 0.01)}
    f = finding(se.settle(judge("fig_4_10", se.apply(m, ds)), ds), "isotropic", "thesis/x")
    assert f.converged == "n/a" and f.estimate.num_from.startswith("dt check")
    combined = fc.Finding(claim="c", variant="thesis", verdict=HOLDS, estimate=Q(1.0),
                          criterion="c", converged="no")
    assert se.settle([combined], ds)[0].estimate.num_from.startswith(
        "not estimated: the estimate combines")
    assert se.settle([combined], ds.drop_attrs())[0] == combined  # not an ensemble figure


def test_the_smaller_of_two_numbers_keeps_its_numerical_error():
    """Fig. 4.11's "follows": the smaller correlation, 0.95 with an error of 0.03 from the
    dt check, is the estimate whole: 0.95 - 2 x 0.03 = 0.89 reaches below 0.9: undecided."""
    err = Q(0.95, 0.0, 0.03, "dt check: the difference between dt = 0.01 and dt = 0.001")
    m = {**BASE["fig_4_11"], "thesis/5e3_corr_E22_a22": err}
    f = finding(judge("fig_4_11", m), "follows a11", "thesis/x")
    assert f.estimate == err and f.verdict == UND
    assert fc.smallest([Q(2.0, 0.1), Q(1.0, 0.2, 0.3, "s")]) == Q(1.0, 0.2, 0.3, "s")
    assert fc.largest([1.0, 3.0]) == Q(3.0)
    assert math.isnan(fc.smallest([Q(1.0), Q(float("nan"))]).value)
    assert math.isnan(fc.largest([]).value)
