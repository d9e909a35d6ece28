PY ?= python3

.PHONY: check install dev test test-slow test-bars test-all lint bench golden avatar clean

check:              ## fresh machine: system packages, editable install, every test (CI runs this)
	bash scripts/system-deps.sh
	$(PY) -m pip install -q -e '.[test,cluster]'
	@# The heaviest bar measures run in a second pytest beside the rest: the suite keeps one
	@# core busy for most of its hour, and they would add a sixth to it on their own.
	$(PY) -m pytest -q -p no:cacheprovider -m bars > .bars.log 2>&1 & bars=$$!; \
	$(PY) -m pytest -q -m '(slow or not slow) and not bars'; main=$$?; \
	wait $$bars; rc=$$?; echo "--- the bar measures (pytest -m bars):"; cat .bars.log; \
	rm -f .bars.log; test $$main -eq 0 && test $$rc -eq 0

install:            ## install signtrans (non-editable) with its runtime dependencies
	$(PY) -m pip install .

dev:                ## editable install with the test tools (and Dask, for the cluster tests)
	$(PY) -m pip install -e '.[test,cluster]'

test:               ## the fast suite (a few minutes on 2 cores)
	$(PY) -m pytest -q

test-slow:          ## only the heavy checks (marked slow)
	$(PY) -m pytest -q -m slow

test-bars:          ## only the heaviest bar measures (minutes of CPU each)
	$(PY) -m pytest -q -m bars

test-all:           ## everything, as CI runs it
	$(PY) -m pytest -q -m 'slow or not slow'

lint:
	$(PY) -m ruff check signtrans tests benchmarks

bench:              ## speed and memory figures (never asserted in tests)
	$(PY) benchmarks/run.py

golden:             ## regenerate the golden images in tests/golden/
	SIGNTRANS_REGEN_GOLDEN=1 $(PY) -m pytest -q tests -k golden

avatar:             ## regenerate the bundled avatar in models/ from its generator
	$(PY) -m signtrans.character.avatar

clean:
	rm -rf build dist *.egg-info .pytest_cache .hypothesis
