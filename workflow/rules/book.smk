# The Jupyter Book (1.x, offline): stage sources + figures + artifact-derived tables, build.

BOOK_SOURCES = sorted(
    str(p) for p in (ROOT / "book").rglob("*") if p.is_file() and "_build" not in p.parts
) + sorted(str(p) for p in (ROOT / "benchmarks" / "results").glob("*.md"))


rule book:
    input:
        sources=BOOK_SOURCES,
        figures=[figure_files(name) for name in FIGURES],
        numerics=NUMERICS_FIGURES,
        numerics_claims=PUBLISHED / "stability_thesis_cases.nc",
        artifacts=[f"{RESULTS}/{name}/{name}.nc" for name in FIGURES],
        code=sorted({f for name in FIGURES for f in figure_code(name)}
                    | set(source_files("fibrepro.book"))),
    output:
        f"{RESULTS}/book/_build/html/index.html",
    params:
        src=f"{RESULTS}/book/src",
        out=f"{RESULTS}/book",
        book=ROOT / "book",
        results=RESULTS,
    log:
        f"{RESULTS}/book/build.log",
    script:
        "../scripts/build_book.py"
