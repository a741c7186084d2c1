# hdgear: `make` builds the default gear set's SCAD files, and its print files as STL and 3MF
# (the printable demonstrator, examples/demo.toml): out/<set>/print/ holds every printable part
# (source, STL, 3MF), out/<set>/assembled/ the assembled, deformed state (not for a slicer).
# `make test` runs the tests.
#   make CONFIG=examples/paper.toml      another gear set (output in out/<file stem>/)
#   make scad | stl | png | dxf | gif | bundle | plates | docs | bench | test | test-fast | upgrade | clean
#   make OPENSCAD=/path/to/openscad      a particular OpenSCAD (default: `openscad` on PATH)
#   make PARAMS=name                     render with the Customizer parameter set `name` (print/<part>.json)
#   make OUT=out-dd                      make a folder again the way it was made (its config and every --set)
#   make CONFIG=x.toml SET="k=v k2=v2"   hdgear scad x.toml --set k=v --set k2=v2 (RECIPE=new: into a folder
#                                        made otherwise, making it anew)

VENV     := .venv
PYTHON3  ?= python3
# A user's value reaches a shell line only as one word quoted by make's own rules: $(call sq,VALUE)
# is VALUE in '...' (each ' written as '\''), whatever it holds.
sq        = '$(subst ','\'',$(1))'
define NEWLINE


endef
# CONFIG and OUT are file names in make's own rules as well: a character make reads as its own (a
# space, ':', '%', '#', '$', '=', ';', quotes, ...) is refused in one line, before anything runs.
MAKE_ODD := ' " ` ; & | < > ( ) * ? [ ] { } ! \ : % = \# $$
odd_in    = $(strip $(if $(findstring $(NEWLINE),$(1)),newline) $(foreach c,$(MAKE_ODD),$(if $(findstring $(c),$(1)),$(c))))
shown     = $(subst $(NEWLINE),\n,$(1))
CONFIG   ?= examples/demo.toml
# make splits file names at spaces: say so in one line instead of pages of warnings.
ifneq ($(words $(CONFIG)),1)
$(error hdgear: error: CONFIG="$(call shown,$(CONFIG))": make cannot use a file name with a space (or none); rename the file, or run $(VENV)/bin/hdgear scad "$(call shown,$(CONFIG))" --out DIR directly)
endif
ifneq ($(call odd_in,$(value CONFIG)),)
$(error hdgear: error: CONFIG=$(call shown,$(value CONFIG)): make cannot use a file name with $(firstword $(call odd_in,$(value CONFIG))) in it (make reads it as its own); rename the file, or run $(VENV)/bin/hdgear scad FILE --out DIR directly)
endif
NAME     := $(basename $(notdir $(CONFIG)))
OUT      ?= out/$(NAME)
ifneq ($(words $(OUT)),1)
$(error hdgear: error: OUT="$(call shown,$(OUT))": make cannot use a folder name with a space (or none); choose another OUT)
endif
ifneq ($(filter command line environment%,$(origin OUT)),)
ifneq ($(call odd_in,$(value OUT)),)
$(error hdgear: error: OUT=$(call shown,$(value OUT)): make cannot use a folder name with $(firstword $(call odd_in,$(value OUT))) in it (make reads it as its own); choose another OUT, or run $(VENV)/bin/hdgear scad FILE --out DIR directly)
endif
endif
# PARAMS and SET may hold any character, quoted by sq where they reach a shell; but a $ on make's
# command line is make's own (a variable, a function): refused, where it is not written $$.
make_dollar = $(findstring $$,$(subst $$$$,,$(value $(1))))
$(foreach v,PARAMS SET,$(if $(filter command line environment%,$(origin $(v))),$(if $(call make_dollar,$(v)),$(error hdgear: error: $(v)=$(call shown,$(value $(v))): make reads a $$ as its own (a variable or a function, run by make); write $$$$ for a $$ in the name))))
# SET="k=v k2=v2": the --set overrides hdgear scad gets (each one word). RECIPE=new: make a folder made
# with another config or SET anew with these; without it, a folder is made again the way it was
# made (its manifest's recipe, scripts/recipe.py), and a different CONFIG or SET is refused in one line.
SET      ?=
RECIPE   ?=
ifneq ($(wildcard $(OUT)/.hdgear-manifest.json),)
FOLDER_RECIPE := $(shell $(PYTHON3) scripts/recipe.py $(call sq,$(OUT)) $(call sq,$(CONFIG)) $(call sq,$(origin CONFIG)) $(call sq,$(SET)) $(call sq,$(origin SET)) $(call sq,$(RECIPE)) 2>&1)
ifeq ($(firstword $(FOLDER_RECIPE)),use)
override CONFIG := $(word 2,$(FOLDER_RECIPE))
override SET    := $(wordlist 3,$(words $(FOLDER_RECIPE)),$(FOLDER_RECIPE))
else ifneq ($(FOLDER_RECIPE),)
$(error $(FOLDER_RECIPE))
endif
endif
SET_ARGS  = $(foreach s,$(SET),--set $(call sq,$(s)))
# make PARAMS=name: render each part with the OpenSCAD Customizer parameter set `name` saved in
# the part's own <part>.json beside its .scad, e.g. $(OUT)/print/spacer.json (OpenSCAD's -p FILE -P NAME);
# parts without it keep the defaults.
PARAMS   ?=
PY       := $(VENV)/bin/python
HDGEAR   := $(VENV)/bin/hdgear
OPENSCAD ?= openscad
export OPENSCAD
# A parameter set that no part has is a typo: OpenSCAD itself would silently render the defaults.
ifneq ($(PARAMS),)
PARAMS_ERROR := $(shell $(PYTHON3) scripts/param_set.py check $(call sq,$(OUT)) $(call sq,$(PARAMS)) 2>&1)
ifneq ($(PARAMS_ERROR),)
$(error $(PARAMS_ERROR))
endif
endif

# The output folder's layout (generator/foundation/layout.py): the printable parts, each with its source,
# in $(OUT)/print/; the assembled, deformed state (not for a slicer) in $(OUT)/assembled/.
# The part lists (PRINTS, ASSEMBLED, ASSEMBLED_MESHES, LIBFILES, PROFILES) come from the part records
# (generator/kit/parts/): `hdgear scad` writes them into $(OUT)/parts.mk, included here. An included file
# rather than asking `$(PY) -m generator.kit.parts` at parse time: on a fresh clone the venv does not
# exist yet when make first reads this file, while a missing parts.mk is simply remade (through the
# venv and `hdgear scad`) and make starts again with the lists. Goals that need no part (clean, venv,
# test, ...) do not include it, so that they build nothing.
NO_PARTS := clean venv openscad test-tools test test-plates upgrade bench test-step step-kernel
ifneq ($(or $(if $(MAKECMDGOALS),,all),$(filter-out $(NO_PARTS),$(MAKECMDGOALS))),)
-include $(OUT)/parts.mk
endif
PARTS    := $(ASSEMBLED) $(PRINTS)
PD       := $(OUT)/print
AD       := $(OUT)/assembled
# A part's folder: $(call dir_of,part)
dir_of    = $(if $(filter $(ASSEMBLED),$(1)),$(AD),$(PD))
DATA     := $(OUT)/gear_set_points.scad
LIB      := $(LIBFILES:%=$(OUT)/lib/%)
FITSFILE := $(FITS:%=$(OUT)/%)
GENERATED := $(PRINTS:%=$(PD)/%.scad) $(ASSEMBLED:%=$(AD)/%.scad) $(DATA) $(LIB) $(FITSFILE)
STLS     := $(PRINTS:%=$(PD)/%.stl) $(ASSEMBLED_MESHES:%=$(AD)/%.stl)
PNGS     := $(PRINTS:%=$(PD)/%.png) $(ASSEMBLED:%=$(AD)/%.png)
DXFS     := $(foreach p,$(PROFILES),$(call dir_of,$(p))/$(p).dxf $(call dir_of,$(p))/$(p).svg)
# The flat layout of earlier versions rendered every file at the top of $(OUT): stale there now.
FLAT_RENDERS = $(wildcard $(foreach p,$(PARTS) output_flange exploded,$(foreach e,stl 3mf png gif dxf svg,$(OUT)/$(p).$(e) $(OUT)/$(p).$(e).log)))
SOURCES  := $(wildcard generator/*.py generator/*/*.py generator/*/*/*.py templates/*.j2 scad/*.scad)

# Newer OpenSCAD (after 2021.01) has the much faster Manifold backend: use it where present.
OPENSCAD_FLAGS = $(shell $(OPENSCAD) --help 2>&1 | grep -q -- '--backend' && echo --backend=manifold)

.PHONY: all scad stl png dxf gif bundle plates plates-gcode docs test test-fast test-ranges test-plates bench upgrade clean venv openscad test-tools FORCE 3mf slice summary guide readme step step-kernel test-step
.DELETE_ON_ERROR:
.SECONDEXPANSION:

all: stl 3mf summary
	@echo "hdgear: print files (STL and 3MF, laid as they print): $(PD)/; summary: $(OUT)/print_summary.md"
	@echo "hdgear: assembled, deformed state (to look at, not to print): $(AD)/"

# The venv holds exactly the tested set: every package pinned in constraints.txt (`make upgrade`
# moves the pins). pip's output goes to $(VENV)/pip.log; a failure prints its tail.
venv: $(VENV)/.installed
$(VENV)/.installed: pyproject.toml constraints.txt
	@$(PYTHON3) -c 'import sys; sys.exit(sys.version_info < (3, 11))' || { echo "hdgear: error: Python 3.11 or newer is needed as $(PYTHON3) (make PYTHON3=/path/to/python3.11)" >&2; exit 1; }
	@echo "hdgear: installing the pinned Python packages (constraints.txt) into $(VENV)/, about a minute ..."
	@$(PYTHON3) -m venv $(VENV)
	@$(VENV)/bin/pip install --upgrade pip >$(VENV)/pip.log 2>&1 && \
	  $(VENV)/bin/pip install -c constraints.txt -e '.[test,docs]' >>$(VENV)/pip.log 2>&1 || \
	  { tail -n 15 $(VENV)/pip.log >&2; echo "hdgear: error: pip install failed; the whole log is $(VENV)/pip.log" >&2; exit 1; }
	@$(VENV)/bin/python -m compileall -q generator >/dev/null   # cached byte code: the fast commands start faster
	@touch $@

# OpenSCAD (installed where missing), and one line where it is not the version the tests ran with.
openscad:
	@scripts/ensure_openscad.sh >/dev/null
	@$(PYTHON3) scripts/pins.py tools --warn

# What the tests use besides OpenSCAD: xvfb-run for pictures, PrusaSlicer as a client of the STLs,
# MCAD (openscad-mcad) to render the library beside another one.
test-tools:
	@WANT_XVFB=1 WANT_PRUSA=1 WANT_MCAD=1 scripts/ensure_openscad.sh >/dev/null

# One hdgear run writes every file of the gear set; it rewrites only files whose text changed,
# so an STL is rebuilt only when its own inputs really changed.
# The meshes and pictures at the top of the folder (the flat layout) go only where make's record
# (render.sh's) says make rendered them as they are (scripts/stale_renders.py); others are named.
# RECIPE=new runs hdgear again whatever the timestamps say.
HDGEAR_SCAD = $(HDGEAR) scad $(call sq,$(CONFIG)) --out $(call sq,$(OUT)) $(SET_ARGS) >/dev/null
scad: $(OUT)/.stamp
$(OUT)/.stamp: $(CONFIG) $(VENV)/.installed $(SOURCES) $(if $(filter new,$(RECIPE)),FORCE)
	$(HDGEAR_SCAD)
	@$(if $(FLAT_RENDERS),$(PYTHON3) scripts/stale_renders.py $(call sq,$(OUT)) $(foreach f,$(FLAT_RENDERS),$(call sq,$(f))))
	@touch $@
# A generated file deleted by hand: run hdgear again (the stamp alone would say all is fresh).
$(GENERATED) $(OUT)/parts.mk: $(OUT)/.stamp
	@[ -f $@ ] || { $(HDGEAR_SCAD) && touch $(OUT)/.stamp; }

# The parameter values each part gets (PARAMS, where the part's .json has that set: its name and
# values, scripts/param_set.py show), in a file per part rewritten only when they change, so that
# `make PARAMS=name` renders (and slices) again only the parts whose .json has the set.
# (After hdgear has made the folder: it writes only into a new, empty or its own folder.)
$(OUT)/.make-params/%: FORCE | $(OUT)/.stamp
	@mkdir -p $(call sq,$(@D)); want=$$($(PYTHON3) scripts/param_set.py show $(call sq,$(OUT)/$*.json) $(call sq,$(PARAMS))) || exit 1; \
	  printf '%s\n' "$$want" | cmp -s - $(call sq,$@) || printf '%s\n' "$$want" > $(call sq,$@)
# (Kept between runs: make would remove a file only a pattern rule names, as an intermediate.)
.PRECIOUS: $(OUT)/.make-params/%
# In the pattern rules below, $* is the part's path in $(OUT) (print/spacer, assembled/assembly).
PARAMSET = $(OUT)/.make-params/$$*
# The OpenSCAD arguments that apply the set to part $* (its .json beside it), where the .json has it.
USE_PARAMS = set -- ; if $(PYTHON3) scripts/param_set.py has $(call sq,$(OUT)/$*.json) $(call sq,$(PARAMS)); then \
	  set -- -p $(call sq,$(OUT)/$*.json) -P $(call sq,$(PARAMS)); fi
# What every render of a part needs besides its own .scad.
NEEDS    = $(DATA) $(LIB) $(FITSFILE) $(PARAMSET)

stl: $(STLS)
$(OUT)/%.stl: $(OUT)/%.scad $(NEEDS) | openscad
	@$(USE_PARAMS); scripts/render.sh $(OPENSCAD) $< $@ $(OPENSCAD_FLAGS) "$$@" --export-format binstl

# Print files: every printable part also as 3MF (OpenSCAD's own export, read by PrusaSlicer),
# and the one-page print summary (masses from the meshes; grams and hours once `make slice` ran).
3MFS     := $(PRINTS:%=$(PD)/%.3mf)
GCODES   := $(PRINTS:%=$(OUT)/gcode/%.gcode)
3mf: $(3MFS)
$(OUT)/%.3mf: $(OUT)/%.scad $(NEEDS) | openscad
	@$(USE_PARAMS); scripts/render.sh $(OPENSCAD) $< $@ $(OPENSCAD_FLAGS) "$$@"
summary: $(OUT)/print_summary.md
$(OUT)/print_summary.md: $(STLS) $(wildcard $(GCODES) $(OUT)/plates/plates.json $(OUT)/gcode/plate_*.gcode) $(VENV)/.installed
	$(PY) -m generator.outputs.print_summary $(call sq,$(CONFIG)) $(call sq,$(OUT)) $(SET_ARGS) >/dev/null

# Slice every printable part with PrusaSlicer's command line and the profiles in profiles/
# (the flexspline with flexspline.ini on top of rigid.ini); a slicer warning fails the part.
slice: $(GCODES)
	@rm -f $(OUT)/print_summary.md
	@$(MAKE) --no-print-directory summary CONFIG=$(call sq,$(CONFIG)) OUT=$(call sq,$(OUT)) SET=$(call sq,$(SET))
	@cat $(OUT)/print_summary.md
$(OUT)/gcode/%.gcode: $(PD)/%.stl profiles/rigid.ini profiles/flexspline.ini | test-tools
	@scripts/slice.sh $< $@ profiles/rigid.ini $(if $(filter flexspline,$*),profiles/flexspline.ini)

# One self-contained .scad per part for online customizers (MakerWorld, Thingiverse): the part's own
# file with every file it reaches inlined, no include/use (generator/outputs/bundle.py). A bundle reads
# the part's file and those it uses, so it follows every generated file (and a part edited by hand).
BUNDLES  := $(PARTS:%=$(OUT)/bundle/%.scad)
bundle: $(BUNDLES)
	@echo "hdgear: one self-contained .scad per part, each renders alone (for online customizers): $(OUT)/bundle/"
$(OUT)/bundle/%.scad: $(GENERATED) $(VENV)/.installed
	@$(HDGEAR) bundle $(call sq,$(OUT)) --part $(call sq,$*) >/dev/null

# Every printable part on as few plates of printing.build_x x build_y as fit, each a PrusaSlicer project
# (plates/plate_N.3mf: rigid.ini, the material, flexspline.ini as the flexspline's own object settings;
# generator/outputs/plates.py), and the print summary with them. `make plates-gcode` slices each plate
# with PrusaSlicer's command line (its settings are the project's) and adds grams and hours.
plates: $(OUT)/plates/plates.json
	@rm -f $(OUT)/print_summary.md
	@$(MAKE) --no-print-directory summary CONFIG=$(call sq,$(CONFIG)) OUT=$(call sq,$(OUT)) SET=$(call sq,$(SET))
	@echo "hdgear: $$(ls $(OUT)/plates/plate_*.3mf | wc -l) plates, each a PrusaSlicer project: $(OUT)/plates/; summary: $(OUT)/print_summary.md"
$(OUT)/plates/plates.json: $(STLS) profiles/rigid.ini profiles/flexspline.ini $(VENV)/.installed
	$(HDGEAR) plates $(call sq,$(CONFIG)) --out $(call sq,$(OUT)) $(SET_ARGS) >/dev/null
	@touch $@
plates-gcode: plates | test-tools
	@for p in $(OUT)/plates/plate_*.3mf; do g=$(OUT)/gcode/$$(basename "$$p" .3mf).gcode; \
	  [ "$$g" -nt "$$p" ] || scripts/slice.sh "$$p" "$$g" || exit 1; done
	@rm -f $(OUT)/print_summary.md
	@$(MAKE) --no-print-directory summary CONFIG=$(call sq,$(CONFIG)) OUT=$(call sq,$(OUT)) SET=$(call sq,$(SET))
	@sed -n '/^## Plates/,/^## Parts/p' $(OUT)/print_summary.md

png: $(PNGS)
$(OUT)/%.png: $(OUT)/%.scad $(NEEDS) | openscad
	@WANT_XVFB=1 scripts/ensure_openscad.sh >/dev/null
	@$(USE_PARAMS); scripts/render.sh "xvfb-run -a $(OPENSCAD)" $< $@ "$$@" --imgsize=1200,900 --viewall --autocenter --colorscheme=Tomorrow

# The assembly turning a full revolution (an animated GIF) and an exploded view of the parts; for
# the demo also the README's and docs/printing.md's copies in docs/img/ (demo-assembly.gif,
# demo-exploded.png), which the gif target used to leave as they were.
GIF_DOCS ?= $(if $(filter examples/demo.toml,$(CONFIG)),docs/img,)
gif: $(AD)/assembly.gif $(AD)/exploded.png
ifneq ($(GIF_DOCS),)
gif: $(GIF_DOCS)/demo-assembly.gif $(GIF_DOCS)/demo-exploded.png
$(GIF_DOCS)/demo-assembly.gif: $(AD)/assembly.gif
	cp $(call sq,$<) $(call sq,$@)
$(GIF_DOCS)/demo-exploded.png: $(AD)/exploded.png
	cp $(call sq,$<) $(call sq,$@)
endif
$(AD)/assembly.gif: $(AD)/assembly.scad $(DATA) $(LIB) | openscad
	@WANT_XVFB=1 scripts/ensure_openscad.sh >/dev/null
	@PY=$(PY) scripts/make_gif.sh $< $@
$(AD)/exploded.png: $(AD)/assembly.scad $(DATA) $(LIB) | openscad
	@WANT_XVFB=1 scripts/ensure_openscad.sh >/dev/null
	$(PY) -m generator.outputs.pictures exploded $< $@

# 2D profiles for laser or wire-EDM cutting and for checking in other CAD.
dxf: $(DXFS)
$(OUT)/%.dxf: $(OUT)/%.scad $(NEEDS) | openscad
	@$(USE_PARAMS); scripts/render.sh $(OPENSCAD) $< $@ "$$@" -D profile_2d=true
$(OUT)/%.svg: $(OUT)/%.scad $(NEEDS) | openscad
	@$(USE_PARAMS); scripts/render.sh $(OPENSCAD) $< $@ "$$@" -D profile_2d=true

# The assembly guide's pictures (docs/printing.md): one per step, the drive motor down, rendered
# from assembly.scad's `step` (generator/outputs/guide.py); the demo's into docs/img/, another set's into
# $(OUT)/guide/. GUIDE_STEPS=3,10 renders only those, GUIDE_SIZE=WxH another size.
GUIDE_DIR   ?= $(if $(filter examples/demo.toml,$(CONFIG)),docs/img,$(OUT)/guide)
GUIDE_STEPS ?=
GUIDE_SIZE  ?= 640x480
guide: $(AD)/assembly.scad $(DATA) $(LIB) | openscad
	@WANT_XVFB=1 scripts/ensure_openscad.sh >/dev/null
	$(PY) -m generator.outputs.guide $(call sq,$<) $(call sq,$(GUIDE_DIR)) --size $(call sq,$(GUIDE_SIZE)) $(if $(GUIDE_STEPS),--steps $(call sq,$(GUIDE_STEPS)))

# The README's demo table of what the drive carries (hdgear rate's rows, from the model).
readme: $(VENV)/.installed
	$(PY) scripts/readme_tables.py

# The SCAD library's reference (openscad-docsgen, pictures under xvfb-run) in build/docs/scad/,
# the assembly guide's pictures and the README's demo table.
docs: guide readme
docs: $(VENV)/.installed
	@WANT_XVFB=1 scripts/ensure_openscad.sh >/dev/null
	PATH="$(CURDIR)/$(VENV)/bin:$$PATH" scripts/make_docs.sh

# The first lines say which installed packages differ from the pins (CI, CI=true: none may) and
# which OpenSCAD and PrusaSlicer the tests run with. JOBS: pytest-xdist workers (a test file's
# tests run on one worker: they share its fixtures); JOBS=1 runs them in this process.
JOBS     ?= 2
PYTEST_JOBS = $(if $(filter-out 1,$(JOBS)),-n $(JOBS) --dist loadfile)
test: $(VENV)/.installed | test-tools
	@$(PY) scripts/pins.py check $(if $(filter true,$(CI)),--strict)
	@$(PY) scripts/pins.py tools
	$(PY) -m pytest $(PYTEST_JOBS) -m "not ranges and not plates and not step"

# Every numeric field's range ends and near-limits, each built in OpenSCAD or refused in one line
# (tests/test_range_ends.py; make test runs three of them), and every placed part's safe-to-edit
# Customizer number at two values, refused by an assert or checked on the assembled meshes
# (tests/test_safe_edits.py; make test runs two of them and the check's self-test); then the cases
# of other files that make test leaves to this target (marker ranges: the same check on another
# profile pair or example, RANGES_ELSEWHERE).
RANGES_ELSEWHERE := tests/test_profiles_cli.py tests/test_flank_gap_exact.py tests/test_design.py tests/test_hostile.py
test-ranges: $(VENV)/.installed | test-tools
	$(PY) -m pytest $(PYTEST_JOBS) tests/test_range_ends.py tests/test_safe_edits.py
	$(PY) -m pytest $(PYTEST_JOBS) -m ranges $(RANGES_ELSEWHERE)

# Every plate of the demo sliced by PrusaSlicer, its objects and settings read back from the G-code
# (tests/test_plates.py, marker plates; minutes, the flexspline alone takes one or two), and every
# kit part sliced alone (tests/test_kit.py).
test-plates: $(VENV)/.installed | test-tools
	$(PY) -m pytest -m plates tests/test_plates.py tests/test_kit.py

# The fast layer: every test but those marked slow (render: OpenSCAD, slice: PrusaSlicer, mesh:
# manifold3d, or seconds of computation; tests/tool_guard.py), under a minute; needs neither tool.
test-fast: $(VENV)/.installed
	$(PY) -m pytest $(PYTEST_JOBS) -m "not slow"

# STEP files of the gears from a CAD kernel (generator/outputs/step.py): build123d on OpenCASCADE,
# and gmsh as the tests' second reader, pinned in requirements-step.txt and installed into the venv
# on first use only (plain `make` stays light). `make step` writes $(OUT)/step/; `make test-step`
# reads them back (pytest -m step, not part of `make test`).
STEP_REQ := requirements-step.txt
step-kernel: $(VENV)/.installed-step
$(VENV)/.installed-step: $(STEP_REQ) constraints.txt | $(VENV)/.installed
	@echo "hdgear: installing the CAD kernel (build123d, OpenCASCADE, gmsh: $(STEP_REQ)) into $(VENV)/, about a minute and 1.2 GB ..."
	@$(VENV)/bin/pip install -c constraints.txt -r $(STEP_REQ) >>$(VENV)/pip.log 2>&1 || \
	  { tail -n 15 $(VENV)/pip.log >&2; echo "hdgear: error: pip install of $(STEP_REQ) failed; the whole log is $(VENV)/pip.log" >&2; exit 1; }
	@touch $@
step: $(OUT)/step/assembly.step
	@echo "hdgear: STEP files (flexspline, circular spline, assembly, wave generator, output hub): $(OUT)/step/"
$(OUT)/step/assembly.step: $(OUT)/.stamp $(VENV)/.installed-step
	$(HDGEAR) step $(call sq,$(CONFIG)) --out $(call sq,$(OUT)) $(SET_ARGS) >/dev/null
	@touch $@
test-step: $(VENV)/.installed-step | test-tools
	$(PY) -m pytest $(PYTEST_JOBS) -m step

# Re-resolve the newest releases inside pyproject.toml's ranges in a scratch venv, run the whole
# test suite on them, and only if it passes write them to constraints.txt (then reinstall .venv).
UPVENV := .venv-upgrade
upgrade: | test-tools
	@rm -rf $(UPVENV)
	@echo "hdgear: resolving the newest releases into $(UPVENV)/, about a minute ..."
	@$(PYTHON3) -m venv $(UPVENV)
	@$(UPVENV)/bin/pip install --upgrade pip >$(UPVENV)/pip.log 2>&1 && \
	  $(UPVENV)/bin/pip install --upgrade --upgrade-strategy eager -e '.[test,docs]' >>$(UPVENV)/pip.log 2>&1 || \
	  { tail -n 15 $(UPVENV)/pip.log >&2; echo "hdgear: error: pip install failed; see $(UPVENV)/pip.log" >&2; exit 1; }
	@$(UPVENV)/bin/python scripts/pins.py check --upgrade
	@$(UPVENV)/bin/python scripts/pins.py freeze >$(UPVENV)/constraints.txt
	@$(UPVENV)/bin/python -m pytest -p no:cacheprovider || { echo "hdgear: error: the tests fail on the newest releases; constraints.txt is unchanged (the scratch venv is $(UPVENV)/)" >&2; exit 1; }
	@mv $(UPVENV)/constraints.txt constraints.txt
	@rm -rf $(UPVENV)
	@echo "hdgear: constraints.txt now pins the newest releases (the tests passed); git diff constraints.txt shows what moved"
	@$(MAKE) --no-print-directory venv

bench: $(VENV)/.installed | openscad
	$(PY) benchmarks/bench_geometry.py
	$(PY) benchmarks/bench_meshing.py
	$(PY) benchmarks/bench_design.py
	$(PY) benchmarks/bench_startup.py
	$(PY) benchmarks/bench_profiles.py
	$(PY) benchmarks/bench_rate.py
	$(PY) benchmarks/bench_render.py --config $(CONFIG)

# Keeps .hypothesis/: the examples Hypothesis found are worth trying again.
clean:
	rm -rf out build .pytest_cache
