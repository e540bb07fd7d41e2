"""The micromechanics errata page's quoted values, computed again from fibrepro.

Each row names a number the page prints (``book/errata_micromechanics.md``) and how it
is computed: the printed-text variant of an equation (``*_alternatives``, or one
deviation of ``literal_tandon_weng``'s term-by-term transcription against the
Mori-Tanaka referee) or the listing's form, at the page's stated lamina. The test fails
when the code no longer gives the printed digits, or the page no longer prints the number
(``book/_prose_numbers.yaml`` points here for each of them).
"""

from __future__ import annotations

import numpy as np
import pytest

from fibrepro.micromechanics.eshelby import eshelby_components
from fibrepro.micromechanics.eshelby_alternatives import (
    eshelby_components_text,
    spheroid_g_text,
)
from fibrepro.micromechanics.hsiao_daniel import hsiao_daniel_constants
from fibrepro.micromechanics.hsiao_daniel_alternatives import (
    E_x_text,
    nu_xz_text,
    wavy_compliance_numerical,
)
from fibrepro.micromechanics.mori_tanaka import mori_tanaka_constants
from fibrepro.micromechanics.tandon_weng import Constituents, tandon_weng_constants
from tests.conftest import ROOT
from tests.micromechanics.test_hsiao_daniel import S_FIG, constants_of
from tests.micromechanics.test_tandon_weng import literal_tandon_weng
from tests.test_prose_numbers import matches, numbers

PAGE = ROOT / "book" / "errata_micromechanics.md"


def _text(name: str) -> float:
    return float(eshelby_components_text(10.0, 0.35)[name])


def _listing(name: str) -> float:
    return float(getattr(eshelby_components(10.0, 0.35), name))


#: the page's two laminae: Fig. 4.11's and the dense one
FIG_4_11 = Constituents(Ef=100.0, nu_f=0.30, Em=1.0, nu_m=0.35, Vf=0.03, ar=30.0)
DENSE = Constituents(Ef=70.0, nu_f=0.22, Em=3.0, nu_m=0.38, Vf=0.25, ar=10.0)


def _nu12_listing_off(phases: Constituents) -> float:
    """How far the listing's nu12 (nu_f for V_f) is off the volume-fraction form, %."""
    right = float(tandon_weng_constants(phases).nu12)
    return 100.0 * abs(float(tandon_weng_constants(phases, "thesis_listing").nu12) / right - 1)


def _E_x_shortfall(r: float) -> float:
    reference = constants_of(wavy_compliance_numerical(S_FIG, r))["E_x"]
    return 1.0 - float(E_x_text(S_FIG, r)) / reference


def _nu_xz_product_off(r: float) -> float:
    """How far Eq. 4.8's product form of nu_x'z' is off the numerical average."""
    reference = constants_of(wavy_compliance_numerical(S_FIG, r))["nu_xz"]
    return abs(float(nu_xz_text(S_FIG, r)) / reference - 1)


def _text_off(variant: str, name: str, phases: Constituents) -> float:
    """How far one printed-text deviation of Eqs. 2.106-2.117 moves the constant ``name``
    off the Mori-Tanaka referee, as a fraction (|text / referee - 1|)."""
    reference = getattr(mori_tanaka_constants(phases), name)
    text = literal_tandon_weng(phases.Ef, phases.nu_f, phases.Em, phases.nu_m, phases.Vf,
                               phases.ar, variant=variant)[name]
    return abs(text / reference - 1)


def _nu12_listing_median_off(n: int = 20_000, seed: int = 0) -> float:
    """The median of how far the listing's nu12 is off the volume-fraction form, %, over
    ``n`` random laminae drawn uniformly in the page's ranges (Ef/Em in [1, 1000],
    nu_f and nu_m in [0, 0.49], Vf in [0, 0.6]) and the aspect ratio log-uniformly in
    [1.1, 1000] (seeds 0-4 give 11.7 to 12.0)."""
    rng = np.random.default_rng(seed)
    phases = Constituents(Ef=rng.uniform(1.0, 1000.0, n), nu_f=rng.uniform(0.0, 0.49, n),
                          Em=1.0, nu_m=rng.uniform(0.0, 0.49, n), Vf=rng.uniform(0.0, 0.6, n),
                          ar=np.exp(rng.uniform(np.log(1.1), np.log(1e3), n)))
    right = tandon_weng_constants(phases).nu12
    listing = tandon_weng_constants(phases, "thesis_listing").nu12
    return float(np.median(100.0 * np.abs(listing / right - 1)))


#: (the number as the page prints it, its value from the code): Eq. 2.116's five text
#: components against the listing's at ar = 10, nu_m = 0.35; Eq. 2.117's text g at
#: ar = 2 and 10; Eq. 4.8's mislabelled line (nu_z'x' against nu_z'y' at A/L = 0.2) and
#: the text's E_x' without I1 (shortfall at A/L = 0.02), on the Fig. 4.11 lamina; Eq.
#: 2.110's listing form of nu12 against the volume-fraction form, % (both laminae, and
#: the median over random laminae); the text's deviations of Eqs. 2.106-2.117 against
#: Mori-Tanaka (Fig. 4.11's lamina, then the dense one); Eq. 4.8's product form of
#: nu_x'z' at A/L = 0.02 and 0.1 and the text's E_x' at A/L = 0.1
ROWS = [
    ("0.0518", lambda: _text("s1111")), ("0.0442", lambda: _listing("s1111")),
    ("0.438", lambda: _text("s1122")), ("0.243", lambda: _listing("s1212")),
    ("0.2480", lambda: _text("s2211")), ("0.2518", lambda: _listing("s2211")),
    ("0.084", lambda: _text("s2323")), ("0.304", lambda: _listing("s2323")),
    ("4.3", lambda: float(spheroid_g_text(2.0))), ("36", lambda: float(spheroid_g_text(10.0))),
    ("0.368", lambda: hsiao_daniel_constants(S_FIG, 0.2).nu_zx),
    ("0.338", lambda: constants_of(wavy_compliance_numerical(S_FIG, 0.2))["nu_zy"]),
    ("1.5", lambda: _E_x_shortfall(0.02)),
    ("0.38", lambda: _nu12_listing_off(FIG_4_11)), ("2.7", lambda: _nu12_listing_off(DENSE)),
    ("12", _nu12_listing_median_off),
    ("67", lambda: _text_off("E11_no_A", "E11", FIG_4_11)),
    ("95", lambda: _text_off("E11_no_A", "E11", DENSE)),
    ("1.8", lambda: _text_off("E22_A5_1-nu", "E22", FIG_4_11)),
    ("18", lambda: _text_off("E22_A5_1-nu", "E22", DENSE)),
    ("13", lambda: _text_off("G23_S2233", "G23", FIG_4_11)),
    ("49", lambda: _text_off("G23_S2233", "G23", DENSE)),
    ("32", lambda: _text_off("B1_1+Vf", "E11", FIG_4_11)),
    ("44", lambda: _text_off("B1_1+Vf", "E11", DENSE)),
    ("63", lambda: _text_off("D1_nu_f", "E11", FIG_4_11)),
    ("81", lambda: _text_off("D1_nu_f", "E11", DENSE)),
    ("62", lambda: _text_off("g_text", "E11", FIG_4_11)),
    ("5", lambda: _nu_xz_product_off(0.02)), ("44", lambda: _nu_xz_product_off(0.1)),
    ("15", lambda: _E_x_shortfall(0.1)),
]


@pytest.mark.parametrize(("printed", "value"), ROWS, ids=[r[0] for r in ROWS])
def test_the_errata_page_prints_what_the_code_gives(printed, value):
    assert printed in numbers(PAGE.read_text(encoding="utf-8")), printed
    assert matches(printed, value()), (printed, value())
