"""Bad input, tested (issue 7): every entry point rejects invalid input early and clearly.

One table of invalid inputs across the command line, the public Python API, the artifact
reader and the configuration validator. Each row is ``(id, call, exception, pattern)``:
``call(files)`` must raise ``exception`` (the library's own, not one from deep inside
numpy, numba, netCDF4 or jsonschema), its message must match ``pattern``, which names the
field and the accepted range or condition, and it must do so within ``TIME_LIMIT``
seconds. The rod-chain rows use a huge ``t_end`` with a tiny ``dt`` (1e18 steps), so that
a check made after the time loop, or after allocating the saved frames, would show.

Configuration cases here are only the kinds ``tests/test_config.py`` lacks: NaN and
infinities written in YAML (``.nan``, ``.inf``), bools and strings where numbers are
expected, unknown keys two levels down, non-string keys.

Rows marked ``xfail(strict=True)`` are known defects in files this test's author does not
own; the reason says where the fix belongs.
"""

from __future__ import annotations

import contextlib
import io
import math
import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import xarray as xr

import fibrepro.figures  # noqa: F401  (the CLI imports them on demand: not validation time)
from fibrepro import jeffery, orientation, sampling, shapes
from fibrepro.artifacts import ArtifactError, read_dataset, write_dataset
from fibrepro.cli import main as cli_main
from fibrepro.config import ConfigError, load_config, validate_config
from fibrepro.micromechanics import (
    Constituents,
    hsiao_daniel_constants,
    tandon_weng_constants,
    transversely_isotropic_compliance,
    wavy_stiffness,
)
from fibrepro.micromechanics.averaging import advani_tucker_stiffness, sample_mean_stiffness
from fibrepro.rodchain import RodChainParameters, simulate, simulate_ensemble
from fibrepro.rodchain.integrators import integrate
from tests.test_config import _DELETE as DELETE
from tests.test_config import _set as set_field

ROOT = Path(__file__).resolve().parent.parent
#: seconds within which every bad input must be rejected: checks are O(input) and take
#: milliseconds; the bound leaves room for a loaded 2-core CI machine and the CLI's import
#: of matplotlib, and is far below what a late check costs (the rod-chain rows ask for
#: 1e18 steps)
TIME_LIMIT = 5.0
#: 1e18 steps: a run that started before rejecting its input would never end, and its
#: 1e16 saved frames exceed any address space (an early MemoryError, never a swap storm)
HUGE = {"dt": 1e-12, "t_end": 1e6}
NAN, INF = math.nan, math.inf


# ------------------------------------------------------------------------------ inputs
def huge(**kw: Any) -> RodChainParameters:
    """Valid parameters of a run far too long to start (1e18 steps)."""
    return RodChainParameters(**{**HUGE, **kw})


def corrected(**kw: Any) -> RodChainParameters:
    return huge(variant="corrected", **kw)


#: t_eval of the same huge span for integrate()
T_LONG = [0.0, 1e6]
RNG = np.random.default_rng(7)
SHEAR = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
#: a straight 4-rod fibre along x1 (rod half-length 1)
R4 = np.array([[2.0 * i, 0.0, 0.0] for i in range(4)])
P4 = np.tile([1.0, 0.0, 0.0], (4, 1))
TW = {"Ef": 100.0, "nu_f": 0.3, "Em": 1.0, "nu_m": 0.35, "Vf": 0.03, "ar": 30.0}
S_LAMINA = transversely_isotropic_compliance(tandon_weng_constants(Constituents(**TW)))
C_LAMINA = np.linalg.inv(S_LAMINA)
Q4 = np.broadcast_to(np.eye(3), (4, 3, 3))
A2_ISO = np.eye(3) / 3.0
A4_ISO = orientation.orientation_tensor4(sampling.isotropic_orientations(50, RNG))
A2_SAMPLE = orientation.orientation_tensor2(sampling.isotropic_orientations(50, RNG))


def tw(nu12_form: Any = "tucker_liang", **kw: Any) -> object:
    return tandon_weng_constants(Constituents(**{**TW, **kw}), nu12_form=nu12_form)


def with_nan(a: np.ndarray, index: tuple[int, ...]) -> np.ndarray:
    out = np.array(a, dtype=float)
    out[index] = np.nan
    return out


# ------------------------------------------------------------------ files and configs
@dataclass
class Files:
    """Damaged artifacts, YAML overrides and the thesis configuration, made once."""

    tmp: Path
    config: dict[str, Any]
    good: Path = field(init=False)

    def __post_init__(self) -> None:
        provenance = {"fibrepro_version": "0", "git_commit": "abc", "config": "{}",
                      "config_sha256": "0"}
        ds = xr.Dataset({"x": ("i", np.arange(50.0), {"units": "1", "long_name": "x"})},
                        coords={"i": ("i", np.arange(50), {"units": "1", "long_name": "i"})},
                        attrs=provenance)
        self.good = write_dataset(ds, self.tmp / "good.nc")
        data = self.good.read_bytes()
        (self.tmp / "truncated.nc").write_bytes(data[: len(data) // 2])
        (self.tmp / "empty.nc").write_bytes(b"")
        (self.tmp / "text.nc").write_text("not netCDF\n")
        (self.tmp / "garbage.nc").write_bytes(b"\x89HDF\r\n\x1a\n" + bytes(range(256)) * 8)
        (self.tmp / "folder.nc").mkdir()
        no_commit = ds.copy()
        del no_commit.attrs["git_commit"]
        no_commit.to_netcdf(self.tmp / "no_commit.nc")
        blank = ds.copy()
        blank.attrs["fibrepro_version"] = ""
        blank.to_netcdf(self.tmp / "blank_version.nc")

    def path(self, name: str) -> Path:
        return self.tmp / name

    def yaml(self, name: str, text: str) -> Path:
        """A YAML override file (merged over config/config.yaml by :meth:`load`)."""
        path = self.tmp / name
        path.write_text(text)
        return path

    def load(self, name: str, text: str) -> dict[str, Any]:
        return load_config(ROOT / "config" / "config.yaml", self.yaml(name, text))

    def set(self, dotted: str, value: Any) -> dict[str, Any]:
        """The thesis configuration with one field replaced (``DELETE``: removed)."""
        return set_field(self.config, dotted, value)


class CliFailed(Exception):
    """The CLI exited non-zero; the message is its stderr."""


def cli(*argv: str | Path) -> None:
    """Run ``fibrepro.cli.main``; raise :class:`CliFailed` with stderr on a non-zero exit.

    Any other exception escapes: the CLI must report errors, not print tracebacks.
    """
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            rc = cli_main([str(a) for a in argv])
        except SystemExit as exit_:  # argparse
            rc = exit_.code
    if rc != 0:
        raise CliFailed(f"exit {rc}: {err.getvalue()}")


CONFIG_YAML = ROOT / "config" / "config.yaml"


# ---------------------------------------------------------------------------- the table
@dataclass(frozen=True)
class Case:
    id: str
    call: Callable[[Files], object]
    exception: type[BaseException]
    pattern: str
    xfail: str | None = None


C = Case


def config_yaml(label: str, text: str, message: str) -> Case:
    """The default configuration with a file ``<label>.yaml`` holding ``text`` over it,
    loaded and validated, failing with ``message``."""
    return C(f"config-yaml-{label}", lambda f: validate_config(f.load(f"{label}.yaml", text)),
             ConfigError, message)


def cli_yaml(label: str, text: str, message: str) -> Case:
    """``fibrepro validate-config`` of the default configuration and a file
    ``<label>.yaml`` holding ``text``, failing with ``message``."""
    return C(f"cli-config-{label}",
             lambda f: cli("validate-config", CONFIG_YAML, f.yaml(f"{label}.yaml", text)),
             CliFailed, message)


#: (label, YAML text, message) of :func:`config_yaml` cases
CONFIG_YAML_ROWS = [
    ("nan-in-list", "fig_3_1:\n  alpha_deg: [15.0, .nan]\n", r"fig_3_1\.alpha_deg\.1: nan is"),
    ("nan-dt", "rod_chain:\n  dt: .NaN\n", r"rod_chain\.dt: nan is not a finite number"),
    ("inf-t_end", "fig_3_1:\n  t_end: .inf\n", r"fig_3_1\.t_end: inf is not a finite number"),
    ("minus-inf-Em", "materials:\n  Em: -.inf\n", r"materials\.Em: -inf is not a finite number"),
]
#: (label, YAML text, message) of :func:`cli_yaml` cases
CLI_YAML_ROWS = [
    ("yaml-nan", "materials:\n  Vf: .nan\n", r"materials\.Vf: nan is not a finite number"),
    ("yaml-inf", "rod_chain:\n  Re: .inf\n", r"rod_chain\.Re: inf is not a finite number"),
    ("not-mapping", "- 1\n- 2\n", r"not-mapping\.yaml, line 1: the top level must be a mapping"),
    ("broken-yaml", "materials: [1, 2\n", r"config file .*broken-yaml\.yaml, line 2: not valid"),
    ("unknown-nested-key", "fig_3_2:\n  panel_a:\n    colour: red\n",
     r"fig_3_2\.panel_a: unknown key\(s\) 'colour' \(accepted keys: Nr, stiffness"),
]


CASES: list[Case] = [
    # ---------------------------------------------------------- RodChainParameters
    C("params-Nr-zero", lambda f: huge(Nr=0), ValueError, r"Nr must be an integer >= 1, got 0"),
    C("params-Nr-bool", lambda f: huge(Nr=True), ValueError,
      r"Nr must be an integer >= 1, got True"),
    C("params-Nr-float", lambda f: huge(Nr=2.0), ValueError, r"Nr must be an integer >= 1"),
    C("params-N-string", lambda f: huge(N="3"), ValueError, r"N must be an integer >= 1"),
    C("params-Re-zero", lambda f: huge(Re=0.0), ValueError,
      r"Re must be a finite real number > 0, got 0\.0"),
    C("params-Re-negative", lambda f: huge(Re=-0.1), ValueError, r"Re must be .*> 0"),
    C("params-Re-nan", lambda f: huge(Re=NAN), ValueError, r"Re must be a finite .*> 0, got nan"),
    C("params-stiffness-negative", lambda f: huge(stiffness=-2e5), ValueError,
      r"stiffness must be a finite real number > 0"),
    C("params-stiffness-inf", lambda f: huge(stiffness=INF), ValueError,
      r"stiffness must be a finite real number > 0, got inf"),
    C("params-stiffness-bool", lambda f: huge(stiffness=True), ValueError,
      r"stiffness must be a finite real number > 0, got True"),
    C("params-stiffness-none", lambda f: huge(stiffness=None), ValueError,
      r"stiffness must be a finite real number > 0, got None"),
    C("params-nu-above-half", lambda f: huge(nu=0.6), ValueError,
      r"nu must be a real number in \(-1, 0\.5\], got 0\.6"),
    C("params-nu-minus-one", lambda f: huge(nu=-1.0), ValueError, r"nu must be .*\(-1, 0\.5\]"),
    C("params-dt-zero", lambda f: RodChainParameters(dt=0.0), ValueError,
      r"dt must be a finite real number > 0"),
    C("params-t_end-below-dt", lambda f: RodChainParameters(dt=1e-2, t_end=1e-3), ValueError,
      r"t_end must be >= dt"),
    C("params-steps-overflow", lambda f: RodChainParameters(dt=1e-300, t_end=1e300),
      ValueError, r"t_end / dt \(the number of steps\) must be below 2\*\*63"),
    C("params-save_every-zero", lambda f: huge(save_every=0), ValueError,
      r"save_every must be an integer >= 1"),
    C("params-variant-unknown", lambda f: huge(variant="listing"), ValueError,
      r"variant must be one of \('thesis', 'corrected'\), got 'listing'"),
    C("params-kappa-2x2", lambda f: huge(kappa=((0.0, 1.0), (0.0, 0.0))), ValueError,
      r"kappa must be a 3x3 array of finite numbers"),
    C("params-kappa-nan", lambda f: huge(kappa=with_nan(SHEAR, (0, 2))), ValueError,
      r"kappa must be a 3x3 array of finite numbers"),
    C("params-shear_rate-zero", lambda f: huge(shear_rate=0.0), ValueError,
      r"shear_rate must be a finite real number > 0"),
    C("params-unknown-key", lambda f: RodChainParameters(n_rods=3), TypeError,
      r"unexpected keyword argument 'n_rods'"),
    # ------------------------------------------------------------------- simulate
    C("simulate-p0-not-unit", lambda f: simulate(huge(), [1.0, 1.0, 0.0]), ValueError,
      r"p0 must be a unit vector \(\| \|p0\| - 1 \| <= 1e-12\), got \|p0\| = 1\.414"),
    C("simulate-p0-zero", lambda f: simulate(huge(), [0.0, 0.0, 0.0]), ValueError,
      r"p0 must be a unit vector"),
    C("simulate-p0-nan", lambda f: simulate(huge(), [NAN, 0.0, 1.0]), ValueError,
      r"p0 must be finite"),
    C("simulate-p0-shape", lambda f: simulate(huge(), [1.0, 0.0]), ValueError,
      r"p0 must have shape \(3,\), got \(2,\)"),
    C("simulate-p0-string", lambda f: simulate(huge(), "x1"), ValueError,
      r"p0 must be a 3-vector of finite numbers"),
    C("simulate-u0-not-perpendicular", lambda f: simulate(huge(), [1.0, 0, 0], [1.0, 0, 0]),
      ValueError, r"u0 must be perpendicular to p0"),
    C("simulate-fixes-unknown", lambda f: simulate(huge(), [1.0, 0, 0], fixes={"gravity"}),
      ValueError, r"unknown fixes \['gravity'\]: the fixes are \('twist'"),
    C("simulate-listing-rows-save_every-1",
      lambda f: simulate(huge(save_every=1), [1.0, 0, 0], listing_save_rows=True), ValueError,
      r"save_every must be >= 2 with listing_save_rows=True"),
    C("simulate-omega_bound-zero", lambda f: simulate(huge(), [1.0, 0, 0], omega_bound=0.0),
      ValueError, r"omega_bound must be finite and > 0"),
    C("simulate-centre-nan", lambda f: simulate(huge(), [1.0, 0, 0], centre=[0.0, NAN, 0.0]),
      ValueError, r"centre must be a 3-vector of finite numbers"),
    C("simulate-omega_bound-string",
      lambda f: simulate(RodChainParameters(Nr=2, dt=1e-3, t_end=1e-3), [1.0, 0, 0],
                         omega_bound="big"),
      ValueError, r"omega_bound must be a finite .*> 0"),
    C("simulate-omega_bound-bool",
      lambda f: simulate(RodChainParameters(Nr=2, dt=1e-3, t_end=1e-3), [1.0, 0, 0],
                         omega_bound=True),
      ValueError, r"omega_bound must be a finite .*> 0"),
    C("simulate-params-dict", lambda f: simulate({"Nr": 3}, [1.0, 0, 0]), ValueError,
      r"params must be a RodChainParameters"),
    # ---------------------------------------------------------- simulate_ensemble
    C("ensemble-zero-fibres", lambda f: simulate_ensemble(huge(), np.empty((0, 3))), ValueError,
      r"p0 must have shape \(n_fibres, 3\), got \(0, 3\)"),
    C("ensemble-p0-one-vector", lambda f: simulate_ensemble(huge(), [1.0, 0.0, 0.0]),
      ValueError, r"p0 must have shape \(n_fibres, 3\), got \(3,\)"),
    C("ensemble-p0-not-unit", lambda f: simulate_ensemble(huge(), [[1.0, 0, 0], [2.0, 0, 0]]),
      ValueError, r"p0 must be a unit vector .*got \|p0\| = 2\.0"),
    C("ensemble-u0-shape",
      lambda f: simulate_ensemble(huge(), [[1.0, 0, 0]], u0=[[0, 1.0, 0], [0, 1.0, 0]]),
      ValueError, r"u0 must have the shape of p0 \(1, 3\), got \(2, 3\)"),
    C("ensemble-centre-shape", lambda f: simulate_ensemble(huge(), [[1.0, 0, 0]], centre=[0, 0, 0]),
      ValueError, r"centre must have the shape of p0 \(1, 3\), got \(3,\)"),
    C("ensemble-centre-inf",
      lambda f: simulate_ensemble(huge(), [[1.0, 0, 0]], centre=[[0, INF, 0]]), ValueError,
      r"centre must be a 3-vector of finite numbers"),
    C("ensemble-omega_bound-negative",
      lambda f: simulate_ensemble(huge(), [[1.0, 0, 0]], omega_bound=-1.0), ValueError,
      r"omega_bound must be finite and > 0"),
    C("ensemble-p0-strings", lambda f: simulate_ensemble(huge(), [["a", "b", "c"]]),
      ValueError, r"p0 must .*numbers"),
    # ------------------------------------------------------------------ integrate
    C("integrate-thesis-variant", lambda f: integrate(huge(), [1.0, 0, 0], t_eval=T_LONG),
      ValueError, r"params\.variant must be 'corrected'"),
    C("integrate-params-none", lambda f: integrate(None, [1.0, 0, 0], t_eval=T_LONG),
      ValueError, r"params must be a RodChainParameters, got NoneType"),
    C("integrate-method-unknown",
      lambda f: integrate(corrected(), [1.0, 0, 0], "euler", t_eval=T_LONG), ValueError,
      r"method must be one of \('rk4', 'dopri5', 'radau'.*got 'euler'"),
    C("integrate-t_eval-empty", lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=[]),
      ValueError, r"t_eval must be a non-empty, non-decreasing 1-D array of finite times >= 0"),
    C("integrate-t_eval-decreasing",
      lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=[1e6, 0.0]), ValueError,
      r"t_eval must be a non-empty, non-decreasing"),
    C("integrate-t_eval-nan",
      lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=[0.0, NAN]), ValueError,
      r"t_eval must be .*finite times >= 0"),
    C("integrate-t_eval-2d",
      lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=[[0.0, 1.0], [2.0, 1e6]]),
      ValueError, r"t_eval must be a 1-D array of times >= 0, got shape \(2, 2\)"),
    C("integrate-rtol-for-rk4",
      lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=T_LONG, rtol=1e-3),
      ValueError, r"rtol/atol apply to the adaptive methods .* not to 'rk4'"),
    C("integrate-dt-for-radau",
      lambda f: integrate(corrected(), [1.0, 0, 0], "radau", t_eval=T_LONG, dt=1e-3),
      ValueError, r"dt applies to the fixed-step methods \('rk4',\), not to 'radau'"),
    C("integrate-rtol-negative",
      lambda f: integrate(corrected(), [1.0, 0, 0], "radau", t_eval=T_LONG, rtol=-1e-6),
      ValueError, r"rtol must be a finite real number > 0, got -1e-06"),
    C("integrate-atol-nan",
      lambda f: integrate(corrected(), [1.0, 0, 0], "dopri5", t_eval=T_LONG, atol=NAN),
      ValueError, r"atol must be a finite real number > 0, got nan"),
    C("integrate-dt-bool",
      lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=T_LONG, dt=True), ValueError,
      r"dt must be a finite real number > 0, got True"),
    C("integrate-max_steps-float",
      lambda f: integrate(corrected(), [1.0, 0, 0], "radau", t_eval=T_LONG, max_steps=1e6),
      ValueError, r"max_steps must be an integer >= 1, got 1000000\.0"),
    C("integrate-omega_bound-negative",
      lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=T_LONG, omega_bound=-1.0),
      ValueError, r"omega_bound must be a finite real number > 0"),
    C("integrate-project-string",
      lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=T_LONG, project="no"),
      ValueError, r"project must be a bool, got 'no'"),
    C("integrate-p0-not-unit",
      lambda f: integrate(corrected(), [1.0, 1.0, 1.0], "rk4", t_eval=T_LONG), ValueError,
      r"p0 must be a unit vector"),
    C("integrate-y0-length",
      lambda f: integrate(corrected(Nr=2), None, "rk4", t_eval=T_LONG, y0=np.zeros(7)),
      ValueError, r"y0 must be a finite state vector of length 19 \(7 Nr \+ 5\)"),
    C("integrate-y0-nan",
      lambda f: integrate(corrected(Nr=2), None, "rk4", t_eval=T_LONG, y0=np.full(19, NAN)),
      ValueError, r"y0 must be a finite state vector of length 19"),
    C("integrate-y0-string",
      lambda f: integrate(corrected(Nr=2), None, "rk4", t_eval=T_LONG, y0="straight"),
      ValueError, r"y0 must be a finite state vector of length 19"),
    C("integrate-y0-zero-rods",
      lambda f: integrate(corrected(Nr=2), None, "rk4", t_eval=T_LONG, y0=np.zeros(19)),
      ValueError, r"y0 must hold unit rod directions p_i \(\| \|p_i\| - 1 \| <= 0\.001\)"),
    C("integrate-centre-nan",
      lambda f: integrate(corrected(), [1.0, 0, 0], "rk4", t_eval=T_LONG, centre=[NAN, 0, 0]),
      ValueError, r"centre must be a 3-vector of finite numbers"),
    # -------------------------------------------------------------------- jeffery
    C("jeffery-shape_factor-zero", lambda f: jeffery.shape_factor(0.0), ValueError,
      r"aspect ratio ar must be finite and > 0, got 0\.0"),
    C("jeffery-shape_factor-bool", lambda f: jeffery.shape_factor(True), ValueError,
      r"aspect ratio ar must be real number\(s\), got True"),
    C("jeffery-shape_factor-string", lambda f: jeffery.shape_factor("long"), ValueError,
      r"aspect ratio ar must be real number\(s\), got 'long'"),
    C("jeffery-effective-ar-one", lambda f: jeffery.effective_aspect_ratio(1.0), ValueError,
      r"aspect ratio ar must be finite and > 1"),
    C("jeffery-rate-p-zero", lambda f: jeffery.jeffery_rate([0.0, 0, 0], SHEAR, 0.9),
      ValueError, r"direction vector\(s\) p must be non-zero"),
    C("jeffery-rate-p-shape", lambda f: jeffery.jeffery_rate([1.0, 0], SHEAR, 0.9), ValueError,
      r"direction vector\(s\) p must have shape \(\.\.\., 3\), got \(2,\)"),
    C("jeffery-rate-lam-out-of-range", lambda f: jeffery.jeffery_rate([1.0, 0, 0], SHEAR, 2.0),
      ValueError, r"shape factor lam must be finite and in \[-1, 1\], got 2\.0"),
    C("jeffery-rate-lam-bool", lambda f: jeffery.jeffery_rate([1.0, 0, 0], SHEAR, True),
      ValueError, r"shape factor lam must be real number\(s\), got True"),
    C("jeffery-rate-kappa-shape", lambda f: jeffery.jeffery_rate([1.0, 0, 0], np.eye(2), 0.5),
      ValueError, r"velocity gradient kappa must have shape \(3, 3\), got \(2, 2\)"),
    C("jeffery-rate-kappa-string", lambda f: jeffery.jeffery_rate([1.0, 0, 0], "shear", 0.5),
      ValueError, r"velocity gradient kappa must be real number\(s\)"),
    C("jeffery-exact-t-nan",
      lambda f: jeffery.exact_orientation([1.0, 0, 0], [0.0, NAN], SHEAR, 0.5), ValueError,
      r"times t must be finite"),
    C("jeffery-integrate-t-negative",
      lambda f: jeffery.integrate_orientation([1.0, 0, 0], [-1.0, 0.0], SHEAR, 0.5),
      ValueError, r"times t must be a finite, non-negative, non-decreasing"),
    C("jeffery-integrate-rtol-negative",
      lambda f: jeffery.integrate_orientation([1.0, 0, 0], [0.0, 1.0], SHEAR, 0.5, rtol=-1.0),
      ValueError, r"rtol must be finite and > 0, got -1\.0"),
    C("jeffery-period-shear-rate-zero", lambda f: jeffery.jeffery_period(10.0, 0.0), ValueError,
      r"shear_rate must be finite and > 0, got 0\.0"),
    C("jeffery-period-ar-bool", lambda f: jeffery.jeffery_period(True), ValueError,
      r"effective aspect ratio ar_e must be real number\(s\), got True"),
    C("jeffery-unit_vector-theta-inf", lambda f: jeffery.unit_vector(INF, 0.0), ValueError,
      r"angles theta and phi must be finite"),
    # ------------------------------------------------------------------- sampling
    C("sampling-grid-one-node", lambda f: sampling.grid_nodes(1, 5), ValueError,
      r"n_theta must be an integer >= 2, got 1"),
    C("sampling-grid-bool", lambda f: sampling.grid_nodes(5, True), ValueError,
      r"n_phi must be an integer >= 2, got True"),
    C("sampling-rng-seed", lambda f: sampling.accept_reject_orientations(5, 5, 42), ValueError,
      r"rng must be a numpy\.random\.Generator, got int"),
    C("sampling-density-negative",
      lambda f: sampling.accept_reject_orientations(5, 5, RNG, lambda t, p: -np.ones_like(t)),
      ValueError, r"distribution\(theta, phi\) must be non-negative on the grid"),
    C("sampling-density-nan",
      lambda f: sampling.accept_reject_orientations(5, 5, RNG,
                                                    lambda t, p: np.full_like(t, np.nan)),
      ValueError, r"distribution\(theta, phi\) must be finite on the grid"),
    C("sampling-normalisation-unknown",
      lambda f: sampling.accept_reject_orientations(5, 5, RNG, normalisation="book"),
      ValueError, r"normalisation must be 'listing' or 'text', got 'book'"),
    C("sampling-epsilon-string",
      lambda f: sampling.accept_reject_orientations(5, 5, RNG, normalisation="text",
                                                    epsilon="small"),
      ValueError, r"epsilon must be real number\(s\), got 'small'"),
    C("sampling-choose-zero-fibres",
      lambda f: sampling.choose_fibres([0.1, 0.2], [0.0, 1.0], 0, RNG), ValueError,
      r"n_fibres must be an integer >= 1, got 0"),
    C("sampling-choose-from-empty", lambda f: sampling.choose_fibres([], [], 1, RNG), ValueError,
      r"n_fibres = 1 exceeds the 0 accepted nodes"),
    C("sampling-choose-nan-angle",
      lambda f: sampling.choose_fibres([NAN, 0.2], [0.0, 1.0], 1, RNG), ValueError,
      r"angles theta and phi must be finite"),
    C("sampling-isotropic-zero", lambda f: sampling.isotropic_orientations(0, RNG), ValueError,
      r"n must be an integer >= 1, got 0"),
    C("sampling-isotropic-float", lambda f: sampling.isotropic_orientations(10.0, RNG),
      ValueError, r"n must be an integer >= 1, got 10\.0"),
    C("sampling-mirror-empty", lambda f: sampling.mirror_pairs(np.empty((0, 3))), ValueError,
      r"p must have shape \(\.\.\., n, 3\) with n >= 1, got \(0, 3\)"),
    C("sampling-mirror-angles-shapes",
      lambda f: sampling.mirror_angles([1.0, 2.0], [1.0, 2.0, 3.0], 0.0), ValueError,
      r"angles theta, phi and beta must broadcast together"),
    # ---------------------------------------------------------------- orientation
    C("orientation-empty-sample", lambda f: orientation.orientation_tensor2(np.empty((0, 3))),
      ValueError, r"p is an empty sample \(n = 0 fibres\)"),
    C("orientation-non-unit", lambda f: orientation.orientation_tensor2([[2.0, 0.0, 0.0]]),
      ValueError, r"p must hold unit vectors \(\| \|p\| - 1 \| <= 1e-08\)"),
    C("orientation-nan", lambda f: orientation.orientation_tensor4([[NAN, 0.0, 0.0]]),
      ValueError, r"p must be finite"),
    C("orientation-one-vector", lambda f: orientation.orientation_tensor2([1.0, 0.0, 0.0]),
      ValueError, r"p must have shape \(\.\.\., n, 3\), got \(3,\)"),
    C("orientation-weights-negative",
      lambda f: orientation.orientation_tensor2(np.eye(3)[:2], weights=[-1.0, 2.0]),
      ValueError, r"weights must be non-negative"),
    C("orientation-weights-shape",
      lambda f: orientation.orientation_tensor2(np.eye(3)[:2], weights=[1.0, 1.0, 1.0]),
      ValueError, r"weights must broadcast to the sample shape \(2,\), got \(3,\)"),
    C("orientation-paired-and-weights",
      lambda f: orientation.orientation_tensor2(np.eye(3)[:2], weights=[1, 1], paired=True),
      ValueError, r"weights cannot be combined with paired=True"),
    C("orientation-paired-odd", lambda f: orientation.orientation_tensor2(np.eye(3), paired=True),
      ValueError, r"a paired sample needs an even number of fibres >= 2, got 3"),
    C("orientation-paired-string",
      lambda f: orientation.orientation_tensor2(np.eye(3)[:2], paired="no"), ValueError,
      r"paired must be a bool, got 'no'"),
    C("orientation-stderr-one-fibre", lambda f: orientation.standard_error2([[1.0, 0.0, 0.0]]),
      ValueError, r"a standard error needs at least 2 independent fibres, got 1"),
    # --------------------------------------------------------------------- shapes
    C("shapes-N-zero", lambda f: shapes.end_to_end(R4, P4, 0), ValueError,
      r"N \(rod half-length\) must be a finite number > 0, got 0"),
    C("shapes-N-bool", lambda f: shapes.end_to_end(R4, P4, True), ValueError,
      r"N \(rod half-length\) must be a finite number > 0, got True"),
    C("shapes-p-not-unit", lambda f: shapes.end_to_end(R4, 2 * P4, 1), ValueError,
      r"p must hold unit rod directions"),
    C("shapes-r-p-mismatch", lambda f: shapes.end_to_end(R4[:3], P4, 1), ValueError,
      r"r and p must have the same shape, got \(3, 3\) and \(4, 3\)"),
    C("shapes-no-rods", lambda f: shapes.end_to_end(np.empty((0, 3)), np.empty((0, 3)), 1),
      ValueError, r"r must have shape \(\.\.\., Nr, 3\) with Nr >= 1, got \(0, 3\)"),
    C("shapes-points-unknown", lambda f: shapes.fit_sine(R4, P4, 1, points="ends"), ValueError,
      r"points must be 'joints' or 'centres', got 'ends'"),
    C("shapes-straight_tol-negative", lambda f: shapes.fit_sine(R4, P4, 1, straight_tol=-1.0),
      ValueError, r"straight_tol must be a finite number >= 0, got -1\.0"),
    C("shapes-zero-length-fibre",
      lambda f: shapes.fit_sine(np.zeros((2, 3)), np.array([[1.0, 0, 0], [-1.0, 0, 0]]), 1),
      ValueError, r"end-to-end vector of the fibre .* has zero length"),
    C("shapes-rotation-nan", lambda f: shapes.rotation_matrix(NAN, 0.0, 0.0), ValueError,
      r"angle theta must be finite"),
    C("shapes-rotation-shapes", lambda f: shapes.rotation_matrix([1.0, 2.0], [1.0, 2, 3], 0.0),
      ValueError, r"angles theta, phi and beta must broadcast together"),
    C("shapes-listing_beta-zero", lambda f: shapes.listing_beta([0.0, 0, 0], [0.0, 1, 0]),
      ValueError, r"direction and u must be non-zero vectors"),
    # ------------------------------------------------------------ micromechanics
    C("tw-Ef-negative", lambda f: tw(Ef=-1.0), ValueError,
      r"fibre Young's modulus Ef must be finite and > 0"),
    C("tw-Em-zero", lambda f: tw(Em=0.0), ValueError,
      r"matrix Young's modulus Em must be finite and > 0"),
    C("tw-nu_m-half", lambda f: tw(nu_m=0.5), ValueError,
      r"matrix Poisson ratio nu_m must lie in \(-1, 0\.5\)"),
    C("tw-nu_f-nan", lambda f: tw(nu_f=NAN), ValueError,
      r"fibre Poisson ratio nu_f must lie in \(-1, 0\.5\)"),
    C("tw-Vf-above-one", lambda f: tw(Vf=1.2), ValueError,
      r"volume fraction Vf must lie in \[0, 1\), got 1\.2"),
    C("tw-Vf-nan", lambda f: tw(Vf=NAN), ValueError, r"volume fraction Vf must lie in \[0, 1\)"),
    C("tw-ar-zero", lambda f: tw(ar=0.0), ValueError, r"aspect ratio ar must be finite and > 0"),
    C("tw-ar-inf", lambda f: tw(ar=INF), ValueError, r"aspect ratio ar must be finite and > 0"),
    C("tw-Ef-bool", lambda f: tw(Ef=True), ValueError, r"Ef must be real number\(s\), got True"),
    C("tw-Ef-string", lambda f: tw(Ef="glass"), ValueError,
      r"Ef must be real number\(s\), got 'glass'"),
    C("tw-shapes-mismatch", lambda f: tw(ar=[2.0, 3.0], Vf=[0.1, 0.2, 0.3]), ValueError,
      r"Ef, nu_f, Em, nu_m, Vf, ar must broadcast together"),
    C("tw-nu12_form-unknown", lambda f: tw(nu12_form="text"), ValueError,
      r"nu12_form must be 'tucker_liang' or 'thesis_listing', got 'text'"),
    C("hd-A_over_L-negative", lambda f: hsiao_daniel_constants(S_LAMINA, -0.1), ValueError,
      r"A_over_L must be finite and >= 0, got -0\.1"),
    C("hd-A_over_L-nan", lambda f: hsiao_daniel_constants(S_LAMINA, NAN), ValueError,
      r"A_over_L must be finite and >= 0, got nan"),
    C("hd-A_over_L-bool", lambda f: hsiao_daniel_constants(S_LAMINA, True), ValueError,
      r"A_over_L must be real number\(s\), got True"),
    C("hd-S-nan-entry", lambda f: hsiao_daniel_constants(with_nan(S_LAMINA, (0, 0)), 0.1),
      ValueError, r"S_lamina must be finite"),
    C("hd-S-inf", lambda f: hsiao_daniel_constants(np.full((6, 6), INF), 0.1), ValueError,
      r"S_lamina must be finite"),
    C("hd-S-zero", lambda f: hsiao_daniel_constants(np.zeros((6, 6)), 0.1), ValueError,
      r"S_lamina must be positive definite"),
    C("hd-S-negative", lambda f: wavy_stiffness(-S_LAMINA, 0.1), ValueError,
      r"S_lamina must be positive definite"),
    C("hd-S-shape", lambda f: hsiao_daniel_constants(np.eye(3), 0.1), ValueError,
      r"S_lamina must have trailing shape \(6, 6\), got \(3, 3\)"),
    C("hd-S-not-transversely-isotropic",
      lambda f: hsiao_daniel_constants(np.diag([1.0, 2, 3, 4, 5, 6]), 0.1), ValueError,
      r"S_lamina must be the Voigt compliance of a lamina transversely isotropic"),
    C("mean-no-aggregates", lambda f: sample_mean_stiffness(C_LAMINA, np.empty((0, 3, 3))),
      ValueError, r"Q must have shape \(\.\.\., n, 3, 3\) with n >= 1, got \(0, 3, 3\)"),
    C("mean-Q-not-orthogonal", lambda f: sample_mean_stiffness(C_LAMINA, 2 * Q4), ValueError,
      r"Q must hold orthogonal matrices \(max \|Q Q\^T - I\| = 3 > 1e-08\)"),
    C("mean-Q-nan", lambda f: sample_mean_stiffness(C_LAMINA, with_nan(Q4, (0, 0, 0))),
      ValueError, r"Q must be finite"),
    C("mean-Q-string", lambda f: sample_mean_stiffness(C_LAMINA, "identity"), ValueError,
      r"Q must be real number\(s\)"),
    C("mean-C-nan", lambda f: sample_mean_stiffness(with_nan(C_LAMINA, (1, 1)), Q4), ValueError,
      r"C_local must be finite"),
    C("mean-C-negative", lambda f: sample_mean_stiffness(-C_LAMINA, Q4), ValueError,
      r"C_local must be positive definite"),
    C("mean-C-zero", lambda f: sample_mean_stiffness(np.zeros((6, 6)), Q4), ValueError,
      r"C_local must not be zero"),
    C("mean-paired-odd", lambda f: sample_mean_stiffness(C_LAMINA, Q4[:3], paired=True),
      ValueError, r"a paired ensemble needs an even number of aggregates, got 3"),
    C("mean-paired-string", lambda f: sample_mean_stiffness(C_LAMINA, Q4, paired="yes"),
      ValueError, r"paired must be a bool, got 'yes'"),
    C("advani-a2-trace", lambda f: advani_tucker_stiffness(C_LAMINA, 2 * A2_ISO, A4_ISO),
      ValueError, r"a2 must have unit trace"),
    C("advani-a2-nan", lambda f: advani_tucker_stiffness(C_LAMINA, with_nan(A2_ISO, (0, 1)),
                                                          A4_ISO),
      ValueError, r"a2 must be finite"),
    C("advani-a4-nan",
      lambda f: advani_tucker_stiffness(C_LAMINA, A2_ISO, with_nan(A4_ISO, (0, 0, 0, 0))),
      ValueError, r"a4 must be finite"),
    C("advani-a4-shape", lambda f: advani_tucker_stiffness(C_LAMINA, A2_ISO, np.eye(3)),
      ValueError, r"a4 must have trailing shape \(3, 3, 3, 3\), got \(3, 3\)"),
    C("advani-a4-inconsistent-with-a2",
      lambda f: advani_tucker_stiffness(C_LAMINA, A2_SAMPLE, A4_ISO), ValueError,
      r"a4 must be consistent with a2: a4_ijkk = a2_ij"),
    C("advani-C-nan", lambda f: advani_tucker_stiffness(np.full((6, 6), NAN), A2_ISO, A4_ISO),
      ValueError, r"C_local_ti must be finite"),
    # ------------------------------------------------------------------ artifacts
    C("artifact-missing", lambda f: read_dataset(f.path("absent.nc")), ArtifactError,
      r"artifact .*absent\.nc does not exist; run snakemake"),
    C("artifact-truncated", lambda f: read_dataset(f.path("truncated.nc")), ArtifactError,
      r"artifact .*truncated\.nc is corrupt or truncated .*rerun snakemake"),
    *(C(f"artifact-{kind}", lambda f, name=name: read_dataset(f.path(f"{name}.nc")),
        ArtifactError, rf"artifact .*{name}\.nc is corrupt or truncated")
      for kind, name in (("empty-file", "empty"), ("not-netcdf", "text"),
                         ("garbage-hdf5", "garbage"), ("is-a-folder", "folder"))),
    C("artifact-no-git-commit", lambda f: read_dataset(f.path("no_commit.nc")), ArtifactError,
      r"artifact .*no_commit\.nc lacks provenance \['git_commit'\]"),
    C("artifact-blank-version", lambda f: read_dataset(f.path("blank_version.nc")),
      ArtifactError, r"artifact .*blank_version\.nc lacks provenance \['fibrepro_version'\]"),
    C("artifact-missing-variable", lambda f: read_dataset(f.good, ("x", "y")), ArtifactError,
      r"artifact .*good\.nc lacks variables \['y'\]"),
    C("artifact-path-none", lambda f: read_dataset(None), TypeError,
      r"path must be a str or os\.PathLike, got NoneType"),
    C("artifact-variables-str", lambda f: read_dataset(f.good, "x"), TypeError,
      r"variables must be a tuple of variable names, not the str 'x'"),
    # ---------------------------------------------------- configuration (new kinds)
    *(config_yaml(*row) for row in CONFIG_YAML_ROWS),
    C("config-yaml-null-section",
      lambda f: validate_config(f.load("null.yaml", "materials:\n")), ConfigError,
      r"materials: None is invalid: None is not of type 'object' \(accepted: object keys: Em"),
    C("config-bool-integer", lambda f: validate_config(f.set("fig_3_1.Nr", True)), ConfigError,
      r"fig_3_1\.Nr: True is invalid: True is not of type 'integer' \(accepted: integer >= 1"),
    C("config-bool-in-number-list",
      lambda f: validate_config(f.set("fig_4_3.stiffness.0", False)), ConfigError,
      r"fig_4_3\.stiffness\.0: False is invalid: False is not of type 'number' "
      r"\(accepted: number > 0"),
    C("config-bool-in-direction", lambda f: validate_config(f.set("fig_3_3.p0.0", True)),
      ConfigError, r"fig_3_3\.p0\.0: True is invalid: True is not of type 'number'"),
    C("config-string-integer", lambda f: validate_config(f.set("rod_chain.N", "1")),
      ConfigError, r"rod_chain\.N: '1' is invalid: '1' is not of type 'integer' "
      r"\(accepted: integer >= 1 <= 100\)"),
    C("config-string-direction", lambda f: validate_config(f.set("fig_3_3.p0", "1,0,0")),
      ConfigError, r"fig_3_3\.p0: '1,0,0' is invalid: .*not of type 'array'"),
    C("config-scalar-for-list", lambda f: validate_config(f.set("fig_3_1.alpha_deg", 45.0)),
      ConfigError, r"fig_3_1\.alpha_deg: 45\.0 is invalid: .*not of type 'array'"),
    C("config-list-for-section", lambda f: validate_config(f.set("materials", [1, 2])),
      ConfigError, r"materials: \[1, 2\] is invalid: .*not of type 'object'"),
    C("config-unknown-key-in-grid",
      lambda f: validate_config(f.set("fig_4_7.aspect_ratio.step", 2)), ConfigError,
      r"fig_4_7\.aspect_ratio: unknown key\(s\) 'step' \(accepted keys: start, stop, num\)"),
    C("config-unknown-key-in-stiffness-grid",
      lambda f: validate_config(f.set("fig_period_vs_stiffness.stiffness.base", 10)),
      ConfigError, r"fig_period_vs_stiffness\.stiffness: unknown key\(s\) 'base' "
      r"\(accepted keys: start, stop, num\)"),
    C("config-source-not-string", lambda f: validate_config(f.set("materials.source.Vf", 3)),
      ConfigError, r"materials\.source\.Vf: 3 is invalid: 3 is not of type 'string'"),
    C("config-missing-nested-key", lambda f: validate_config(f.set("fig_3_1.Nr", DELETE)),
      ConfigError, r"fig_3_1: 'Nr' is a required property \(accepted: object keys: Nr"),
    C("config-stiffness-grid-reversed",
      lambda f: validate_config(f.set("fig_period_vs_stiffness.stiffness.stop", 10.0)),
      ConfigError, r"fig_period_vs_stiffness\.stiffness\.stop: 10\.0 is invalid: start "
      r"\(100\.0\) must be smaller than stop"),
    C("config-non-string-keys",
      lambda f: validate_config({**f.config, "colour": "blue", 7: "seven"}),
      ConfigError, r"<top level>: unknown key\(s\) .*7"),
    C("config-integer-beyond-float",
      lambda f: validate_config(f.set("materials.Em", 10**400)), ConfigError,
      r"materials\.Em: .* is not a finite number"),
    # --------------------------------------------------------------------------- CLI
    C("cli-config-missing", lambda f: cli("validate-config", f.path("absent.yaml")),
      CliFailed, r"exit 2: fibrepro validate-config: error: config file not found: "
      r".*absent\.yaml"),
    *(cli_yaml(*row) for row in CLI_YAML_ROWS),
    C("cli-config-is-a-folder", lambda f: cli("validate-config", f.tmp), CliFailed,
      r"exit 2: fibrepro validate-config: error: config file .* is a directory"),
    C("cli-config-not-utf8",
      lambda f: cli("validate-config", CONFIG_YAML, f.path("latin1.yaml")), CliFailed,
      r"latin1\.yaml.*(utf-8|UTF-8|decode)"),
    C("cli-no-config-given", lambda f: cli("validate-config"), CliFailed,
      r"exit 2: .*the following arguments are required: configs"),
    C("cli-unknown-command", lambda f: cli("frobnicate"), CliFailed,
      r"exit 2: .*argument command: invalid choice: 'frobnicate'"),
    C("cli-compute-unknown-figure", lambda f: cli("compute", "fig_9_9", "-o", f.path("x.nc")),
      CliFailed, r"exit 2: fibrepro compute: error: unknown figure 'fig_9_9'; known: fig_3_1"),
    C("cli-compute-ensemble-figure",
      lambda f: cli("compute", "fig_4_11", "-c", CONFIG_YAML, "-o", f.path("x.nc")), CliFailed,
      r"exit 2: .*figure: fig_4_11 is an ensemble figure.*snakemake --cores 2 fig_4_11"),
    C("cli-compute-no-output", lambda f: cli("compute", "fig_4_7", "-c", CONFIG_YAML),
      CliFailed, r"exit 2: .*the following arguments are required: -o/--out"),
    C("cli-compute-bad-config-before-work",
      lambda f: cli("compute", "fig_3_2", "-c", CONFIG_YAML,
                    f.yaml("stiff.yaml", "fig_3_2:\n  panel_b:\n    stiffness: -2.0e+3\n"),
                    "-o", f.path("never.nc")),
      CliFailed, r"exit 2: fibrepro compute: error: invalid configuration:\s+"
      r"fig_3_2\.panel_b\.stiffness: -2000\.0 is invalid: .*\(accepted: number > 0"),
    C("cli-render-truncated", lambda f: cli("render", "fig_4_7", f.path("truncated.nc"),
                                             f.path("x.png")),
      CliFailed, r"exit 2: fibrepro render: error: artifact .*truncated\.nc is corrupt or "
      r"truncated"),
    C("cli-render-missing", lambda f: cli("render", "fig_4_7", f.path("absent.nc"),
                                           f.path("x.png")),
      CliFailed, r"exit 2: fibrepro render: error: artifact .*absent\.nc does not exist"),
    C("cli-render-bad-suffix", lambda f: cli("render", "fig_4_7", f.good, f.path("x.jpg")),
      CliFailed, r"out: unsupported image suffix in \[.*x\.jpg'\] \(accepted: \.png, \.svg, "
      r"\.pdf, any case\)"),
    C("cli-render-wrong-artifact", lambda f: cli("render", "fig_4_7", f.good, f.path("x.png")),
      CliFailed, r"exit 2: fibrepro render: error: artifact .*good\.nc is not a fig_4_7 "
      r"artifact: No variable named 'aspect_ratio'"),
    C("cli-render-no-provenance",
      lambda f: cli("render", "fig_4_7", f.path("no_commit.nc"), f.path("x.png")), CliFailed,
      r"lacks provenance \['git_commit'\]"),
    C("cli-stage-book-missing-folder",
      lambda f: cli("stage-book", "--book", f.path("no_book"), "--results", f.tmp,
                    "--out", f.path("staged")),
      CliFailed, r"exit 2: fibrepro stage-book: error: .*No such file or directory: "
      r".*no_book"),
]


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> Files:
    made = Files(tmp_path_factory.mktemp("bad_input"), load_config(CONFIG_YAML))
    made.path("latin1.yaml").write_bytes("materials:\n  # d\xe9j\xe0 vu\n  Vf: 0.03\n"
                                          .encode("latin-1"))
    # warm up the netCDF reader, so that its first import is not timed
    read_dataset(made.good)
    return made


#: modules whose exceptions must never reach the caller unexplained
FOREIGN = re.compile(r"[/\\](site-packages|dist-packages)[/\\]")


@pytest.mark.parametrize(
    "case",
    [pytest.param(c, id=c.id, marks=[pytest.mark.xfail(strict=True, reason=c.xfail)]
                  if c.xfail else []) for c in CASES],
)
def test_bad_input_is_rejected_early_and_named(case: Case, files: Files) -> None:
    start = time.perf_counter()
    with pytest.raises(case.exception) as info:
        case.call(files)
    elapsed = time.perf_counter() - start
    message = str(info.value)
    assert re.search(case.pattern, message, flags=re.DOTALL), message
    # raised by fibrepro (or the interpreter), not by numpy, numba, xarray, netCDF4, ...
    origin = str(info.traceback[-1].path)
    assert not FOREIGN.search(origin), f"raised inside {origin}: {message}"
    assert elapsed < TIME_LIMIT, f"took {elapsed:.2f} s: validated late?"


def test_the_table_is_large_and_unique() -> None:
    ids = [c.id for c in CASES]
    assert len(ids) == len(set(ids))
    assert len(CASES) - sum(bool(c.xfail) for c in CASES) >= 60


@pytest.mark.parametrize(
    "call",
    [
        pytest.param(lambda: tw(Em=NAN), id="tandon_weng-Em"),
        pytest.param(lambda: tw(ar=[30.0, NAN]), id="tandon_weng-ar-element"),
        pytest.param(lambda: hsiao_daniel_constants(with_nan(S_LAMINA, (5, 5)), 0.1),
                     id="hsiao_daniel-S66"),
        pytest.param(lambda: hsiao_daniel_constants(S_LAMINA, [0.0, NAN]),
                     id="hsiao_daniel-A_over_L-element"),
        pytest.param(lambda: wavy_stiffness(with_nan(S_LAMINA, (1, 2)), 0.1),
                     id="wavy_stiffness-S23"),
        pytest.param(lambda: sample_mean_stiffness(with_nan(C_LAMINA, (3, 3)), Q4),
                     id="sample_mean-C44"),
        pytest.param(lambda: advani_tucker_stiffness(C_LAMINA, A2_ISO,
                                                     with_nan(A4_ISO, (1, 2, 1, 2))),
                     id="advani_tucker-a4"),
    ],
)
def test_micromechanics_never_returns_nan_silently(call: Callable[[], object]) -> None:
    """A NaN anywhere in the input is an error, never a NaN modulus in the output."""
    with np.errstate(all="raise"), pytest.raises(ValueError, match=r"finite|lie in"):
        call()


def test_cli_bad_config_writes_nothing(files: Files) -> None:
    out = files.path("not_written.nc")
    with pytest.raises(CliFailed):
        cli("compute", "fig_4_7", "-c", CONFIG_YAML,
            files.yaml("nu.yaml", "materials:\n  nu_m: 0.5\n"), "-o", out)
    assert not out.exists()
    assert not any(p.name.startswith(f".{out.name}.") for p in files.tmp.iterdir())
