# hribench: thin wrapper over scripts, cmake and ctest (STYLE 7). Every target works on a fresh
# Debian 12 machine on its own: it installs what it needs (apt) and builds.
#   make reproduce [PROFILE=small|default|full]   every implemented chapter on the embedded data
#   make reproduce-chapter6                        Chapter 6 only (HuRIC, vendored)
#   make test                                      unit + end-to-end tests (ctest)
#   make check                                     small profile vs results/golden/
#   make bench                                     benchmark programs (same-run ratios)
#                                                  and core/learn/oisvm_bench
#   make install PREFIX=/opt/hribench              executable + configs + reference tables
SHELL := /bin/bash
PROFILE ?= default
BUILD ?= build
JOBS ?= $(shell nproc)
HRIBENCH := $(BUILD)/hribench
# Config/dataset file suffix per profile: default has none.
SUFFIX := $(if $(filter default,$(PROFILE)),,-$(PROFILE))

.PHONY: compare-real-scans all setup build test reproduce reproduce-chapter3 reproduce-chapter5 \
        reproduce-chapter4 reproduce-chapter6 reproduce-chapter7 reproduce-chapter8 check bench \
        golden data-chapter3 data-chapter5 data-chapter6 data-chapter7 data-chapter8 fuzz clean format install \
        report screenshots

all: build

setup:
	@bash scripts/setup.sh
	@if [ -x scripts/fetch-meshes.sh ]; then bash scripts/fetch-meshes.sh; fi

$(BUILD)/CMakeCache.txt:
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: setup $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j$(JOBS)

PREFIX ?= /usr/local
# install: PREFIX/bin/hribench and PREFIX/share/hribench/{configs,results/reference,third_party};
# the installed binary finds them from its own location (or $$HRIBENCH_HOME) and writes run
# folders and the cache under the working directory.
install: build
	@cmake --install $(BUILD) --prefix $(PREFIX)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 900

# --- data ------------------------------------------------------------------------------------
data-chapter5: build
	@if [ -f configs/datasets/tombari$(SUFFIX).yaml ]; then \
	  $(HRIBENCH) data tombari --config configs/datasets/tombari$(SUFFIX).yaml; fi

# Chapter 7: SIMULATED InLiDa-like VLP-16 sequences (the real InLiDa is not available).
data-chapter7: build
	@if [ -f configs/datasets/inlida$(SUFFIX).yaml ]; then \
	  $(HRIBENCH) data inlida --config configs/datasets/inlida$(SUFFIX).yaml; fi

data-chapter3: build
	@if [ -f configs/datasets/imageclef2012-synth$(SUFFIX).yaml ]; then \
	  $(HRIBENCH) data rooms --config configs/datasets/imageclef2012-synth$(SUFFIX).yaml; fi
	@# 2013 (RGB + PCD) is read only by chapter3-3dsp: none in the full profile (22 GB unused)
	@if [ -f configs/datasets/imageclef2013-synth$(SUFFIX).yaml ] && \
	    [ -f configs/chapter3-3dsp$(SUFFIX).yaml ]; then \
	  $(HRIBENCH) data rooms --config configs/datasets/imageclef2013-synth$(SUFFIX).yaml; fi

# --- reproductions -----------------------------------------------------------------------------
# run_chapter(NAME): runs configs/NAME$(SUFFIX).yaml into results/runs/NAME$(SUFFIX)/<time>/.
define run_chapter
	@if [ -f configs/$(1)$(SUFFIX).yaml ]; then \
	  $(HRIBENCH) run configs/$(1)$(SUFFIX).yaml --jobs $(JOBS) && \
	  echo "report: results/runs/$(1)$(SUFFIX)/latest/report.html"; \
	else echo "$(1): configs/$(1)$(SUFFIX).yaml not implemented yet, skipped"; fi
endef

reproduce-chapter5: data-chapter5
	$(call run_chapter,chapter5)

reproduce-chapter3: data-chapter3
	$(call run_chapter,chapter3)
	$(call run_chapter,chapter3-3dsp)

# Chapter 6 reads the vendored HuRIC corpus (third_party/huric/); its audio is synthesised.
data-chapter6: build
	@if [ -f configs/datasets/speech$(SUFFIX).yaml ]; then \
	  $(HRIBENCH) data speech --config configs/datasets/speech$(SUFFIX).yaml; fi

reproduce-chapter6: data-chapter6
	$(call run_chapter,chapter6)
	$(call run_chapter,chapter6-asr)

# compare-real-scans [STANFORD=DIR]: issue 12's check on REAL range scans (not shipped: the dragon
# side scans of the Stanford 3D Scanning Repository, see configs/datasets/stanford-dragon.yaml).
# The data sanity check, then Chapter 5's SHOT/FPFH/SI matching on the scan pairs the harness
# chooses, through the harness and through tests/reference/pcl_scan_pairs.cpp (an independent PCL
# program of the same protocol), side by side; exits 1 when an AUC differs by more than 30%.
# Then the Random Views protocol on the same scans: three held-out scans, each against a model
# merged from the other 14 (hribench data stanford-model; configs/chapter5-stanford-model.yaml).
STANFORD_DIR = $(or $(STANFORD),data/stanford-scans/dragon_side)
compare-real-scans: build
	@set -o pipefail; out=results/runs/compare-real-scans; rm -rf $$out; mkdir -p $$out; \
	$(HRIBENCH) data inspect --config configs/datasets/stanford-dragon.yaml dataset.root=$(STANFORD_DIR) \
	  -j $(JOBS) | tee $$out/inspect.txt; \
	pairs=$$(awk '$$1 ~ /~/ {split($$1, p, "~"); printf "%s%s:%s", sep, p[1], p[2]; sep=","}' $$out/inspect.txt); \
	$(HRIBENCH) run configs/chapter5-stanford.yaml dataset.root=$(STANFORD_DIR) \
	  params.method=desc_shot,desc_fpfh,desc_si params.scale=10,15 --jobs $(JOBS) --quiet \
	  --out $$out/harness && \
	$(BUILD)/pcl_scan_pairs_reference --conf $(STANFORD_DIR)/dragonSideRight.conf --pairs "$$pairs" \
	  --scales 10,15 --mr mean --quiet --json $$out/reference.json \
	  --compare $$out/harness/tables/table_5_matching_auc.csv | tee $$out/comparison.txt; \
	rc=$$?; \
	$(HRIBENCH) data stanford-model $(STANFORD_DIR)/dragonSideRight.conf data/stanford-dragon-model && \
	$(HRIBENCH) run configs/chapter5-stanford-model.yaml --jobs $(JOBS) --quiet --out $$out/model && \
	cat $$out/model/tables/table_5_matching_auc.md && exit $$rc


# Chapter 8 runs on the Chapter 5 benchmark data, on SYNTHETIC tabletop scenes (the segmented
# view of 8.2.2.2) and, with STANFORD=/path/to/dragon_side, on the real Stanford dragon scan pairs,
# which are not shipped.
data-chapter8: data-chapter5
	@if [ -f configs/datasets/tabletop$(SUFFIX).yaml ]; then \
	  $(HRIBENCH) data tabletop --config configs/datasets/tabletop$(SUFFIX).yaml; fi

reproduce-chapter8: data-chapter8
	$(call run_chapter,chapter8)
	$(call run_chapter,chapter8-tabletop)
	@if [ -n "$(STANFORD)" ]; then $(HRIBENCH) run configs/chapter8-stanford.yaml \
	  dataset.root=$(STANFORD) --jobs $(JOBS); fi

reproduce-chapter7: data-chapter7
	$(call run_chapter,chapter7)
	$(call run_chapter,chapter7-welcoming)

# Chapter 4 renders its SYNTHETIC home on the fly (core/synth/home.h): no data step.
reproduce-chapter4: build
	$(call run_chapter,chapter4)

reproduce: reproduce-chapter3 reproduce-chapter4 reproduce-chapter5 reproduce-chapter6 \
           reproduce-chapter7 reproduce-chapter8

# check: every golden folder results/golden/<config>/ is compared with a fresh small-profile run.
check:
	@$(MAKE) --no-print-directory reproduce PROFILE=small
	@status=0; for g in results/golden/*/; do \
	  name=$$(basename $$g); \
	  if [ -d results/runs/$$name/latest ]; then \
	    $(HRIBENCH) check results/runs/$$name/latest --against $$g || status=1; \
	  else echo "check: no run for golden $$name"; status=1; fi; \
	done; \
	$(HRIBENCH) report results --check || status=1; exit $$status

# report: rebuild results/index.html (every run of every chapter, newest first).
report: build
	@$(HRIBENCH) report results

# screenshots: the top of each chapter's latest small-profile report, rendered in headless
# Chromium, as docs/screenshots/<chapter>.png (runs the small profile of every chapter first;
# finished jobs come from the cache).
screenshots:
	@$(MAKE) --no-print-directory reproduce PROFILE=small
	@$(HRIBENCH) report results --check --screenshots docs/screenshots

# golden: bless the latest small-profile runs as the new golden tables (review the diff!).
golden:
	@for r in results/runs/*-small/latest; do \
	  [ -d $$r ] || continue; name=$$(basename $$(dirname $$r)); \
	  $(HRIBENCH) golden $$r --into results/golden/$$name; done

bench: build
	@for b in $$($(HRIBENCH) list | awk '/^benchmarks/{f=1;next} f&&NF{print $$1}'); do \
	  echo "== hribench bench $$b"; $(HRIBENCH) bench $$b --json results/bench-$$b.json || exit 1; \
	done
	@echo "== oisvm_bench (online vs batch OISVM vs libsvm, DOGMA's demo problem)"
	@$(BUILD)/core/learn/oisvm_bench --out results/bench-oisvm

fuzz: setup
	@if [ -x scripts/fuzz.sh ]; then bash scripts/fuzz.sh; fi

format:
	@clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD)
