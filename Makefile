# CableTract living paper. `make help` lists the targets.
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
# The environment is (re)installed when the content of its inputs changes, not their file dates
# (a fresh clone gives every file a new date).
ENV_HASH := $(shell cat pyproject.toml constraints.txt | sha256sum | cut -c1-16)
STAMP := $(VENV)/.installed-$(ENV_HASH)
JB := $(BIN)/jupyter-book
NOTEBOOKS := $(sort $(wildcard notebooks/[0-9]*.py))
NB ?= $(NOTEBOOKS)
HAVE_XELATEX := $(shell command -v xelatex >/dev/null 2>&1 && command -v latexmk >/dev/null 2>&1 && echo yes)
PYTEST := $(BIN)/python -m pytest
# notebooks executed at a time by `make book` (scripts/execute_book.py): one per core
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
export PYDEVD_DISABLE_FILE_VALIDATION := 1
# Every kernel, test and study started from here imports the ctlib of this checkout: the checkout
# goes first on the path (the caller's path is kept after it), and ctlib refuses to import from
# anywhere else while CTLIB_CHECKOUT is set.
export CTLIB_CHECKOUT := $(CURDIR)
export PYTHONPATH := $(CURDIR)$(if $(PYTHONPATH),:$(PYTHONPATH))

.DEFAULT_GOAL := help
.PHONY: help env executed pdf-copy book html pdf sphinx-html sphinx-pdf pdf-check sys-deps test unit lint format nbval book-check book-nbval nbval-built test-stages studies atlas baseline nb bench clean page lock wheel-check doctor copycheck new-chapter scaffold-check dem assess

help: ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/' | awk -F'\t' '{printf "  make %-10s %s\n", $$1, $$2}'

$(STAMP):
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -c constraints.txt -e ".[book,test]"
	$(BIN)/python -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (ctlib)" >/dev/null
	rm -f $(VENV)/.installed*
	touch $@

env: $(STAMP) ## create the virtual environment in .venv (once)

# The two generated pages are regenerated only when what they are read from is newer (a stamp
# in _build records when; the scripts rewrite a page only when its text changes, since Sphinx
# reads a page again whenever its file is newer).
CTLIB_SOURCES := $(shell find ctlib -name '*.py' -not -path '*/__pycache__/*')
PAGE_SOURCES := $(NOTEBOOKS) $(shell find book -name '*.py' -not -path 'book/_ext/*')
GENERATED_PAGES := _build/.stamps/api _build/.stamps/code_map
_build/.stamps/api: $(CTLIB_SOURCES) scripts/api_page.py | env
	$(BIN)/python scripts/api_page.py
	@mkdir -p $(@D) && touch $@
_build/.stamps/code_map: $(CTLIB_SOURCES) $(PAGE_SOURCES) scripts/code_map.py | env
	$(BIN)/python scripts/code_map.py
	@mkdir -p $(@D) && touch $@

executed: env $(GENERATED_PAGES)
	@# the atlas pages are re-executed only when the library, data, environment or studies/ changed
	@$(BIN)/python scripts/cache_key.py --atlas-fresh || { $(ATLAS) \
	  && $(BIN)/python scripts/cache_key.py --atlas-done; }
	$(BIN)/python scripts/cache_key.py _build
	$(BIN)/python scripts/execute_book.py --jobs $(JOBS) _build

# latexmk in its -xelatex mode: each xelatex pass writes an .xdv and xdvipdfmx makes the PDF once
# (not on every pass), at compression level 1 (book/_latex/latexmkrc); as
# ctlib.book.assess.LATEXMK_ENV does
LATEXMK_ENV = LATEXMKOPTS=-xelatex LATEXMKRCSYS=$(CURDIR)/book/_latex/latexmkrc

# The LaTeX build keeps its own Sphinx environment (scripts/jb_build.py), so the HTML and the
# LaTeX builds run side by side, each reading only the pages that changed. Only a folder where
# the HTML build has read the pages and the LaTeX build has not (after `make html`, or in
# book-check: LATEX_FROM_HTML=yes) builds the HTML first and starts the LaTeX build from a
# copy of what it read: in book-check the other stages of `make test` need the second core
# more than the LaTeX build needs to read every page itself.
LATEX_DOCTREES := _build/.doctrees-latex
JB_LATEX := $(BIN)/python scripts/jb_build.py --doctrees=$(LATEX_DOCTREES)
LATEX_FROM_HTML ?=

html: executed ## execute every notebook (JOBS at a time) and build the HTML report, no PDF (the writing loop)
	$(MAKE) --no-print-directory sphinx-html
	@echo "HTML report: _build/html/index.html"

book: executed ## execute every notebook, build the HTML report (and the PDF if xelatex is present)
ifeq ($(HAVE_XELATEX),yes)
	@if [ ! -f $(LATEX_DOCTREES)/environment.pickle ] \
	  && { [ -f _build/.doctrees/environment.pickle ] || [ -n "$(LATEX_FROM_HTML)" ]; }; then \
	  $(MAKE) --no-print-directory sphinx-html && $(MAKE) --no-print-directory sphinx-pdf; \
	else $(MAKE) --no-print-directory -j$(JOBS) --output-sync=target sphinx-html sphinx-pdf; fi
	@$(MAKE) --no-print-directory pdf-copy
	@echo "HTML report: _build/html/index.html"
	@echo "PDF report: _build/latex/cabletract.pdf"
else
	$(MAKE) --no-print-directory sphinx-html
	@echo "xelatex not found: PDF skipped (run 'sudo make sys-deps' then 'make pdf')"
endif

pdf: env ## build the PDF report (needs the TeX set of 'make sys-deps'); reuses executed notebooks
	$(MAKE) --no-print-directory sphinx-pdf
	@echo "PDF report: _build/latex/cabletract.pdf"
	$(MAKE) --no-print-directory pdf-copy

sphinx-html:
	$(JB) build . --builder html -W -n --keep-going

sphinx-pdf:
	@if [ ! -f $(LATEX_DOCTREES)/environment.pickle ] && [ -f _build/.doctrees/environment.pickle ]; then \
	  rm -rf $(LATEX_DOCTREES).tmp && cp -a _build/.doctrees $(LATEX_DOCTREES).tmp \
	  && rm -rf $(LATEX_DOCTREES) && mv $(LATEX_DOCTREES).tmp $(LATEX_DOCTREES) \
	  && echo "LaTeX build started from the pages the HTML build read"; fi
	$(LATEXMK_ENV) $(JB_LATEX) build . --builder pdflatex -W -n --keep-going

# the HTML's download menu links to the PDF next to it (book/_static/pdf_download.js); the
# marker cabletract-pdf.js, written next to it, tells the pages that it is there (a script,
# so pages opened straight from the disk can read it too)
pdf-copy:
	@if [ -d _build/html ]; then cp _build/latex/cabletract.pdf _build/html/cabletract.pdf.tmp \
	  && mv _build/html/cabletract.pdf.tmp _build/html/cabletract.pdf \
	  && echo 'window.cabletractPdf = "cabletract.pdf";' > _build/html/cabletract-pdf.js.tmp \
	  && mv _build/html/cabletract-pdf.js.tmp _build/html/cabletract-pdf.js \
	  && echo "PDF copied to _build/html/cabletract.pdf"; fi

pdf-check: pdf ## build the PDF, then fail on overfull boxes > 10 pt or undefined references in its log
	$(BIN)/python scripts/check_latex_log.py _build/latex/cabletract.log

sys-deps: ## install the Debian TeX set for the PDF, and pdftoppm to look at its pages (as root)
	apt-get update -qq
	DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
	  texlive-latex-recommended texlive-latex-extra texlive-fonts-recommended \
	  texlive-xetex latexmk fonts-freefont-otf make poppler-utils

lint: env ## ruff check, ruff format --check, the import layers and the notebook shape
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/python scripts/check_layers.py
	$(BIN)/python scripts/notebook_stats.py --check

format: env ## apply ruff's formatter and autofixes
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .

# The unit tests run on JOBS processes (pytest-xdist); a test file stays on one of them, so
# its module fixtures are computed once.
unit: env ## unit tests and the docstring examples of ctlib (quick everyday loop)
	$(PYTEST) -q -n $(JOBS) --dist loadfile --doctest-modules -m "not wheel" tests ctlib

wheel-check: env ## build the wheel, install it in a throwaway venv outside the checkout, run it there
	$(PYTEST) -q -rP -m wheel tests/test_packaging.py

nbval: env ## notebook regression against the stored baselines (all, or NB=notebooks/NN_x.py)
	PYTHONPATH=$(CURDIR)/tests:$$PYTHONPATH $(PYTEST) -q -p nbval_history --nbval --nbval-current-env \
	  --nbval-sanitize-with tests/nbval_sanitize.cfg $(patsubst %.py,%.ipynb,$(NB))

nbval-built: env ## nbval against the notebooks the last make book executed (compares, executes nothing)
	PYTHONPATH=$(CURDIR)/tests:$$PYTHONPATH $(PYTEST) -q -p nbval_history --nbval \
	  --nbval-executed _build/.jupyter_cache \
	  --nbval-sanitize-with tests/nbval_sanitize.cfg $(patsubst %.py,%.ipynb,$(NB))

# A clean Sphinx build (every page read and written again, so -W sees every warning); the
# keyed results it reads (executed notebooks, study results, the claims audit: scripts/
# cache_key.py, ctlib.cache) are kept while the library, data and environment are unchanged.
# _build/latex is kept too: Sphinx writes the whole .tex again, and latexmk reruns xelatex
# until the auxiliary files it keeps there agree with the new .tex (as from scratch, in fewer
# passes); the log checked is that of the run that made the PDF.
SPHINX_OUT := _build/html _build/.doctrees _build/jupyter_execute \
  $(LATEX_DOCTREES) _build/latex_execute
book-check: env ## clean Sphinx build with -W in HTML (and PDF + its LaTeX-log check where xelatex is present)
	rm -rf $(SPHINX_OUT)
	$(MAKE) --no-print-directory book LATEX_FROM_HTML=yes
ifeq ($(HAVE_XELATEX),yes)
	$(BIN)/python scripts/check_latex_log.py _build/latex/cabletract.log
endif

# Each notebook is executed once: by the clean book build; nbval then compares the outputs that
# build stored with the baselines (nbval-built; `make nbval` alone still executes them). The
# stages before it run JOBS at a time, the book build (the longest) first, so the other stages
# use the core its Sphinx and LaTeX runs leave idle; each stage's output is printed whole when
# it ends.
test: ## everything CI runs: lint, unit tests, wheel smoke test, scaffold, clean book build (-W), nbval on its outputs
	$(MAKE) --no-print-directory -j$(JOBS) --output-sync=target test-stages

test-stages: book-nbval lint unit wheel-check scaffold-check

# nbval compares as soon as the book is built, while the other stages still run
book-nbval: book-check
	$(MAKE) --no-print-directory nbval-built

studies: env ## papermill runs of the study matrices in studies/*.yaml -> _build/studies/
	$(BIN)/python -m ctlib studies studies/*.yaml --out _build/studies --force

ATLAS = $(BIN)/python -m ctlib atlas studies/site_atlas.yaml --out book/atlas/generated
atlas: env ## execute the site atlas (studies/site_atlas.yaml) into book/atlas/generated/ for the book
	$(ATLAS)

baseline: env ## re-execute notebooks (NB=...) and store their outputs as nbval baselines
	$(BIN)/python -m ctlib studies baseline $(NB)

nb: env ## execute notebooks (NB=notebooks/02_physics.py) into _build/nb/ without building the book
	$(BIN)/python -m ctlib studies execute $(NB) --out _build/nb

bench: env ## run every benchmark in benchmarks/ (see benchmarks/README.md)
	@for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean: ## remove build outputs (keeps .venv)
	rm -rf _build .pytest_cache .ruff_cache

page: env ## build one chapter alone as HTML with the book's configuration (NB=notebooks/02_physics.py)
	@test -n "$(filter-out $(NOTEBOOKS),$(NB))$(word 2,$(NB))" && { echo "page: give one chapter, e.g. make page NB=notebooks/02_physics.py"; exit 2; } || true
	$(BIN)/python scripts/page_toc.py $(NB) _build/page
	$(JB) build . --toc _build/page/_toc.yml --config _build/page/_config.yml --path-output _build/page -n --keep-going
	@echo "Page: _build/page/_build/html/index.html"

new-chapter: env ## scaffold a chapter: NAME=topic PART=models|verification [LEDGER=prefix_,...]
	@test -n "$(NAME)" -a -n "$(PART)" || { echo "usage: make new-chapter NAME=topic PART=models|verification [LEDGER=prefix_,...]"; exit 2; }
	$(BIN)/python scripts/new_chapter.py $(NAME) $(PART) $(if $(LEDGER),--ledger $(LEDGER))

scaffold-check: env ## scaffold a throw-away chapter in a temporary copy and run the contributor's loop on it
	bash scripts/scaffold_check.sh $(VENV)

dem: env ## regenerate the S3 3-D DEM artefact data/dem3d (about 50 min for one core; JOBS passes at once, default one per core; FORCE=1 to replace it)
	nice -n 10 $(BIN)/python -m ctlib.verification.s3_soil_tool.sweep --out data/dem3d/ --jobs $(JOBS) $(if $(FORCE),--force)

WEATHER ?= data/examples/723170TYA.CSV
FIELDS ?= data/fields/farm_5field.geojson
assess: env ## one farm's report: WEATHER=file FIELDS=file.geojson [OUT=dir] [ARGS="--set pv_area_m2=20 --pdf"]
	$(BIN)/python -m ctlib assess --weather $(WEATHER) --fields $(FIELDS) --out $(or $(OUT),_build/assess) $(ARGS)

lock: ## regenerate constraints.txt from a fresh environment resolved from the registries
	$(PYTHON) scripts/lock.py --out constraints.txt

doctor: env ## which ctlib the kernel imports, the environment's versions, TeX present or not
	$(BIN)/python scripts/doctor.py

copycheck: ## prose that repeats the paper word for word (needs ../shared/tools/copycheck.py)
	$(PYTHON) ../shared/tools/copycheck.py .
