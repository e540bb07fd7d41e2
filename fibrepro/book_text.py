"""The book's generated text: verdict badges, claims in math, findings as blocks, totals.

Everything here turns :class:`~fibrepro.figures.common.Finding` objects into MyST
markdown for the pages (``fibrepro.book.stage_book`` writes it under ``_generated/``):
a coloured badge per verdict (sphinx-design's ``bdg-*`` roles), the claim, criterion and
measured text with the project's ASCII names typeset as math (:func:`typeset`), one
block per finding, the totals by verdict and variant, and the summary of what holds.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterable, Sequence

from fibrepro.figures.common import Finding, Z
from fibrepro.figures.thresholds import Threshold

#: the sphinx-design badge colour of each verdict
BADGE = {"holds": "success", "does not hold": "danger", "undecided": "warning",
         "reference-dependent": "info"}
#: the order verdicts are counted in
VERDICTS = tuple(BADGE)
#: a measured text longer than this many characters goes into a collapsed detail
LONG_MEASURED = 400

_NUM = r"[0-9]+(?:\.[0-9]+)?(?:e[+-]?[0-9]+)?"
#: (pattern, TeX) pairs applied in order to text outside math;
#: ``<n>`` in TeX is the number the pattern caught, written as TeX (:func:`tex_number`),
#: ``<g>`` the group named ``g``
_RULES: tuple[tuple[str, str], ...] = (
    (rf"E/\(eta gamma_dot\) = (?P<n>{_NUM})", r"E/(\eta\dot\gamma) = <n>"),
    (r"E/\(eta gamma_dot\)", r"E/(\eta\dot\gamma)"),
    (r"lambda = 1 - 1/Nr\^2", r"\lambda = 1 - 1/N_r^2"),
    (r"1 - 1/Nr\^2", r"1 - 1/N_r^2"),
    (rf"\bNr = (?P<n>{_NUM})", r"N_r = <n>"),
    (r"\bNr\b", r"N_r"),
    (rf"\brc = (?P<n>{_NUM})", r"r_c = <n>"),
    (rf"\bar = (?P<n>{_NUM})", r"a_r = <n>"),
    (r"\ba_ij\b", r"a_{ij}"),
    (r"\ba(?P<g>11|22|33|12|13|23)\b", r"a_{<g>}"),
    (r"\bE(?P<g>11|22|33)\b", r"E_{<g>}"),
    (r"\bnu12\b", r"\nu_{12}"),
    (r"\bEf/Em\b", r"E_f/E_m"),
    (r"\bC = infinity\b", r"C = \infty"),
    (rf"\bC (?P<g>[<>]) (?P<n>{_NUM})", r"C <g> <n>"),
    (r"\b4 pi\b", r"4\pi"),
)


def tex_number(text: str) -> str:
    """``2\\times10^{5}`` for ``2e+05``; other numbers unchanged."""
    m = re.fullmatch(r"([0-9.]+)e([+-]?)0*([0-9]+)", text)
    if not m:
        return text
    mant, sign, exp = m.groups()
    exp = ("-" if sign == "-" else "") + exp
    return f"10^{{{exp}}}" if float(mant) == 1.0 else f"{mant}\\times10^{{{exp}}}"


def typeset(text: str) -> str:
    """``text`` with the project's ASCII names of symbols (``E/(eta gamma_dot)``,
    ``1 - 1/Nr^2``, ``a11``, ``nu12``, ...) as inline math; text already in ``$...$``
    is left alone."""
    for pattern, tex in _RULES:
        parts = re.split(r"(\$[^$]*\$)", text)

        def repl(m: re.Match[str], tex: str = tex) -> str:
            found = m.groupdict()
            number, other = found.get("n") or "", found.get("g") or ""
            return "$" + tex.replace("<n>", tex_number(number)).replace("<g>", other) + "$"

        text = "".join(p if p.startswith("$") else re.sub(pattern, repl, p) for p in parts)
    return text


def badge(f: Finding) -> str:
    """The verdict of ``f`` as it reads (``not converged`` included) in its colour."""
    return f"{{bdg-{BADGE[f.verdict]}}}`{f.reading}`"


def _variant(f: Finding) -> str:
    return "" if f.variant == "-" else f"{f.variant} variant"


def numerical_error(f: Finding) -> str:
    """Where the numerical error of ``f``'s estimate comes from, with its size when it
    was measured ("" where the figure makes no statement)."""
    q = f.estimate
    if not q.num_from:
        return ""
    if q.num_from.startswith("not estimated"):
        return f"$e_{{num}}$ {typeset(q.num_from)}"
    return f"$e_{{num}}$ = {q.num:.3g} ({typeset(q.num_from)})"


def converged_text(f: Finding) -> str:
    """The *converged* state of ``f`` and, where stated, its numerical error."""
    extra = numerical_error(f)
    return f"{f.converged}; {extra}" if extra else f.converged


def finding_block(f: Finding) -> str:
    """One finding as a block: badge and variant, then claim, measured (effect with its
    interval, the numbers behind it collapsed when long), criterion, convergence and
    reference, each on its own line."""
    title = f"{badge(f)} {_variant(f)}".strip()
    lines = [":::::{div} fibrepro-finding", f"{title}", "",
             f"**Claim.** {typeset(f.claim)}", "",
             f"**Effect.** {f.effect} (interval: {Z:g} combined standard errors)", ""]
    if f.measured and len(f.measured) > LONG_MEASURED:
        lines += ["::::{dropdown} Measured (the numbers behind the verdict)",
                  typeset(f.measured), "::::", ""]
    elif f.measured:
        lines += [f"**Measured.** {typeset(f.measured)}", ""]
    lines += [f"**Criterion.** {typeset(f.criterion)}", ""]
    tail = f"**Converged.** {converged_text(f)}"
    if f.reference:
        tail += f" · **Reference.** {typeset(f.reference)}"
    lines += [tail, ":::::", ""]
    return "\n".join(lines)


def findings_blocks(found: Iterable[Finding]) -> str:
    """Every finding of a page as a block (:func:`finding_block`)."""
    return "\n".join(finding_block(f) for f in found)


def totals(found: Sequence[Finding]) -> str:
    """Markdown table of the number of findings by verdict (rows) and variant
    (columns), with the totals."""
    variants = list(dict.fromkeys(f.variant for f in found))
    count = Counter((f.verdict, f.variant) for f in found)
    names = [("no rod chain" if v == "-" else v) for v in variants]
    lines = ["| verdict | " + " | ".join(names) + " | all |",
             "|---|" + "---|" * (len(variants) + 1)]
    for verdict in VERDICTS:
        row = [count[(verdict, v)] for v in variants]
        lines.append(f"| {{bdg-{BADGE[verdict]}}}`{verdict}` | "
                     + " | ".join(map(str, row)) + f" | {sum(row)} |")
    lines.append("| all | " + " | ".join(str(sum(count[(d, v)] for d in VERDICTS))
                                         for v in variants) + f" | {len(found)} |")
    return "\n".join(lines) + "\n"


def summary(groups: Sequence[tuple[str, str, str, Sequence[Finding]]]) -> str:
    """"What holds, what does not": the totals, then per figure (``(label, title, page,
    findings)``) the claims that do not hold and those that hold for one variant only."""
    found = [f for *_, fs in groups for f in fs]
    out = [totals(found)]
    failing, split = [], []
    for label, title, page, fs in groups:
        by_claim: dict[str, list[Finding]] = {}
        for f in fs:
            by_claim.setdefault(f.claim, []).append(f)
        for claim, rows in by_claim.items():
            verdicts = {f.variant: f.verdict for f in rows}
            name = label if label.startswith(("Fig.", "Sec.")) else title
            link = f"[{name}]({page}.md)"
            if all(v == "does not hold" for v in verdicts.values()):
                failing.append(f"- {link}: {typeset(claim)}")
            elif len(verdicts) > 1 and len(set(verdicts.values())) > 1 and \
                    "holds" in verdicts.values():
                held = ", ".join(v for v, d in verdicts.items() if d == "holds")
                split.append(f"- {link} (holds for the {held} variant only): "
                             f"{typeset(claim)}")
    out += ["", f"**Does not hold** ({len(failing)} claims, every variant measured):", "",
            *(failing or ["- none"]), "",
            f"**Holds for one variant only** ({len(split)} claims):", "",
            *(split or ["- none"]), ""]
    return "\n".join(out)


def _unrole(text: str) -> str:
    """A docstring's Sphinx roles (``:mod:`x```) as plain inline code for MyST."""
    return re.sub(r":\w+:`", "`", text)


def thresholds_block(found: Sequence[Threshold]) -> str:
    """The numbers a figure's judge uses (:func:`fibrepro.figures.thresholds.thresholds`),
    each name with its value and its reason, names that share one reason on one line, in
    a collapsed dropdown ("" for none)."""
    shared: dict[str, list[Threshold]] = {}
    for t in found:
        shared.setdefault(t.reason, []).append(t)
    rows = [", ".join(f"`{t.name}` = {t.value:g}" for t in group) + ": "
            + (typeset(_unrole(reason)) or "(no reason stated)")
            for reason, group in shared.items()]
    if not rows:
        return ""
    return "\n".join(["::::{dropdown} The thresholds of these verdicts, and why these values",
                       *(f"- {row}" for row in rows), "::::", ""])
