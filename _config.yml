# Jupyter Book 1 configuration of the CableTract living paper.
title: "CableTract: an executable feasibility study"
author: "The CableTract contributors"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns:
  - "notebooks/*.ipynb"
  - ".venv/**"
  - "_build/**"
  - ".pytest_cache/**"
  - ".git/**"
  - "**/.ipynb_checkpoints/**"
  - "README.md"
  - "DEVELOPING.md"
  - "ctlib/**"
  - "data/**"
  - "tests/**"
  - "studies/**"
  - "benchmarks/**"
  - "scripts/**"

execute:
  # jupyter-cache re-executes a notebook when its code cells change; make book also clears the
  # cache when the library, the data or the environment change (scripts/cache_key.py), so a
  # page is never stale. The PDF build reuses the executed notebooks.
  execute_notebooks: cache
  # the site-atlas pages are notebooks executed by `make atlas` (papermill); render them as they are
  exclude_patterns:
    - "book/atlas/generated/*.ipynb"
  timeout: 600
  allow_errors: false
  stderr_output: remove-warn

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist
    - substitution

latex:
  latex_engine: xelatex
  use_jupyterbook_latex: true
  latex_documents:
    targetname: cabletract.tex

bibtex_bibfiles:
  - book/references.bib

html:
  use_repository_button: false
  use_issues_button: false
  home_page_in_navbar: true

sphinx:
  # merge the dictionaries below into Jupyter Book's (html_theme_options) instead of replacing them
  recursive_update: true
  extra_extensions:
    - sphinx.ext.autodoc
    - sphinx.ext.napoleon
  local_extensions:
    offline_mathjax: book/_ext
    latex_layout: book/_ext  # PDF: tables sized to the text width; no links into HTML-only pages
    execution_deps: book/_ext  # a notebook page is read again whenever its notebook is re-executed
    offline_plotly: book/_ext  # HTML: plotly.js from the plotly wheel, on pages with explorable figures
  config:
    mathjax_path: mathjax/tex-chtml.js
    # sphinx-jupyterbook-latex sets this to 2 for the LaTeX build of a book with parts, after
    # Sphinx has compared the configuration with the stored environment; stated here for every
    # builder, the HTML and the LaTeX builds have one configuration and neither makes the other
    # re-read every page (the HTML's pages are unnumbered, so it changes nothing there)
    numfig_secnum_depth: 2
    # documented objects are not entries of the table of contents: the library reference's
    # 488 made every page's sidebar copy them (a clean HTML build 48.7 -> 33.1 s); the
    # reference lists its own modules instead (scripts/api_page.py)
    toc_object_entries: false
    nb_custom_formats:
      .py:
        - jupytext.reads
        - fmt: py:percent
    nb_execution_raise_on_error: true
    nb_execution_show_tb: true
    nb_merge_streams: true
    nb_render_markdown_format: myst  # Markdown outputs (the PDF tables) may contain pipe tables
    # explorable figures (ctlib.figures.interactive) carry both text/html and image/png: the
    # HTML takes the explorable one, the PDF the image, never the HTML (myst-nb's defaults, stated)
    nb_mime_priority_overrides:
      - ["html", "text/html", 30]
      - ["latex", "image/png", 20]
      - ["latex", "text/html", null]
    bibtex_reference_style: author_year
    # "ref.python": several studies name their classes Config and Result; a bare name in a
    # signature is ambiguous to Sphinx, the qualified one in the page is not
    suppress_warnings: ["mystnb.unknown_mime_type", "ref.python"]
    latex_additional_files: ["book/_latex/bbm.sty", "book/_latex/cabletract-layout.sty"]
    # PDF: A4, chapters may start on any page (no blank pages), no index (the library
    # reference, whose objects it would list, is in the HTML only); cabletract-layout.sty:
    # identifiers never hyphenated, table cells wrap ragged-right, floats fill their pages
    latex_elements:
      papersize: a4paper
      pointsize: 10pt
      extraclassoptions: openany,oneside
      sphinxsetup: "hmargin={2.2cm,2.2cm}, vmargin={2.4cm,2.4cm}"
      preamble: "\\usepackage{cabletract-layout}"
      printindex: ""
    latex_table_style: ["booktabs", "colorrows"]
    latex_domain_indices: false
    latex_use_xindy: false  # makeindex ships with TeX Live; xindy would be another package
    html_show_sourcelink: false
    html_static_path: ["book/_static"]
    html_css_files: ["cabletract.css"]
    # the download menu of every page also offers the PDF edition, which `make pdf` copies
    # next to the HTML (book/_static/pdf_download.js)
    html_js_files: ["pdf_download.js"]
    html_theme_options:
      use_download_button: true
    autodoc_member_order: bysource
    # numpydoc type phrases ("float or array", "{'a', 'b'}") are not cross-reference targets
    # and third-party targets cannot resolve offline (no intersphinx)
    nitpick_ignore_regex:
      - ["py:class", ".*"]
      - ["py:obj", ".*"]
      - ["py:data", ".*"]
      - ["py:(func|meth|mod|attr|exc)", "(matplotlib|numpy|scipy|pandas|shapely|pvlib|SALib|pyproj|papermill|nbformat)\\..*"]
      # Python's builtins have no target offline either
      - ["py:(func|class|exc)", "(hash|len|int|float|str|bool|dict|list|tuple|set|range|open|print|ValueError|TypeError)"]
    autodoc_typehints: none
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    napoleon_use_rtype: false
