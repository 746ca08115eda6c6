# RationalMotion - build, test, demo and benchmark entry points.
#
#   make test     install what is missing, then run every test suite (see .ci/test.sh)
#   make demo     build out/demo.FCStd, out/demo.step, out/demo.png (FreeCAD, headless + xvfb)
#   make bench    exact sweep vs Part.makeLoft, writes bench/results.md
#
# The parts of `make test` one by one: test-core, test-fc-core, test-fc, test-gui, test-ocp;
# the FreeCAD suites on FreeCAD 1.0 (a Debian 13 chroot, built on first use and cached outside
# the repository, see .ci/fc1.sh): test-fc1-core, test-fc1, test-fc1-gui (all three: test-fc1-all).
SHELL := /bin/bash
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
XVFB := xvfb-run -a -s "-screen 0 1280x1024x24"
export QTWEBENGINE_CHROMIUM_FLAGS ?= --no-sandbox
OUT := $(ROOT)/out

.PHONY: all test deps deps-fc deps-fc1 test-core test-fc-core test-fc test-gui test-ocp \
	test-fc1-core test-fc1 test-fc1-gui test-fc1-all demo bench clean

all: test

deps:
	@bash $(ROOT)/.ci/test.sh deps

deps-fc:
	@bash $(ROOT)/.ci/test.sh deps-fc

deps-fc1:
	@bash $(ROOT)/.ci/test.sh deps-fc1

test: deps
	@bash $(ROOT)/.ci/test.sh all

test-core:
	@bash $(ROOT)/.ci/test.sh deps-py core

test-fc-core: deps-fc
	@bash $(ROOT)/.ci/test.sh fc-core

test-fc: deps-fc
	@bash $(ROOT)/.ci/test.sh fc

test-gui: deps-fc
	@bash $(ROOT)/.ci/test.sh gui

test-ocp:
	@bash $(ROOT)/.ci/test.sh deps-cq ocp

test-fc1-core: deps-fc1
	@bash $(ROOT)/.ci/test.sh fc1-core

test-fc1: deps-fc1
	@bash $(ROOT)/.ci/test.sh fc1

test-fc1-gui: deps-fc1
	@bash $(ROOT)/.ci/test.sh fc1-gui

test-fc1-all: deps-fc1
	@bash $(ROOT)/.ci/test.sh fc1-core fc1 fc1-gui

# The demo: a FreeCAD document with a profile sketch, a rational motion and its exact
# Bewegflaeche, exported to STEP; then the GUI (under xvfb) renders an isometric picture.
demo: deps-fc
	@mkdir -p $(OUT)
	@rm -f $(OUT)/demo.FCStd $(OUT)/demo.step $(OUT)/demo.png
	cd $(ROOT) && RM_DEMO_OUT=$(OUT) RM_DEMO_STAGE=build timeout 600 freecadcmd resources/examples/demo.py -M $(ROOT)
	cd $(ROOT) && RM_DEMO_OUT=$(OUT) RM_DEMO_STAGE=render timeout 300 $(XVFB) freecad resources/examples/demo.py -M $(ROOT)
	@ok=1; for f in demo.FCStd demo.step demo.png; do \
	  if [ -s $(OUT)/$$f ]; then echo "wrote $(OUT)/$$f ($$(stat -c %s $(OUT)/$$f) bytes)"; \
	  else echo "MISSING $(OUT)/$$f"; ok=0; fi; done; [ $$ok -eq 1 ]

bench: deps-fc
	cd $(ROOT) && RM_BENCH_OUT=$(ROOT)/bench/results.md freecadcmd bench/bench_sweep.py
	@test -s $(ROOT)/bench/results.md && cat $(ROOT)/bench/results.md

clean:
	rm -rf $(OUT) .pytest_cache tests/.pytest_cache
