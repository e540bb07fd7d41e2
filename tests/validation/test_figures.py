"""Figure-level checks of the validation figures on small grids: artifacts, renders, verdicts."""

from __future__ import annotations

import copy

import numpy as np

import fibrepro.figures.common as fc
import fibrepro.figures.fig_validation_continuum as continuum
import fibrepro.figures.fig_validation_growth as growth_fig
from fibrepro.elastica import thresholds


def test_growth_figure_on_the_ci_grid(ci_config, tmp_path) -> None:
    ds = growth_fig.compute(ci_config)
    # second-order convergence of the corrected chain between the two CI rod counts
    order = growth_fig.observed_orders(ds)
    assert np.all((order > 1.8) & (order < 2.2))
    # the chain's rigid rotation rate is 2 (1 - 1/Nr^2) (inertia at Re = 1e-5 ~ 1e-6)
    np.testing.assert_allclose(ds["rigid_rotation"], ds["rigid_rotation_expected"], rtol=1e-4)
    found = fc.findings(growth_fig, ds)

    def verdict(start: str) -> str:
        return next(f.verdict for f in found if f.claim.startswith(f"Validation: {start}"))

    assert verdict("the rate fitted to a seeded run") == "holds"
    assert verdict("the chain's error against the elastica falls at second") == "holds"
    assert verdict("the thesis variant's seeded bending mode") == "holds"
    # the chain's own thresholds: each variant's seeded fits buckle where the corrected
    # chain's Jacobian does, the Jacobian's threshold falls towards mu1 as Nr grows
    assert verdict("the thesis variant buckles in planar extension") == "holds"
    assert verdict("the threshold root-found") == "holds"
    error = growth_fig.threshold_errors(ds)
    assert np.all(np.diff(error) < 0) and error[-1] < 5e-3
    assert "| elastica | $\\mu_1 = 123.50" in growth_fig.threshold_table(ds)
    # held at 45 degrees in shear (N = 2 beads per rod on the CI grid): half the chain's own
    # planar-extension rate, to the fit's accuracy
    assert verdict("held at 45 degrees in simple shear, its orientation frozen") == "holds"
    assert int(ds.attrs["held_ar"]) // int(ds.attrs["held_Nr"]) == 2
    paths = [str(tmp_path / "g.png")]
    growth_fig.render(ds, paths)
    assert (tmp_path / "g.png").stat().st_size > 0


def test_continuum_figure_on_a_small_grid(ci_config, tmp_path) -> None:
    config = copy.deepcopy(ci_config)
    section = config[continuum.NAME]
    section.update(mu={"start": 3.0e1, "stop": 3.0e3, "num": 3}, thresholds=1)
    ds = continuum.compute(config)
    found = fc.findings(continuum, ds)
    assert found[0].verdict == "holds"  # the two discretisations agree to 1e-4
    assert found[-1].verdict == "holds"  # the first mode to buckle is the C mode
    # the rigid motions grow at 1 (even) and 2 (odd) on every grid and drag ratio
    for parity, rate in (("even", 1.0), ("odd", 2.0)):
        rates = ds["rate"].sel(discretisation="finite_difference", parity=parity).values
        assert np.all(np.abs(rates - rate).min(axis=-1) < 1e-6), parity
    continuum.render(ds, [str(tmp_path / "c.png")])
    assert (tmp_path / "c.png").stat().st_size > 0


def test_shear_figure_on_the_ci_grid(ci_config, tmp_path) -> None:
    import fibrepro.figures.fig_validation_shear as shear

    ds = shear.compute(ci_config)
    G = float(ds.attrs["growth_factor"])
    E, F = ds["evaluated_stiffness"].values, ds["evaluated_factor"].values
    low, high = ds["onset_low"].values[..., None], ds["onset_high"].values[..., None]
    done = np.isfinite(E)
    # the bracket is what the runs say: softer ends buckle, stiffer ones do not
    assert np.all(F[done & (E <= low)] > G) and np.all(F[done & (E >= high)] <= G)
    # the steady line is the continuum's first threshold held at eps_dot = 1/2
    ar = ds["aspect_ratio"].values
    np.testing.assert_allclose(ds["steady"].sel(drag_law="beads"), 96.0 * ar**4 / 123.50,
                               rtol=1e-4)
    # with slender-body drag: 4 zeta_perp (2 ar)^4 / (2 mu1), zeta_perp = 4 / (ln 2ar + 1/2)
    # (Keller & Rubinow), mu1 the elastica's at the drag ratio (ln 2ar + 1/2) / (2 ln 2ar - 1)
    log = np.log(2.0 * ar)
    ratio = (log + 0.5) / (2.0 * (log - 0.5))
    mu1 = [thresholds.threshold(float(r), "even", 1) for r in ratio]
    np.testing.assert_allclose(ds["steady"].sel(drag_law="slender_body"),
                               2.0 * 4.0 / (log + 0.5) * (2.0 * ar) ** 4 / mu1, rtol=1e-10)
    # under the mapping (mu = 192 eps_dot ar^4 / E at any N = ar / Nr) the corrected
    # chain's growth factor at the same E / ar^4 is the same for every aspect ratio
    names = list(ds["variant"].values)
    c = F[names.index("corrected")]
    np.testing.assert_allclose(c[1:], np.broadcast_to(c[0], c[1:].shape), rtol=1e-4)
    # each corrected model's bracket holds its own quasi-static elastica onset (the
    # continuum puts it at mu1 / m0* = 0.44 (beads) and 0.40 (slender) of the steady line)
    for name in ("corrected", "corrected, slender-body"):
        v = names.index(name)
        q = shear.own(ds, "quasi_static")[v]
        assert np.all((ds["onset_low"].values[v] <= q) & (q <= ds["onset_high"].values[v]))
    # the slender-body chain's lower drag across (zeta_perp 1.1 and 0.95 against 3) gives
    # a smaller mu at the same stiffness: it buckles only when softer
    s = names.index("corrected, slender-body")
    assert np.all(ds["onset_high"].values[s] < ds["onset_high"].values[names.index("corrected")])
    found = fc.findings(shear, ds)
    assert len(found) == 9
    assert {f.variant for f in found} == set(names)
    assert "| 10 |" in shear.onsets(ds)
    assert "corrected, slender-body / corrected" in shear.drag_change(ds)
    shear.render(ds, [str(tmp_path / "s.png")])
    assert (tmp_path / "s.png").stat().st_size > 0


def test_orbit_figure_on_the_ci_grid(ci_config, tmp_path) -> None:
    import fibrepro.figures.fig_validation_orbits as orbits
    from fibrepro.validation import orbit_class

    ds = orbits.compute(ci_config)
    code = ds["orbit_class"].values
    assert np.all(code >= 0)  # every run stable on this grid
    # the stored numbers give the stored class
    for idx in np.ndindex(code.shape):
        assert code[idx] == orbit_class.classify(float(ds["min_end_to_end"].values[idx]),
                                                 int(ds["sign_changes"].values[idx]),
                                                 float(ds["excursion"].values[idx]))
    # stiffer chains shorten less over the flip (each variant, each aspect ratio)
    assert np.all(np.diff(ds["min_end_to_end"].values, axis=-1) > 0)
    # the stiffest run of the grid (twice the steady threshold) stays rigid, the softest
    # (a twentieth of it) does not
    assert np.all(code[..., -1] == 0) and np.all(code[..., 0] != 0)
    # at the same stiffness and aspect ratio the slender-body chain (smaller mu: drag
    # across 1.1 against the beads' 3) shortens less than the bead chain wherever it bends
    names = list(ds["variant"].values)
    short = 1.0 - ds["min_end_to_end"].values
    bent = code[names.index("corrected")] > 0
    assert np.all(short[names.index("corrected, slender-body")][bent]
                  < short[names.index("corrected")][bent])
    found = fc.findings(orbits, ds)
    assert len(found) == len(ds["variant"]) + 1
    assert found[-1].verdict == "holds"
    assert "| corrected, slender-body |" in orbits.class_table(ds)
    orbits.render(ds, [str(tmp_path / "o.png")])
    assert (tmp_path / "o.png").stat().st_size > 0
def test_drag_figure_on_the_ci_grid(ci_config, tmp_path) -> None:
    """fig_validation_drag on the CI grid against independent references: the simulated
    stiff chains' periods against the closed-form rigid limits of both drag laws
    (rodchain.rigid_limit), the Nr = 10 fibre at 2e3 (still straight) against the same,
    the continuum at the slender-body drag ratio (Keller-Rubinow coefficients, written out
    here) and the chain's error against it falling with Nr."""
    import fibrepro.figures.fig_validation_drag as drag_fig
    from fibrepro.rodchain.rigid_limit import chain_period, slender_chain_period

    ds = drag_fig.compute(ci_config)
    rods = ds["rigid_Nr"].values
    beads, slender = (list(ds["drag_law"].values).index(k) for k in ("beads", "slender_body"))
    np.testing.assert_allclose(ds["rigid_period"].values[beads], chain_period(rods), rtol=5e-4)
    np.testing.assert_allclose(ds["rigid_period"].values[slender], slender_chain_period(rods),
                               rtol=5e-4)
    Nr = int(ds.attrs["period_Nr"])
    np.testing.assert_allclose(ds["flexible_period"].values[:, 0],
                               [chain_period(Nr), slender_chain_period(Nr)], rtol=2e-3)
    log = np.log(2.0 * ds["growth_Nr"].values)
    np.testing.assert_allclose(ds["drag_ratio"].values, (log + 0.5) / (2 * (log - 0.5)),
                               rtol=1e-12)
    error = np.abs(ds["linear"].values - ds["continuum"].values)
    assert np.all(error[-1] < 0.5 * error[0])
    found = fc.findings(drag_fig, ds)
    assert found[0].verdict == "holds"  # the derived rigid limit
    assert found[-1].verdict == "holds"  # the drag law halves the stiff period at Nr = 10
    drag_fig.render(ds, [str(tmp_path / "d.png")])
    assert (tmp_path / "d.png").stat().st_size > 0
