# Jupyter Book 1.x configuration. The book is built offline by `snakemake --cores 2`
# (rule `book`) from a staged copy of this folder that also holds the figures and the
# tables read from the artifacts (fibrepro.book.stage_book).
title: "fibrepro: replicating Zhang's flexible-fibre thesis"
author: fibrepro developers
copyright: "2026"
only_build_toc_files: true

execute:
  execute_notebooks: "off"

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false
  home_page_in_navbar: true

latex:
  use_jupyterbook_latex: false  # the book is published as HTML only

launch_buttons:
  notebook_interface: classic
  thebe: false
  binderhub_url: ""
  colab_url: ""
  jupyterhub_url: ""

parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath
    - colon_fence
    - deflist

sphinx:
  config:
    # MathJax from a local copy (django-static-mathjax's MathJax 3.2.2), not a CDN
    # (Sphinx resolves a relative mathjax_path against _static/, hence the ../)
    mathjax_path: ../mathjax/tex-chtml.js
    html_extra_path: ["_extra"]
    html_show_sourcelink: false
    # captions carry the thesis's figure numbers ("Regenerated Fig. 3.5"); Sphinx's own
    # running numbers would print a second one in front of them (and the LaTeX extension,
    # off below, would switch them back on: it sets numfig for every builder)
    numfig: false
    suppress_warnings: ["myst.header"]
    exclude_patterns: ["_generated/*.md", "errata_*.md"]
