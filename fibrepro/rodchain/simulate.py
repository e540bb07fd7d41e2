"""Run the rod-chain model: input checks, the time loop, saved frames as an xarray Dataset.

``simulate`` advances one fibre with the numba kernels of
:mod:`fibrepro.rodchain.kernels`; ``simulate_ensemble`` advances many fibres with the
same parameters in parallel (:func:`fibrepro.rodchain.kernels.simulate_many`, or for the
thesis variant the lockstep batches of :mod:`fibrepro.rodchain.lockstep`). Both start
from a straight fibre at rest, by default at the origin (Appendix A, initial_condition).
The variant (``params.variant``) selects the listing's equations or the corrected ones;
``fixes=`` applies a chosen subset of the corrections instead (ablation runs).

Saved frames. Appendix A saves the initial state and then the states after steps
``s - 1, 2 s - 1, ...`` (``s = save_every``; ``t = 0.099, 0.199, ...`` for its ``s = 100``,
``dt = 1e-3``): ``listing_save_rows=True`` reproduces that. The default saves after steps
``0, s, 2 s, ...`` (``t = 0, 0.1, 0.2, ...``).

Stability. The scheme is explicit (Eqs. 2.78, 2.82) and its stable step shrinks as the
fibre stiffens: the thesis uses ``dt = 1e-3`` at ``E / (eta gamma_dot) = 2e5``. The kernels
check ``|omega_i|`` after every step; a NaN or a value above ``omega_bound`` (default
1e3 flow units, i.e. a rod turning by a radian per step at ``dt = 1e-3``) stops the run with
:class:`RodChainUnstable`. No NaN is ever returned. With the ``"centre"`` fix the centre of
mass relaxes to the local flow at the rate ``3 pi / Re`` by an explicit step, stable for
``dt < 2 Re / (3 pi)`` (0.021 at ``Re = 0.1``); the same bound then applies to its slip
``|v_cm - kappa . r_cm|`` (radii per flow unit), which also catches that instability.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import xarray as xr
from numpy.typing import ArrayLike, NDArray

from fibrepro.checks import real_array, unit_tolerance
from fibrepro.shapes import end_to_end

from . import kernels, lockstep
from .parameters import RodChainParameters, check_fixes

#: tolerance on |p0| - 1 (and on |u0| - 1, u0 . p0) before an input is rejected
UNIT_TOLERANCE = 1e-12
#: default bound on the rods' angular velocity, in flow units (gamma_dot)
OMEGA_BOUND = 1.0e3


class RodChainUnstable(RuntimeError):
    """The explicit time integration blew up (NaN or ``|omega| > omega_bound``).

    With the ``"centre"`` fix, also when the centre's slip ``|v_cm - kappa . r_cm|``
    exceeds ``omega_bound``.
    """

    def __init__(self, time: float, dt: float, step: int, omega_bound: float,
                 fibre: int | None = None) -> None:
        self.time, self.dt, self.step, self.omega_bound, self.fibre = (
            time, dt, step, omega_bound, fibre)
        which = "" if fibre is None else f"fibre {fibre}: "
        super().__init__(
            f"{which}rod-chain integration unstable at t = {time:.6g} (step {step}) with "
            f"dt = {dt:g}: an angular velocity (or, with the centre-of-mass fix, the "
            f"centre's slip through the fluid) exceeded {omega_bound:g} or became NaN. Use a "
            "smaller dt; the thesis's explicit scheme is stable only up to dt ~ 1e-3 at "
            "E/(eta gamma_dot) = 2e5, and stiffer fibres need smaller steps.")


def _unit_vector(name: str, value: ArrayLike) -> NDArray[np.float64]:
    """A finite real unit 3-vector to ``UNIT_TOLERANCE`` (float64) or four ulps of a less
    precise input type (:func:`fibrepro.checks.unit_tolerance`), as float64."""
    try:
        x = real_array(value, name)
    except ValueError as error:
        raise ValueError(f"{name} must be a 3-vector of finite numbers: {error}") from None
    if x.shape != (3,):
        raise ValueError(f"{name} must have shape (3,), got {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{name} must be finite, got {x}")
    norm = float(np.linalg.norm(x))
    tol = unit_tolerance(value, UNIT_TOLERANCE)
    if abs(norm - 1.0) > tol:
        raise ValueError(f"{name} must be a unit vector (| |{name}| - 1 | <= "
                         f"{tol:g}), got |{name}| = {norm!r}")
    return x


def symmetric_body_vector(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """A unit vector normal to the unit vector ``p``, chosen mirror-symmetrically in ``x2``.

    The normalised component of ``e2`` normal to ``p``, or, when ``|p_2| > 1/sqrt 2``
    (``p`` nearer ``e2`` than the ``x1``-``x3`` plane), that of ``e1``; the component
    kept has length at least ``1/sqrt 2``, so the choice is well conditioned. The
    corrected variant's default ``u0``. Under the mirror ``M = diag(1, -1, 1)`` it is
    covariant: ``u(M p) = -M u(p)`` (``e2`` branch) or ``M u(p)`` (``e1`` branch), and the
    sign of a body vector is immaterial to every torque. For ``p`` in the shear plane
    ``x1``-``x3`` it is ``e2``, normal to that plane. The listing's ``[1, 1, 1] x p`` is not
    covariant (it is not ``+-M`` of itself at ``M p``).
    """
    e = np.array([1.0, 0.0, 0.0]) if abs(p[1]) > 2**-0.5 else np.array([0.0, 1.0, 0.0])
    u = e - (e @ p) * p
    return u / np.linalg.norm(u)


def initial_vectors(p0: ArrayLike, u0: ArrayLike | None = None, *, symmetric_u0: bool = False
                    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Checked, normalised initial direction and body vector of a straight fibre.

    ``p0`` must be a finite real unit 3-vector to within ``UNIT_TOLERANCE`` (1e-12; four
    ulps for float32 or float16 input): anything
    further from unit length is rejected rather than silently rescaled. It is then divided
    by its norm, as Appendix A, initial_condition does. ``u0`` defaults to the listing's
    ``[1, 1, 1] x p0``, normalised (computed from ``p0`` before its normalisation, as the
    listing does), or with ``symmetric_u0=True`` (the corrected variant's ``"u0"`` fix) to
    :func:`symmetric_body_vector` of ``p0``; a given ``u0`` must be a unit vector
    perpendicular to ``p0`` (both to 1e-12). With the listing's default, ``p0`` parallel to
    ``[1, 1, 1]`` needs an explicit ``u0``.
    """
    p_raw = _unit_vector("p0", p0)
    if u0 is None and symmetric_u0:
        p_unit = p_raw / np.linalg.norm(p_raw)
        return p_unit, symmetric_body_vector(p_unit)
    if u0 is None:
        u = np.cross(np.ones(3), p_raw)
        norm_u = float(np.linalg.norm(u))
        if norm_u < 1e-8:
            raise ValueError("p0 is parallel to [1, 1, 1], so the listing's default "
                             "u0 = [1, 1, 1] x p0 vanishes: pass u0 explicitly")
        u = u / norm_u
    else:
        u = _unit_vector("u0", u0)
        tol = max(unit_tolerance(p0, UNIT_TOLERANCE), unit_tolerance(u0, UNIT_TOLERANCE))
        if abs(float(u @ p_raw)) > tol:
            raise ValueError(f"u0 must be perpendicular to p0 (|u0 . p0| <= "
                             f"{tol:g}), got u0 . p0 = {float(u @ p_raw)!r}")
        u = u / np.linalg.norm(u)
    return p_raw / np.linalg.norm(p_raw), u


def save_steps(params: RodChainParameters, listing_save_rows: bool = False) -> NDArray[np.int64]:
    """Step numbers after which frames are saved (0 is the initial state).

    ``listing_save_rows=True``: ``0`` and ``k s - 1`` for ``k = 1, 2, ...`` up to the last
    step, Appendix A's rows (it needs ``save_every >= 2``: with 1 the listing's counter
    never matches again). Otherwise ``0, s, 2 s, ...``.
    """
    s, n = params.save_every, params.n_steps
    if listing_save_rows:
        if s < 2:
            raise ValueError("save_every must be >= 2 with listing_save_rows=True (Appendix A's"
                             " save counter never fires again for save_every = 1)")
        return np.concatenate([[0], np.arange(s - 1, n + 1, s)]).astype(np.int64)
    return np.arange(0, n + 1, s, dtype=np.int64)


def resolve_fixes(params: RodChainParameters, fixes: object = None) -> frozenset[str]:
    """The fixes to apply: ``params.fixes`` when ``fixes`` is None, else ``fixes`` checked."""
    return params.fixes if fixes is None else check_fixes(fixes)


def kernel_constants(params: RodChainParameters, omega_bound: float = OMEGA_BOUND,
                     fixes: object = None) -> NDArray[np.float64]:
    """The float constants vector of the kernels (indices in :mod:`.kernels`).

    ``fixes`` (None: the variant's, ``params.fixes``) sets the kernels' flags
    ``FIX_TWIST``, ``FIX_CENTRE``, ``FIX_ANGLES``; ``"u0"`` acts on the initial vectors
    only (:func:`initial_vectors`). ``params.drag_law`` sets ``DRAG_SLENDER``; the rod's
    slender-body resistances are filled in either way (unused with the bead drag).
    """
    omega_bound = _check_omega_bound(omega_bound)
    chosen = resolve_fixes(params, fixes)
    c = np.empty(kernels.N_CONSTANTS)
    c[kernels.DT] = params.dt
    c[kernels.RE] = params.Re
    c[kernels.N_BEADS] = params.N
    c[kernels.K_BEND] = params.bending_constant
    c[kernels.K_TWIST] = params.torsion_constant
    c[kernels.OMEGA_BOUND] = omega_bound
    c[kernels.FIX_TWIST] = float("twist" in chosen)
    c[kernels.FIX_CENTRE] = float("centre" in chosen)
    c[kernels.FIX_ANGLES] = float("angles" in chosen)
    c[kernels.DRAG_SLENDER] = float(params.drag_law == "slender_body")
    (c[kernels.F_PAR], c[kernels.F_PERP], c[kernels.R_LINE], c[kernels.R_THICK],
     c[kernels.R_SPIN]) = params.slender_body_resistances
    return c


@dataclasses.dataclass(frozen=True)
class FibreArrays:
    """Preallocated arrays of one fibre: the kernels' tuples :attr:`state` (in the order
    of :data:`.kernels.STATE`) and :attr:`work` (:data:`.kernels.WORK`), and the scratch
    :attr:`r_old`. Each array of the tuples is also the attribute of its name
    (``arrays.p``, ``arrays.X``, ``arrays.lower``, ...)."""

    state: tuple[NDArray[np.float64], ...]
    work: tuple[NDArray[np.float64], ...]
    r_old: NDArray[np.float64]

    def __getattr__(self, name: str) -> NDArray[np.float64]:
        if name.startswith("__") or name in ("state", "work"):  # copy/pickle, before init
            raise AttributeError(name)
        for names, arrays in ((kernels.STATE, self.state), (kernels.WORK, self.work)):
            if name in names:
                return arrays[names.index(name)]
        raise AttributeError(f"FibreArrays has no array {name!r}")

    @classmethod
    def allocate(cls, Nr: int) -> FibreArrays:
        """Zeroed arrays for ``Nr`` rods (``Nr + 1`` joints, ``max(Nr - 1, 1)`` joint rows
        of the constraint system)."""
        m = max(Nr - 1, 1)
        shapes = {"rm": (3,), "vm": (3,), "Tb": (Nr + 1, 3), "Tt": (Nr + 1, 3),
                  "X": (Nr + 1, 3)}
        state = tuple(np.zeros(shapes.get(name, (Nr, 3))) for name in kernels.STATE)
        work = tuple(np.zeros((m, 3) if name in ("rhs", "work_d") else (m, 3, 3))
                     for name in kernels.WORK)
        return cls(state, work, np.zeros((Nr, 3)))


def _centre(centre: ArrayLike | None) -> NDArray[np.float64]:
    if centre is None:
        return np.zeros(3)
    try:
        x = np.array(centre, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise ValueError(f"centre must be a 3-vector of finite numbers: {error}") from None
    if x.shape != (3,) or not np.all(np.isfinite(x)):
        raise ValueError(f"centre must be a 3-vector of finite numbers, got {centre!r}")
    return x


def initialise(params: RodChainParameters, p0: NDArray[np.float64], u0: NDArray[np.float64],
               omega_bound: float = OMEGA_BOUND, *, centre: ArrayLike | None = None,
               fixes: object = None) -> tuple[FibreArrays, NDArray[np.float64]]:
    """Allocate and initialise one fibre; returns its arrays and the constants vector.

    ``centre``: the initial fibre centre (default the origin); ``fixes``: as in
    :func:`kernel_constants`.
    """
    arrays = FibreArrays.allocate(params.Nr)
    constants = kernel_constants(params, omega_bound, fixes)
    kernels.initialise(p0, u0, _centre(centre), arrays.state, params.kappa_hat,
                       params.omega_inf, constants, arrays.work)
    return arrays, constants


def _dataset(params: RodChainParameters, steps: NDArray[np.int64], p: NDArray[np.float64],
             u: NDArray[np.float64], r: NDArray[np.float64], rm: NDArray[np.float64],
             listing_save_rows: bool, omega_bound: float, fixes: frozenset[str],
             fibre_dim: bool = False) -> xr.Dataset:
    direction, length = end_to_end(r, p, params.N)
    lead = ("fibre",) if fibre_dim else ()
    rod_dims = (*lead, "time", "rod", "xyz")
    dims = (*lead, "time", "xyz")
    ds = xr.Dataset(
        {
            "p": (rod_dims, p, {"long_name": "rod unit direction vector", "units": "1"}),
            "u": (rod_dims, u, {"long_name": "rod body-fixed unit vector", "units": "1"}),
            "r": (rod_dims, r, {"long_name": "rod centre position",
                                "units": "fibre radius a"}),
            "rm": (dims, rm, {"long_name": "fibre centre of mass" if "centre" in fixes
                              else "fibre centre (Appendix A's rm)",
                              "units": "fibre radius a"}),
            "p_end_to_end": (dims, direction, {"long_name": "unit end-to-end vector, first "
                                               "rod's free end to last rod's", "units": "1"}),
            "end_to_end_length": (dims[:-1], length, {"long_name": "end-to-end distance",
                                                      "units": "fibre radius a"}),
        },
        coords={
            "time": ("time", steps * params.dt,
                     {"long_name": "time", "units": "1/gamma_dot (flow-time units)"}),
            "step": ("time", steps, {"long_name": "time step number"}),
            "rod": ("rod", np.arange(1, params.Nr + 1), {"long_name": "rod index (thesis)"}),
            "xyz": ("xyz", ["x1", "x2", "x3"], {"long_name": "Cartesian component"}),
        },
    )
    attrs = {k: v for k, v in dataclasses.asdict(params).items() if k != "kappa"}
    attrs["kappa"] = [float(x) for x in np.ravel(params.kappa)]
    attrs.update(listing_save_rows=int(listing_save_rows), omega_bound=omega_bound,
                 fixes=",".join(f for f in ("twist", "centre", "angles", "u0") if f in fixes),
                 model="rod chain (thesis Sec. 2.3.4, Appendix A)")
    ds.attrs.update(attrs)
    return ds


def _check_omega_bound(omega_bound: object) -> float:
    if isinstance(omega_bound, bool) or not isinstance(omega_bound, (int, float, np.floating,
                                                                      np.integer)):
        raise ValueError(f"omega_bound must be a finite number > 0, got {omega_bound!r}")
    if not (np.isfinite(omega_bound) and omega_bound > 0):
        raise ValueError(f"omega_bound must be finite and > 0, got {omega_bound!r}")
    return float(omega_bound)


def _check_params(params: object) -> None:
    if not isinstance(params, RodChainParameters):
        raise ValueError(f"params must be a RodChainParameters, got {type(params).__name__}")


def _check_finite(*arrays: NDArray[np.float64]) -> bool:
    return all(bool(np.all(np.isfinite(a))) for a in arrays)


def simulate(params: RodChainParameters, p0: ArrayLike, u0: ArrayLike | None = None, *,
             listing_save_rows: bool = False, omega_bound: float = OMEGA_BOUND,
             centre: ArrayLike | None = None, fixes: object = None) -> xr.Dataset:
    """Simulate one initially straight fibre.

    Parameters
    ----------
    params : RodChainParameters
    p0 : array_like, shape (3,)
        Initial direction of every rod (unit vector, see :func:`initial_vectors`).
    u0 : array_like, shape (3,), optional
        Initial body-fixed vector; default the listing's ``[1, 1, 1] x p0``, normalised,
        or with the ``"u0"`` fix (variant "corrected") the mirror-symmetric
        :func:`symmetric_body_vector` of ``p0``.
    listing_save_rows : bool
        Save at Appendix A's rows (steps ``s - 1, 2 s - 1, ...``) instead of
        ``0, s, 2 s, ...``; see the module docstring.
    omega_bound : float
        Stability bound on ``|omega_i|`` (flow units) and, with the ``"centre"`` fix, on
        the centre's speed relative to the fluid there (``a gamma_dot``).
    centre : array_like, shape (3,), optional
        Initial fibre centre (fibre radii); default the origin, as in the listing.
    fixes : collection of str, optional
        Apply these corrections (names from :data:`~.parameters.FIXES`) instead of the
        variant's: ablation runs, e.g. ``fixes={"twist"}`` with the listing otherwise.

    Returns
    -------
    xarray.Dataset
        Dims ``time``, ``rod``, ``xyz``: ``p``, ``u``, ``r``, ``rm``, ``p_end_to_end``,
        ``end_to_end_length``; coordinates ``time`` (flow units) and ``step``.

    Raises
    ------
    ValueError
        Bad ``p0`` or ``u0``.
    RodChainUnstable
        The integration blew up; carries the time and step reached and ``dt``.
    """
    _check_params(params)
    omega_bound = _check_omega_bound(omega_bound)
    start = _centre(centre)
    chosen = resolve_fixes(params, fixes)
    p_init, u_init = initial_vectors(p0, u0, symmetric_u0="u0" in chosen)
    steps = save_steps(params, listing_save_rows)
    arrays, constants = initialise(params, p_init, u_init, omega_bound, centre=start,
                                   fixes=chosen)
    n_frames, Nr = steps.size, params.Nr
    p_out, u_out, r_out = (np.empty((n_frames, Nr, 3)) for _ in range(3))
    rm_out = np.empty((n_frames, 3))
    failed = kernels.run(arrays.state, params.kappa_hat, params.omega_inf, constants, 1,
                         params.n_steps, steps, (p_out, u_out, r_out, rm_out), arrays.r_old,
                         arrays.work)
    if failed >= 0:
        raise RodChainUnstable(failed * params.dt, params.dt, int(failed), omega_bound)
    if not _check_finite(p_out, u_out, r_out, rm_out, arrays.X):
        raise RodChainUnstable(params.n_steps * params.dt, params.dt, params.n_steps,
                               omega_bound)
    return _dataset(params, steps, p_out, u_out, r_out, rm_out, listing_save_rows, omega_bound,
                    chosen)


def simulate_ensemble(params: RodChainParameters, p0: ArrayLike, u0: ArrayLike | None = None,
                      *, listing_save_rows: bool = False,
                      omega_bound: float = OMEGA_BOUND, centre: ArrayLike | None = None,
                      fixes: object = None, unstable: str = "raise") -> xr.Dataset:
    """Simulate many fibres with the same parameters, in parallel over fibres.

    ``p0`` has shape ``(n_fibres, 3)`` (``u0`` and ``centre`` likewise, or None); each row
    is checked as in :func:`initial_vectors`; ``fixes`` as in :func:`simulate`. Returns the
    Dataset of :func:`simulate` with a leading ``fibre`` dimension. The thread count is
    numba's (``numba.set_num_threads``).

    With no fixes (the thesis variant) the fibres run in lockstep batches
    (:func:`fibrepro.rodchain.lockstep.simulate_lockstep`, about 2.9 times as fast per core,
    bit-identical to the one-fibre kernel); otherwise one fibre per thread
    (:func:`fibrepro.rodchain.kernels.simulate_many`).

    ``unstable="raise"`` raises :class:`RodChainUnstable` for the first unstable fibre;
    ``unstable="mark"`` returns the stable fibres only (coordinate ``fibre``: their rows of
    ``p0``) and names the others in the attributes ``unstable_fibres`` and
    ``unstable_steps`` (the step at which each went unstable), so that the caller can rerun
    only those.
    """
    if unstable not in ("raise", "mark"):
        raise ValueError(f"unstable must be 'raise' or 'mark', got {unstable!r}")
    _check_params(params)
    omega_bound = _check_omega_bound(omega_bound)
    given = np.asarray(p0)  # its precision sets the unit-length tolerance
    try:
        p0 = real_array(given, "p0")
    except ValueError as error:
        raise ValueError(f"p0 must be an (n_fibres, 3) array of finite numbers: {error}"
                         ) from None
    if not np.issubdtype(given.dtype, np.floating):
        given = p0
    if p0.ndim != 2 or p0.shape[1] != 3 or p0.shape[0] < 1:
        raise ValueError(f"p0 must have shape (n_fibres, 3), got {p0.shape}")
    if u0 is not None:
        u0 = np.asarray(u0, dtype=np.float64)
        if u0.shape != p0.shape:
            raise ValueError(f"u0 must have the shape of p0 {p0.shape}, got {u0.shape}")
    if centre is None:
        centres = np.zeros(p0.shape)
    else:
        centres = np.asarray(centre, dtype=np.float64)
        if centres.shape != p0.shape:
            raise ValueError(f"centre must have the shape of p0 {p0.shape}, got "
                             f"{centres.shape}")
        centres = np.array([_centre(c) for c in centres])
    chosen = resolve_fixes(params, fixes)
    pairs = [initial_vectors(given[f], None if u0 is None else u0[f],
                             symmetric_u0="u0" in chosen)
             for f in range(p0.shape[0])]
    p_init = np.array([pair[0] for pair in pairs])
    u_init = np.array([pair[1] for pair in pairs])
    steps = save_steps(params, listing_save_rows)
    constants = kernel_constants(params, omega_bound, chosen)
    n_fibres = p0.shape[0]
    fibres = kernels.Fibres.allocate(p_init, u_init, centres, steps.size, params.Nr)
    many = lockstep.simulate_lockstep if not (chosen - {"u0"}) else kernels.simulate_many
    many(fibres, kernels.Flow(params.kappa_hat, params.omega_inf, constants), params.n_steps,
         steps)
    p_out, u_out, r_out, rm_out, failed = fibres[3:]
    # a fibre with a non-finite frame counts as unstable at the last step, as in simulate
    finite = np.array([_check_finite(p_out[f], u_out[f], r_out[f], rm_out[f])
                       for f in range(n_fibres)])
    failed[(failed < 0) & ~finite] = params.n_steps
    bad = np.flatnonzero(failed >= 0)
    if bad.size and unstable == "raise":
        f = int(bad[0])
        raise RodChainUnstable(failed[f] * params.dt, params.dt, int(failed[f]), omega_bound,
                               fibre=f)
    keep = np.flatnonzero(failed < 0)
    ds = _dataset(params, steps, p_out[keep], u_out[keep], r_out[keep], rm_out[keep],
                  listing_save_rows, omega_bound, chosen, fibre_dim=True)
    if unstable == "mark":
        ds = ds.assign_coords(fibre=("fibre", keep, {"long_name": "row of p0"}))
        ds.attrs.update(unstable_fibres=[int(f) for f in bad],
                        unstable_steps=[int(failed[f]) for f in bad])
    return ds
