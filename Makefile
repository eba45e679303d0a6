# unifsi — top-level build.  `make help` lists the targets.
#
# Every target that compiles or runs something depends on `deps`, which
# installs missing Debian packages (and does nothing when all are present).

CXX      ?= g++
CXXFLAGS ?= -O2 -g0
# Eigen's headers: Debian's place, or /usr/local, or Homebrew's (macOS); and
# Homebrew's include and library folders when `brew` exists.
BREW      := $(shell brew --prefix 2>/dev/null)
EIGEN_INC := $(firstword $(wildcard /usr/include/eigen3 /usr/local/include/eigen3 $(BREW)/include/eigen3) /usr/include/eigen3)
# `override`: a CXXFLAGS given on the command line (make CXXFLAGS=-O3, make asan, make fuzz) keeps these.
override CXXFLAGS += -std=c++17 -Wall -Wextra -MMD -MP -isystem $(EIGEN_INC) $(if $(BREW),-isystem $(BREW)/include) -Isolver -Ianalytic
# The coupled strategy's sparse direct solve: UMFPACK and CHOLMOD's symbolic
# analysis (SuiteSparse), on OpenBLAS; MUMPS only with MUMPS=1 (Debian's
# sequential MUMPS depends on its MPI build: OpenMPI and ScaLAPACK).
MUMPS    ?=
LDLIBS   := $(if $(BREW),-L$(BREW)/lib) $(if $(MUMPS),-ldmumps_seq -lsmumps_seq -lmumps_common_seq -lmpiseq_seq -lpord_seq) -lumfpack -lcholmod -lamd -lsuitesparseconfig -lgsl -lgslcblas -lm
override CXXFLAGS += $(if $(MUMPS),-DUNIFSI_MUMPS)

# GNU make 3.81 (macOS's) reads this file but ignores the -j below.
ifeq ($(MAKE_VERSION),3.81)
$(info make 3.81 (macOS's own): the build runs one file at a time; for a parallel build: brew install make, then use gmake)
endif
# Builds use every core unless a -j is given (GNU make 4.3 and later honour this).
ifeq (,$(filter -j%,$(MAKEFLAGS)))
MAKEFLAGS += -j$(shell nproc 2>/dev/null || sysctl -n hw.ncpu 2>/dev/null || echo 2)
endif

BUILD    := build
PACKAGES := g++ make libeigen3-dev libgsl-dev nlohmann-json3-dev gnuplot-nox libsuitesparse-dev libopenblas0-pthread $(if $(MUMPS),libmumps-seq-dev)
FUZZ_PACKAGES := clang libfuzzer-14-dev
PARAVIEW_PACKAGES := paraview python3-paraview xvfb xauth
PANDOC_PACKAGES := pandoc
SLURM_PACKAGES := slurm-wlm munge
SSH_PACKAGES := parallel openssh-server
# The tests read the VTK files back with VTK's own reader (its Python module:
# 75 packages, against several hundred for libvtk9-dev and its -dev tree), and
# run a study's job list with GNU parallel.
TEST_PACKAGES := catch2 python3-vtk9 parallel

# solver/ is one folder per concern (solver/README.md); app/main.cpp is the program's.
LIB_SRC  := $(wildcard solver/*/*.cpp) $(wildcard analytic/*.cpp)
LIB_SRC  := $(filter-out solver/app/main.cpp,$(LIB_SRC))
LIB_OBJ  := $(LIB_SRC:%.cpp=$(BUILD)/obj/%.o) $(BUILD)/obj/version.o
TEST_SRC := $(wildcard tests/*.cpp)
TEST_OBJ := $(TEST_SRC:%.cpp=$(BUILD)/obj/%.o)
# studies/study.cpp: the studies' shared library (study.hpp), compiled once;
# every other studies/*.cpp is a driver of its own.
STUDY_SRC:= $(filter-out studies/study.cpp,$(wildcard studies/*.cpp))
STUDY_BIN:= $(STUDY_SRC:studies/%.cpp=$(BUILD)/%)
STUDY_LIB:= $(BUILD)/obj/studies/study.o
# The classroom exercises: studies/exercises/NN-name/exercise.cpp -> build/exercises/NN-name.
EXERCISE_SRC   := $(wildcard studies/exercises/*/exercise.cpp)
EXERCISE_NAMES := $(patsubst studies/exercises/%/exercise.cpp,%,$(EXERCISE_SRC))
EXERCISE_BIN   := $(EXERCISE_NAMES:%=$(BUILD)/exercises/%)

.PHONY: all exercises answers worksheets deps check-deps deps-pandoc deps-fuzz asan fuzz faults test help clean clean-reports study-beam study-dissipation study-cylinder study-layered study-fsi study-waves study-stability study-tradeoff bench bench-factor bench-output largest-runs reports-status render-paraview deps-paraview deps-slurm test-slurm deps-ssh test-sshlogin FORCE
# Keep the object files of the study programs (make would delete them as intermediates).
.SECONDARY:

all: deps $(BUILD)/unifsi $(STUDY_BIN) $(EXERCISE_BIN)

help:
	@echo "make              build build/unifsi and the study drivers"
	@echo "make test         build and run the Catch2 tests"
	@echo "make study-beam   run the paper's three beams (Table 2) into reports/beam/"
	@echo "make study-dissipation  the paper's Figures 4-7 (numerical dissipation) into reports/dissipation/"
	@echo "make study-cylinder  the Lame cylinder (Eq. 17) on a curvilinear grid into reports/cylinder/"
	@echo "make study-layered   several materials on one grid (layered bar, compound cylinder, layered cantilever) into reports/layered/"
	@echo "make study-fsi       fluid and solid on one grid: a plane pulse through an interface, the Lame cylinder with its gas, into reports/fsi/"
	@echo "make study-waves     pressure waves in compliant conduits: the planar channel, water hammer in an elastic pipe, the added-mass test, into reports/waves/"
	@echo "make study-stability  step-map spectra and time runs (the stability map) into reports/stability/"
	@echo "make study-tradeoff  wall time against error per formulation, scheme, dt and mesh (Pareto) into reports/tradeoff/"
	@echo "  (any study) ENGINE=parallel JOBS=N: a study's runs as a job list run by GNU parallel, then collected"
	@echo "make bench        time a step per formulation, strategy and mesh into reports/bench/"
	@echo "make bench-factor the sparse direct libraries (UMFPACK, MUMPS, Eigen) on the coupled matrices into reports/bench/factor.md"
	@echo "make bench-output the cost of the VTK frames (output.fields_every) into reports/output/output_cost.md"
	@echo "make render-paraview  ParaView (offscreen, installed if missing) renders a run's frames: reports/beam/paraview_beam20x5.png"
	@echo "make exercise-NN  run classroom exercise NN (studies/exercises/NN-*/worksheet.md) into reports/exercises/"
	@echo "                  SET='key=value ...' a variant, SCENE=my.json your own scene, ANSWERS=1 the answer key"
	@echo "make exercises    all the exercises;  make answers  all of them with their answer keys"
	@echo "make worksheets   the worksheets as printable HTML with their figures (installs pandoc)"
	@echo "make test-sshlogin the job lists by GNU parallel --sshlogin over ssh to this machine (as root; installs openssh-server)"
	@echo "make test-slurm   the job lists as a Slurm job array on a single-node Slurm started here (as root; installs slurm-wlm)"
	@echo "make asan         build everything with AddressSanitizer and UBSan into build-asan/ and run the tests"
	@echo "make fuzz         fuzz the scene reader with libFuzzer (FUZZ_SECONDS=600) from tests/fuzz/seeds and regressions; corpus in build-fuzz/corpus"
	@echo "make faults       kill -9 runs and a study at random moments (FAULT_TRIALS=20 each) and check the results"
	@echo "make deps         install missing Debian packages ($(PACKAGES); make test also $(TEST_PACKAGES))"
	@echo "make largest-runs    the largest static and transient run of every study (a transient one for 5 steps; CI)"
	@echo "make reports-status  whether each committed report is current (regenerates the beam report and the exercises; CHECK=1 fails on a difference)"
	@echo "  (any study) QUICK=1: its quick form, into build/quick/NAME"
	@echo "make clean        remove build/;  make clean-reports  remove generated reports"

# Install only what dpkg says is missing; `apt-get update` once, first, because
# the package lists of a new machine are empty.
# The goals that run the tests need TEST_PACKAGES too: one list, so one
# `apt-get update`.
DEPS_PACKAGES := $(PACKAGES) $(if $(filter test asan,$(MAKECMDGOALS)),$(TEST_PACKAGES)) $(if $(filter parallel,$(ENGINE)),parallel)
deps deps-fuzz deps-paraview deps-pandoc deps-slurm deps-ssh:
	@pkgs="$(if $(filter deps-fuzz,$@),$(FUZZ_PACKAGES),$(if $(filter deps-paraview,$@),$(PARAVIEW_PACKAGES),$(if $(filter deps-pandoc,$@),$(PANDOC_PACKAGES),$(if $(filter deps-slurm,$@),$(SLURM_PACKAGES),$(if $(filter deps-ssh,$@),$(SSH_PACKAGES),$(DEPS_PACKAGES))))))"; \
	if command -v dpkg-query >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then \
	  missing=""; for p in $$pkgs; do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	  done; \
	  if [ -n "$$missing" ]; then \
	    if [ "$$(id -u)" = 0 ]; then sudo=""; elif command -v sudo >/dev/null 2>&1; then sudo="sudo"; \
	    else echo "deps: missing:$$missing -- install them as root: apt-get install$$missing"; exit 1; fi; \
	    echo "deps: installing$$missing"; \
	    $$sudo apt-get update && $$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y $$missing; \
	  fi; \
	elif [ "$@" = deps ]; then \
	  $(MAKE) --no-print-directory check-deps; \
	else \
	  echo "deps: $@ installs Debian packages ($$pkgs); without apt-get, install their equivalents by hand"; exit 1; \
	fi

# Without dpkg and apt-get (macOS, other Linux): check what the build needs
# and say what to install, instead of failing later with a cryptic error.
check-deps:
	@bad=""; \
	command -v $(CXX) >/dev/null 2>&1 || bad="$$bad\n  a C++17 compiler ($(CXX)): Xcode's command line tools (xcode-select --install), or g++/clang++"; \
	for h in "Eigen/Core:Eigen (apt install libeigen3-dev; brew install eigen; dnf install eigen3-devel)" \
	         "gsl/gsl_errno.h:GSL (apt install libgsl-dev; brew install gsl; dnf install gsl-devel)" \
	         "nlohmann/json.hpp:nlohmann-json (apt install nlohmann-json3-dev; brew install nlohmann-json; dnf install json-devel)" \
	         "suitesparse/umfpack.h:SuiteSparse (apt install libsuitesparse-dev; brew install suite-sparse; dnf install suitesparse-devel)"; do \
	  header=$${h%%:*}; what=$${h#*:}; \
	  printf '#include <%s>\n' "$$header" | $(CXX) $(filter-out -MMD -MP,$(CXXFLAGS)) -x c++ -fsyntax-only - >/dev/null 2>&1 || bad="$$bad\n  $$what"; \
	done; \
	if [ -n "$(filter test asan,$(MAKECMDGOALS))" ] && [ -z "$(CATCH2_AMALGAMATED)" ]; then \
	  printf '#if !__has_include(<catch2/catch.hpp>) && !__has_include(<catch2/catch_all.hpp>)\n#error no Catch2\n#endif\n' | \
	    $(CXX) $(filter-out -MMD -MP,$(CXXFLAGS)) -x c++ -fsyntax-only - >/dev/null 2>&1 || \
	    bad="$$bad\n  Catch2, version 2 or 3, for the tests (apt install catch2; brew install catch2; dnf install catch2-devel)"; \
	fi; \
	command -v gnuplot >/dev/null 2>&1 || bad="$$bad\n  gnuplot, for the figures (apt install gnuplot-nox; brew install gnuplot; dnf install gnuplot)"; \
	if [ -n "$$bad" ]; then printf "deps: this system has no apt-get; missing:$$bad\n"; exit 1; fi

# The program version (git describe; "-modified" when the code differs from
# the commit -- regenerated reports do not count) and the hash of the library sources
# that compute a run (studies/source_hash.sh: solver/ but plot/, which only draws
# finished runs, and analytic/: the studies' cache key) live in one
# generated file, rewritten only when they change, so that a new commit does
# not rebuild everything.
# The flags that can change a run's rounding (optimisation, floating-point
# and target options; band_lu.o's own are fixed below): with the compiler,
# part of the studies' cache key, so that results made by another build are
# not mixed in.
BAND_LU_FLAGS  := -O3 -ffp-contract=off
ROUNDING_FLAGS = $(filter -O% -f% -m%,$(CXXFLAGS)) (band LU: $(BAND_LU_FLAGS))
$(BUILD)/version.cpp: FORCE
	@mkdir -p $(BUILD)
	@v=$$(git describe --always 2>/dev/null || echo unknown); \
	git diff --quiet HEAD -- solver analytic studies tests Makefile 2>/dev/null || v="$$v-modified"; \
	h=$$(sh studies/source_hash.sh) || exit 1; \
	c=$$($(CXX) --version 2>/dev/null | head -n 1 | tr -d '"\\'); \
	line="const char* unifsiVersion() { return \"$$v\"; } const char* unifsiSourceHash() { return \"$$h\"; } const char* unifsiBuild() { return \"$$c; $(ROUNDING_FLAGS)\"; }"; \
	[ -f $@ ] && [ "$$(cat $@)" = "$$line" ] || echo "$$line" > $@

$(BUILD)/obj/version.o: $(BUILD)/version.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS) -c $< -o $@

$(BUILD)/obj/%.o: %.cpp | deps
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS) -c $< -o $@

# The band LU's sweeps are plain loops of unknown length: -O3 vectorises them
# (-O2's cost model does not), which halves the coupled step on small meshes;
# no fused multiply-adds, so that its AVX versions round as the plain one.
$(BUILD)/obj/solver/linalg/band_lu.o: CXXFLAGS += $(BAND_LU_FLAGS)

$(BUILD)/libunifsi.a: $(LIB_OBJ)
	ar rcs $@ $^

$(BUILD)/unifsi: $(BUILD)/obj/solver/app/main.o $(BUILD)/libunifsi.a
	$(CXX) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

# Catch2: version 2 (Debian 12) or 3 (tests/catch.hpp takes whichever is
# installed; version 3's library is linked, without its main); or version 3's
# amalgamated sources from a folder (make test CATCH2_AMALGAMATED=DIR, DIR
# holding catch_amalgamated.hpp and .cpp), compiled with the tests.
CATCH2_AMALGAMATED ?=
CATCH3_HEADER := $(wildcard /usr/include/catch2/catch_all.hpp /usr/local/include/catch2/catch_all.hpp $(BREW)/include/catch2/catch_all.hpp)
TEST_LDLIBS   := $(if $(CATCH2_AMALGAMATED),,$(if $(CATCH3_HEADER),-lCatch2))
TEST_EXTRA    := $(if $(CATCH2_AMALGAMATED),$(BUILD)/obj/catch_amalgamated.o)
$(TEST_OBJ) $(TEST_EXTRA): CXXFLAGS += $(if $(CATCH2_AMALGAMATED),-DUNIFSI_CATCH_AMALGAMATED -DCATCH_AMALGAMATED_CUSTOM_MAIN -I$(CATCH2_AMALGAMATED))
$(BUILD)/obj/catch_amalgamated.o: $(CATCH2_AMALGAMATED)/catch_amalgamated.cpp | deps
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS) -c $< -o $@

$(BUILD)/tests: $(TEST_OBJ) $(TEST_EXTRA) $(STUDY_LIB) $(BUILD)/libunifsi.a
	$(CXX) $(CXXFLAGS) $^ -o $@ $(LDLIBS) $(TEST_LDLIBS)

# A study whose cases are files of their own: studies/fsi/*.cpp, linked into build/study_fsi.
$(BUILD)/study_fsi: $(BUILD)/obj/studies/study_fsi.o $(patsubst %.cpp,$(BUILD)/obj/%.o,$(wildcard studies/fsi/*.cpp)) $(STUDY_LIB) $(BUILD)/libunifsi.a
	$(CXX) $(CXXFLAGS) $^ -o $@ $(LDLIBS)
$(BUILD)/%: $(BUILD)/obj/studies/%.o $(STUDY_LIB) $(BUILD)/libunifsi.a
	$(CXX) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

$(BUILD)/obj/studies/exercises/%: CXXFLAGS += -Istudies -Istudies/exercises
$(BUILD)/exercises/%: $(BUILD)/obj/studies/exercises/%/exercise.o $(STUDY_LIB) $(BUILD)/libunifsi.a
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS) $^ -o $@ $(LDLIBS)

# make exercise-NN [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1]: one
# exercise into reports/exercises/NN-name/ (answers.md with ANSWERS=1);
# make exercises: all of them; make answers: all of them with their keys.
EXERCISE_FLAGS = $(foreach s,$(SET),--set '$(s)') $(if $(SCENE),--scene '$(SCENE)') $(if $(ANSWERS),--answers)
exercise-%: all
	@d=$$(cd studies/exercises && ls -d $*-* 2>/dev/null | head -n1); \
	if [ -z "$$d" ]; then echo "make: no exercise $* (the exercises: $(EXERCISE_NAMES))"; exit 2; fi; \
	echo "$(BUILD)/exercises/$$d --out reports/exercises/$$d $(EXERCISE_FLAGS)"; \
	$(BUILD)/exercises/$$d --out reports/exercises/$$d $(EXERCISE_FLAGS)

exercises: all
	@for d in $(EXERCISE_NAMES); do $(BUILD)/exercises/$$d --out reports/exercises/$$d $(EXERCISE_FLAGS) || exit 1; done

answers: all
	@for d in $(EXERCISE_NAMES); do $(BUILD)/exercises/$$d --out reports/exercises/$$d --answers || exit 1; done

# The worksheets as printable HTML pages (pandoc, installed by this target
# only), each with the figures of its reference run when they exist:
# reports/exercises/NN-name/worksheet.html.
worksheets: deps-pandoc
	@for d in $(EXERCISE_NAMES); do \
	  out=reports/exercises/$$d; mkdir -p $$out; \
	  title=$$(head -n1 studies/exercises/$$d/worksheet.md | sed 's/^# //'); \
	  { cat studies/exercises/$$d/worksheet.md; \
	    if ls $$out/fig_*.png >/dev/null 2>&1; then \
	      printf '\n## Figures of the reference run\n\n'; \
	      for f in $$out/fig_*.png; do printf '![%s](%s)\n\n' "$$(basename $$f .png)" "$$(basename $$f)"; done; \
	    fi; } | pandoc --standalone --self-contained --resource-path=$$out:studies/exercises/$$d \
	      --metadata pagetitle="$$title" -t html5 -o $$out/worksheet.html.tmp && mv $$out/worksheet.html.tmp $$out/worksheet.html \
	    && echo "worksheets: $$out/worksheet.html" || exit 1; \
	done

# The test binary prints "N passed, N failed" as its last line.
test: deps $(BUILD)/tests $(BUILD)/unifsi $(STUDY_BIN) $(EXERCISE_BIN)
	cd $(BUILD) && ./tests

# The Slurm path of the job lists (studies/slurm_jobs.sh) on a single-node
# Slurm started on this machine (as root; installs slurm-wlm and munge).
test-slurm: deps deps-slurm $(BUILD)/unifsi $(BUILD)/study_cylinder $(BUILD)/exercises/05-stability
	sh tests/slurm.sh $(BUILD)

# The same list spread by GNU parallel's --sshlogin, over ssh to this machine
# (an sshd on 127.0.0.1:2222 with its own keys; as root; installs openssh-server).
test-sshlogin: deps deps-ssh $(BUILD)/unifsi $(BUILD)/study_cylinder
	sh tests/sshlogin.sh $(BUILD)

# A study runs its runs itself (ENGINE=self, the default), or as a job list
# run by GNU parallel, JOBS at a time, then builds its report from the cache:
#   make study-stability ENGINE=parallel JOBS=8
# (parallel's --sshlogin spreads the same list over machines; studies/README.md).
ENGINE ?= self
JOBS   ?= 2
ifeq ($(filter self parallel,$(ENGINE)),)
$(error ENGINE=$(ENGINE): use self or parallel)
endif
# $(call study,NAME,ARGS)
# QUICK=1: the driver's quick form (coarse meshes, short runs), into
# build/quick/NAME instead of reports/ (CI runs every study so).
QUICK ?=
quick = $(if $(QUICK),--quick --out $(BUILD)/quick/$(1))
study = $(if $(filter parallel,$(ENGINE)),$(BUILD)/$(1) $(2) $(call quick,$(1:study_%=%)) --emit-jobs $(BUILD)/jobs/$(1).txt && \
	  parallel --jobs $(JOBS) < $(BUILD)/jobs/$(1).txt; $(BUILD)/$(1) $(2) $(call quick,$(1:study_%=%)) --collect,$(BUILD)/$(1) $(2) $(call quick,$(1:study_%=%)))

study-beam: all
	$(call study,study_beam)

study-dissipation: all
	$(call study,study_dissipation)

study-cylinder: all
	$(call study,study_cylinder)

study-layered: all
	$(call study,study_layered,--jobs 2)

study-fsi: all
	$(call study,study_fsi,--jobs 2)

study-waves: all
	$(call study,study_waves,--jobs 2)

# Two runs at a time (its time runs' wall times are not part of its results).
study-stability: all
	$(call study,study_stability,--jobs 2)

# Two runs at a time: the machine has 2 cores (the report says so beside the wall times).
study-tradeoff: all
	$(call study,study_tradeoff,--jobs 2)

bench: all
	$(BUILD)/bench $(call quick,bench)

# ParaView itself on a run's VTK frames, without a display (Xvfb): the 20x5
# beam of study-beam's pictures at its first maximum (reports/beam/paraview_beam20x5.png).
# Installs ParaView (about 260 packages) the first time.
render-paraview: deps-paraview
	@test -f reports/beam/runs/picture-20x5-displacement/fields.pvd || $(MAKE) study-beam
	xvfb-run -a pvbatch studies/render_paraview.py reports/beam/runs/picture-20x5-displacement sxx reports/beam/paraview_beam20x5.png 2 0.1495

# The sparse direct libraries on the coupled matrices (reports/bench/factor.md),
# MUMPS among them: built apart, in build-mumps/, with MUMPS=1.
# QUICK=1: 40x10 to 160x40 with the default build (no MUMPS rows).
# VARIANTS=1: MUMPS in single precision and block low-rank against double
# (reports/bench/mumps_variants.md).
bench-factor: $(if $(QUICK),all,deps)
	$(if $(QUICK),$(BUILD)/bench_factor $(call quick,bench),$(MAKE) BUILD=build-mumps MUMPS=1 build-mumps/bench_factor && build-mumps/bench_factor $(if $(VARIANTS),--mumps-variants))

# Whether each committed report is current: the beam report and the exercises'
# tables regenerated and compared number by number with the committed ones (wall
# times aside), the long studies by their STAMP (studies/reports_status.cpp).
# CHECK=1: fail when the regenerated ones differ (CI).
reports-status: all
	$(MAKE) --no-print-directory study-beam
	$(MAKE) --no-print-directory answers
	$(BUILD)/reports_status $(if $(CHECK),--check)

# The largest static and the largest transient run of every study, as the
# study would run them (a transient one for its first 5 steps): the large
# meshes' solve path on every CI run (studies/largest_runs.cpp).
largest-runs: all
	$(BUILD)/largest_runs --work $(BUILD)/largest

# The cost of the VTK frames (reports/output/output_cost.md).
bench-output: all
	$(BUILD)/bench_output $(if $(QUICK),--out $(BUILD)/quick/output)

# AddressSanitizer and UndefinedBehaviorSanitizer over the whole test suite,
# in a build of its own; any report stops the run (exit status non-zero).
ASAN_CXXFLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
asan: deps
	$(MAKE) BUILD=build-asan CXXFLAGS="$(ASAN_CXXFLAGS)" build-asan/tests build-asan/unifsi $(STUDY_BIN:$(BUILD)/%=build-asan/%) $(EXERCISE_BIN:$(BUILD)/%=build-asan/%)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 ./tests

# libFuzzer on the scene reader (tests/fuzz/fuzz_scene.cpp) for FUZZ_SECONDS,
# from the named seeds and regressions (tests/fuzz/README.md) and the shipped
# scenes; the corpus it grows stays in build-fuzz/corpus (not kept), a
# finding in build-fuzz/crash-*.  `make test` replays the seeds and regressions.
FUZZ_SECONDS ?= 600
FUZZ_CXXFLAGS := -O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
fuzz: deps deps-fuzz
	$(MAKE) BUILD=build-fuzz CXX=clang++ CXXFLAGS="$(FUZZ_CXXFLAGS)" build-fuzz/fuzz_scene
	mkdir -p build-fuzz/corpus
	build-fuzz/fuzz_scene -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
	  -dict=tests/fuzz/scene.dict -artifact_prefix=build-fuzz/ build-fuzz/corpus tests/fuzz/seeds tests/fuzz/regressions studies/scenes

$(BUILD)/fuzz_scene: $(BUILD)/obj/tests/fuzz/fuzz_scene.o $(BUILD)/libunifsi.a
	$(CXX) $(CXXFLAGS) -fsanitize=fuzzer $^ -o $@ $(LDLIBS)

# kill -9 at random moments of runs and of a study (tests/faults.sh).
FAULT_TRIALS ?= 20
faults: all
	bash tests/faults.sh $(FAULT_TRIALS)

clean:
	rm -rf $(BUILD) build-asan build-fuzz build-mumps

clean-reports:
	rm -rf reports/beam reports/dissipation reports/cylinder reports/layered reports/fsi reports/waves reports/stability \
	  reports/tradeoff reports/bench reports/output reports/exercises reports/index.md

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
