"""Frames of the corrected rod chain from ODE states (fibrepro.rodchain.frames).

:func:`~fibrepro.rodchain.frames.ode_run` must give what :func:`~fibrepro.rodchain.simulate`
gives, at the same times and from the same initial condition (a straight fibre at rest
along ``p0``, the mirror-symmetric body vector, at the origin), so that a figure reads
either the same way; the scheme is first order, so they agree to its error.
"""

from __future__ import annotations

import numpy as np

from fibrepro.rodchain import RodChainParameters, kernels, simulate
from fibrepro.rodchain.frames import (
    BODY_INTERVAL,
    body_vectors,
    chain_centres,
    ode_run,
    rod_centres,
)
from fibrepro.rodchain.integrators import integrate
from fibrepro.rodchain.ode import Layout
from fibrepro.shapes import listing_waviness


def test_the_frames_are_those_of_the_scheme():
    """:func:`ode_run` gives :func:`simulate`'s variables, at the same times, from the same
    start; on a bending oblique fibre they agree with the scheme at dt = 1e-4 to its
    first-order error (measured 5e-5 in p, 6e-5 in u, 4e-4 radii in r), and the body
    vectors carried between frames give the integrated twist back exactly."""
    base = {"Nr": 10, "N": 1, "Re": 0.1, "stiffness": 1e2, "nu": 0.3, "t_end": 20.0,
            "variant": "corrected"}
    p0 = np.array([0.5, 0.5, 2**-0.5])
    params = RodChainParameters(dt=1e-3, save_every=100, **base)
    ds, stats = ode_run(params, p0, "radau", rtol=1e-8, atol=1e-8)
    scheme = simulate(RodChainParameters(dt=1e-4, save_every=1000, **base), p0)
    assert stats.n_steps > 0 and ds.attrs["integrator"] == "radau"
    assert ds.attrs["n_steps"] == stats.n_steps and ds.attrs["total_rhs"] == stats.total_rhs
    assert set(ds.data_vars) == set(scheme.data_vars)
    np.testing.assert_allclose(ds["time"].values, scheme["time"].values, atol=1e-12)
    for name, tol in (("p", 2e-4), ("u", 2e-4), ("r", 2e-3), ("rm", 1e-12),
                      ("p_end_to_end", 2e-4), ("end_to_end_length", 1e-4)):
        assert ds[name].dims == scheme[name].dims
        assert float(np.abs(ds[name] - scheme[name]).max()) < tol, name
    # measured 1.4e-7; the listing's waviness takes its signs from u
    w, w_scheme = (listing_waviness(d["r"].values, d["p"].values, d["u"].values, 1)
                   for d in (ds, scheme))
    assert np.nanmax(np.abs(w - w_scheme)) < 1e-5
    # the body vectors: unit, normal to their rods, with the state's twist
    Y, _ = integrate(params, p0, "radau", t_eval=ds["time"].values, rtol=1e-8, atol=1e-8)
    state = Layout(10).unpack(Y)
    u, p = ds["u"].values, ds["p"].values
    np.testing.assert_allclose(np.linalg.norm(u, axis=-1), 1.0, atol=1e-14)
    assert np.abs(np.sum(u * p, axis=-1)).max() < 1e-14
    theta = np.zeros(10)
    for k in range(0, ds.sizes["time"], 17):
        kernels.twist_angles(p[k], u[k], theta)
        np.testing.assert_allclose(theta[1:], state["theta"][k], atol=1e-12)
    # the rod centres: the kernels' placement about the centre of mass
    r = np.empty((10, 3))
    kernels.centre_of_mass_chain(state["x_cm"][50], state["p"][50], 1.0, r)
    np.testing.assert_allclose(ds["r"].values[50], r, atol=1e-12)
    np.testing.assert_allclose(chain_centres(state["x_cm"], state["p"], 1.0),
                               ds["r"].values, atol=1e-12)
    assert np.all(rod_centres(p, 1.0)[:, 0] == 0.0)  # the ensembles' placement


def test_body_vectors_carried_over_the_saved_frames_converge_at_second_order():
    """Rod 1's body vector carried over frames h apart: halving h from 0.08 to 0.04 divides
    the difference from a carry over 0.005 by about 4 (measured 3.9; 4.7 and 4.2 for the
    halvings before and after)."""
    params = RodChainParameters(Nr=6, N=1, Re=0.1, stiffness=3e2, nu=0.3, dt=1e-3,
                                t_end=10.0, save_every=1, variant="corrected")
    p0 = np.array([0.5, 0.5, 2**-0.5])
    t = np.arange(0, 10001) * 1e-3
    Y, _ = integrate(params, p0, "radau", t_eval=t, rtol=1e-10, atol=1e-10)
    s = Layout(6).unpack(Y)
    u0 = np.array([0.0, 1.0, 0.0]) - 0.5 * p0
    u0 /= np.linalg.norm(u0)

    def carried(every):
        k = slice(None, None, every)
        return body_vectors(t[k], s["p"][k], s["omega"][k], s["theta"][k], u0)[-1]

    fine = carried(5)
    d = [float(np.linalg.norm(carried(e) - fine, axis=-1).max()) for e in (80, 40)]
    assert 3.0 < d[0] / d[1] < 5.0, d
    assert BODY_INTERVAL <= 0.01
