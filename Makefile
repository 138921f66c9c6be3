# Build of slc, the VM, rendrib, the tools and their tests.
#
#   make          bin/slc, bin/rendrib, bin/sltell, bin/slshade, bin/sltest, the standard
#                 shaders, the OIIO bridge, the test tools, and lib/libri.a and
#                 lib/libri.so (the RenderMan C API of include/ri.h)
#   make demo     render the examples (ao, reflocc, classic, arealight, gi, ambenv, baked, models,
#                 ..., and api: examples/ao built by a C program through lib/libri.a)
#   make test     build (OPT, default -O2) and run every test in parallel
#                 (TEST_JOBS, default 2); last line: "N passed, M failed"
#   make asan     the same tests under AddressSanitizer + UBSan (build-asan/, -O1)
#   make ci       the tests built with -Werror (build-ci/), then `make asan`
#                 and `make fuzz-smoke`
#   make tsan     the examples that read no texture under ThreadSanitizer
#   make fuzz     libFuzzer targets (build-fuzz/fuzz/, clang); fuzz-smoke runs
#                 each for a fixed number of inputs (fuzz/README.md)
#   make golden-update [NAME=golden_ao]   re-render the golden references, or
#                 one of them, and print how much each changed (tests/golden)
#   make bench-vm, bench-bvh, bench-ao, bench-mesh, bench-tess, bench-trace, bench-cull,
#                 bench-film    benchmarks (bench/README.md)
#   make bench-peers PIXIE_HOME=dir AQSIS_HOME=dir    rendrib against Pixie and Aqsis (bench/README.md)
#   make figures  render every technique of the chapter (figures/figures.list) and one
#                 page of them with captions and times: build/figures/index.html
#   make report   speed against error, every number and plot made by the run
#                 (tools/report.sh; installs gnuplot): build/report/index.html
#   make compat CORPUS=dir   compile and render a corpus of shaders and scenes written elsewhere
#
# Libraries come from Debian (OpenEXR, OpenImageIO, OpenSubdiv); `make deps` installs them
# when they are missing (as root) or prints the apt-get line. CC and CXX
# default to gcc and g++ unless given on the command line or in the
# environment.

BUILD   ?= build
# make predefines CC=cc and CXX=g++, so `?=` would never apply: replace only
# make's own defaults.
ifeq ($(origin CC),default)
CC       = gcc
endif
ifeq ($(origin CXX),default)
CXX      = g++
endif
OPT     ?= -O2
WARN     = -Wall -Wextra -Wshadow -Wformat=2 -Wstrict-prototypes -Wmissing-prototypes \
           -Wpointer-arith -Wundef -Wno-unused-parameter
# Where rendrib finds the compiled standard shaders and the OIIO bridge.
PATHS      = -DSL_SHADER_DIR='"$(abspath $(BUILD))/shaders"' -DSL_BRIDGE_PATH='"$(abspath $(BUILD))/lib/liboiiobridge.so"' \
             -DSL_OSD_BRIDGE_PATH='"$(abspath $(BUILD))/lib/libosdbridge.so"' \
             -DSL_INCLUDE_DIR='"$(abspath stdlib/include)"'
# -fPIC: every object also goes into lib/libri.so (-fno-semantic-interposition
# keeps calls between them as direct and inlinable as without it).
CFLAGS_ALL = -std=c11 -D_GNU_SOURCE -fPIC -fno-semantic-interposition $(OPT) -g -ffp-contract=off -fno-math-errno $(WARN) $(SAN) $(PATHS) $(EXTRA_CFLAGS)
EXR_CFLAGS = $(shell pkg-config --cflags OpenEXR 2>/dev/null)
EXR_LIBS   = -lOpenEXRCore-3_1 -lpng16 -ltiff -lz
OIIO_CFLAGS = $(shell pkg-config --cflags OpenImageIO 2>/dev/null)
OIIO_LIBS   = $(shell pkg-config --libs OpenImageIO 2>/dev/null)
LDLIBS_ALL = -lm -lpthread -ldl $(SAN)

DEPS_STAMP = $(BUILD)/.deps-ok
# The compiler and flags the objects of $(BUILD) were built with: when they
# change (a flag added here, another CC), every object is built again.
FLAGS_STAMP = $(BUILD)/.flags
FLAGS_NOW   = $(CC) $(CFLAGS_ALL) $(EXR_CFLAGS)
ifneq ($(file <$(FLAGS_STAMP)),$(FLAGS_NOW))
$(shell mkdir -p $(BUILD))
$(file >$(FLAGS_STAMP),$(FLAGS_NOW))
endif

BASE_SRC   = $(wildcard base/*.c)
STDLIB_SRC = $(wildcard stdlib/*.c)
VM_SRC     = $(wildcard vm/*.c)
SLC_SRC    = $(filter-out slc/main.c,$(wildcard slc/*.c))
RENDER_SRC = $(filter-out render/main.c,$(wildcard render/*.c))
UNIT_SRC   = $(wildcard tests/unit/test_*.c)
TOOL_SRC   = $(wildcard tests/tools/*.c)
SLTEST_SRC = $(wildcard tools/sltest/*.c)

obj = $(patsubst %.c,$(BUILD)/%.o,$(1))

LIB_BASE   = $(BUILD)/libbase.a
LIB_STDLIB = $(BUILD)/libstdlib.a
LIB_VM     = $(BUILD)/libvm.a
LIB_SLC    = $(BUILD)/libslc.a
LIB_RENDER = $(BUILD)/librender.a
LIB_SLTEST = $(BUILD)/libsltest.a
BRIDGE     = $(BUILD)/lib/liboiiobridge.so
OSD_BRIDGE = $(BUILD)/lib/libosdbridge.so

BIN_DIR    = $(if $(filter build,$(BUILD)),bin,$(BUILD)/bin)
# The RenderMan C API as one static library: the renderer and the VM, for
# programs that include include/ri.h (README, "The RenderMan C API").
LIBRI      = $(if $(filter build,$(BUILD)),lib,$(BUILD)/lib)/libri.a
LIBRI_SO   = $(LIBRI:.a=.so)
LIBRI_LIBS = $(EXR_LIBS) -lm -lpthread -ldl
SLC        = $(BIN_DIR)/slc
RENDRIB    = $(BIN_DIR)/rendrib
SLTELL     = $(BIN_DIR)/sltell
UNIT_BINS  = $(patsubst tests/unit/%.c,$(BUILD)/tests/%,$(UNIT_SRC))
# Command-line tools, one C file each in tools/ (sltell, slshade): bin/NAME
CLI_TOOLS  = $(patsubst tools/%.c,$(BIN_DIR)/%,$(wildcard tools/*.c))
TOOL_BINS  = $(patsubst tests/tools/%.c,$(BUILD)/testtools/%,$(TOOL_SRC))

SHADER_SRC = $(wildcard shaders/*.sl)
# Standard shaders compile into $(BUILD)/shaders/<declared name>.slo (as a
# Surface call names them: refloctl.sl declares reflOccl_srf); a stamp per
# source file tracks them.
SHADER_SLO = $(patsubst shaders/%.sl,$(BUILD)/shaders/.%.stamp,$(SHADER_SRC))

.PHONY: all deps demo test asan ci golden-update clean bench-bvh bench-ao bench-vm bench-mesh bench-tess figures report bench-trace bench-peers bench-cull bench-film
.SECONDARY:
all: $(SLC) $(RENDRIB) $(BRIDGE) $(OSD_BRIDGE) $(SHADER_SLO) $(TOOL_BINS) $(CLI_TOOLS) $(LIBRI) $(LIBRI_SO)

deps: $(DEPS_STAMP)
$(DEPS_STAMP): tools/install-deps.sh
	@sh tools/install-deps.sh
	@mkdir -p $(@D) && touch $@

$(BUILD)/%.o: %.c $(FLAGS_STAMP) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) $(EXR_CFLAGS) -MMD -MP -c $< -o $@

# gcc turns the VM's lane copies and fills into calls of memcpy and memset,
# which cost more than the copy on a grid of 16 points (copy_v calls
# memcpy itself for long copies).
ifeq ($(filter clang%,$(notdir $(CC))),)
$(BUILD)/vm/vm.o: CFLAGS_ALL += -fno-tree-loop-distribute-patterns
endif

# clang ignores `#pragma GCC target`: the files of one instruction set say it
# on its command line (make fuzz builds with clang).
ifneq ($(filter clang%,$(notdir $(CC))),)
$(BUILD)/render/tribvh_avx2.o: CFLAGS_ALL += -mavx2
$(BUILD)/render/tribvh_avx512.o: CFLAGS_ALL += -mavx2 -mbmi2 -mavx512f -mavx512vl
$(BUILD)/render/trace_avx512.o: CFLAGS_ALL += -mavx2 -mavx512f -mavx512vl
endif

$(LIB_BASE): $(call obj,$(BASE_SRC))
$(LIB_STDLIB): $(call obj,$(STDLIB_SRC))
$(LIB_VM): $(call obj,$(VM_SRC))
$(LIB_SLC): $(call obj,$(SLC_SRC))
$(LIB_RENDER): $(call obj,$(RENDER_SRC))
$(LIB_SLTEST): $(call obj,$(SLTEST_SRC))
$(BUILD)/lib%.a:
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^
$(LIBRI): $(call obj,$(RENDER_SRC) $(VM_SRC) $(STDLIB_SRC) $(BASE_SRC))
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^
# The same objects as a shared library that exports the API alone
# (render/ri.map) and brings the libraries it uses: programs link -lri.
$(LIBRI_SO): $(call obj,$(RENDER_SRC) $(VM_SRC) $(STDLIB_SRC) $(BASE_SRC)) render/ri.map
	@mkdir -p $(@D)
	$(CC) $(SAN) -shared -Wl,-soname,libri.so -Wl,--version-script=render/ri.map -o $@ \
	    $(filter %.o,$^) $(LIBRI_LIBS) $(SAN)

$(SLC): $(call obj,slc/main.c) $(LIB_SLC) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ $(LDLIBS_ALL)

# sltell reads .slo files only: no compiler, no renderer.
$(SLTELL): $(call obj,tools/sltell.c) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ $(LDLIBS_ALL)

$(RENDRIB): $(call obj,render/main.c) $(LIB_RENDER) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ $(EXR_LIBS) $(LDLIBS_ALL)

$(BIN_DIR)/%: $(call obj,tools/%.c) $(LIB_RENDER) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ $(EXR_LIBS) $(LDLIBS_ALL)

# sltest compiles shaders in-process and shares the shader tests' runner
# (tools/sltest/) with tests/tools/shadertest.c.
$(BIN_DIR)/sltest: $(call obj,tools/sltest.c) $(LIB_SLTEST) $(LIB_RENDER) $(LIB_SLC) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ $(EXR_LIBS) $(LDLIBS_ALL)

# C++ only in the bridges: OpenImageIO's API as a few C functions, in a
# shared library that rendrib dlopens only when a scene needs it.
$(BRIDGE): render/oiio_bridge.cpp render/oiio_bridge.h | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CXX) -std=c++17 $(OPT) -g -fPIC -shared -Wall -Wextra $(OIIO_CFLAGS) -o $@ $< $(OIIO_LIBS)

# OpenSubdiv (subdivision surfaces) the same way: loaded at the first
# SubdivisionMesh.
$(OSD_BRIDGE): render/osd_bridge.cpp render/osd_bridge.h render/bezier.h | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CXX) -std=c++17 $(OPT) -g -fPIC -shared -Wall -Wextra -o $@ $< -losdCPU

$(BUILD)/tests/%: $(call obj,tests/unit/%.c) $(LIB_RENDER) $(LIB_SLC) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ $(EXR_LIBS) $(LDLIBS_ALL)

$(BUILD)/testtools/%: $(call obj,tests/tools/%.c) $(LIB_SLTEST) $(LIB_RENDER) $(LIB_SLC) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ $(EXR_LIBS) $(LDLIBS_ALL)

$(BUILD)/shaders/.%.stamp: shaders/%.sl $(SLC) $(wildcard stdlib/include/*.h)
	@mkdir -p $(@D)
	cd $(@D) && $(abspath $(SLC)) -I $(abspath stdlib/include) $(abspath $<)
	@touch $@

demo: all
	cd examples/ao && ../../$(RENDRIB) --stats ao.rib
	cd examples/reflocc && ../../$(RENDRIB) reflocc.rib
	cd examples/classic && ../../$(RENDRIB) classic.rib
	cd examples/arealight && ../../$(RENDRIB) arealight.rib
	cd examples/gi && ../../$(SLC) mirror.sl bounce.sl && ../../$(RENDRIB) gi.rib
	cd examples/ambenv && ../../$(SLC) sky.sl && ../../$(BIN_DIR)/slshade -g 128 64 -o Ci sky.exr sky.slo && ../../$(RENDRIB) ambenv.rib
	cd examples/baked && ../../$(RENDRIB) bake.rib && ../../$(BIN_DIR)/bake2tex --size 128 occl.bake bent.bake tile_occl.tx && ../../$(SLC) ../ambenv/sky.sl && ../../$(BIN_DIR)/slshade -g 128 64 -o Ci sky.exr sky.slo && ../../$(RENDRIB) --stats beauty.rib
	cd examples/models && awk -f models.awk > models.geo && ../../$(RENDRIB) --stats models.rib
	cd examples/bentlight && ../../$(RENDRIB) bentlight.rib
	cd examples/contact && ../../$(RENDRIB) --stats contact.rib
	cd examples/rig && ../../$(SLC) ../ambenv/sky.sl && ../../$(BIN_DIR)/slshade -g 128 64 -o Ci sky.exr sky.slo && ../../$(RENDRIB) rig.rib
	cd examples/footage && ../../$(SLC) fire.sl && for f in "1 1.0 -1.2 0.8" "2 1.6 -1.0 1.1" "3 0.7 -0.7 0.9" "4 1.3 -0.4 1.3"; do set -- $$f; ../../$(BIN_DIR)/slshade -g 128 64 -param flame $$2 -param fireDir $$3 -param spread $$4 -o Ci fire_$$1.exr fire.slo || exit 1; done && ../../$(RENDRIB) footage.rib
	cd examples/api && $(CC) ao.c -I../../include ../../$(LIBRI) $(LIBRI_LIBS) -o ao && ./ao
	@echo "wrote examples/ao/ao.png, ao.exr, ao_bent.png, ao_bent.exr, examples/reflocc/reflocc.png, reflocc.exr, examples/classic/classic.png, classic.exr, examples/arealight/arealight.png, arealight.exr, examples/gi/gi.png, gi.exr, examples/ambenv/ambenv.png, ambenv.exr examples/baked/baked.png, baked.exr and examples/models/models.png, models_ao.png, models_bent.png (and .exr)"

TEST_JOBS ?= 2
test: all $(UNIT_BINS)
	@BUILD=$(BUILD) BIN=$(BIN_DIR) TEST_JOBS=$(TEST_JOBS) CC="$(CC)" SAN="$(SAN)" LIBRI="$(LIBRI)" LIBRI_SO="$(LIBRI_SO)" LIBRI_LIBS="$(LIBRI_LIBS)" sh tests/run.sh

# intercept_tls_get_addr=0: gcc 12's LeakSanitizer misreads glibc 2.36's
# dynamic TLS blocks of the dlopen'ed OpenImageIO bridge and its plugins
# ("Tracer caught signal 11" at exit, no leak check at all); without the
# interception it scans the threads as it does without them, and still
# reports every leak (a leak seeded in vm/lights.c is found either way).
asan:
	ASAN_OPTIONS=$${ASAN_OPTIONS:+$$ASAN_OPTIONS:}intercept_tls_get_addr=0 \
	$(MAKE) BUILD=build-asan OPT=-O1 SAN="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" test

ci:
	$(MAKE) BUILD=build-ci EXTRA_CFLAGS=-Werror test
	$(MAKE) asan
	$(MAKE) fuzz-smoke

# ThreadSanitizer (build-tsan/) over the examples that read no texture map,
# two threads each: any report fails it (README, "Threads and sanitizers",
# says why scenes with textures are not in it).
TSAN_EXAMPLES = ao/ao.rib arealight/arealight.rib classic/classic.rib
.PHONY: tsan
tsan:
	$(MAKE) BUILD=build-tsan OPT=-O1 SAN=-fsanitize=thread all
	@for f in $(TSAN_EXAMPLES); do \
	    (cd examples/$$(dirname $$f) && TSAN_OPTIONS=halt_on_error=1 \
	        ../../build-tsan/bin/rendrib -t 2 $$(basename $$f)) || exit 1; done

# Fuzzing (fuzz/README.md): the compiler, the .slo loader with the VM and
# the RIB reader with a tiny render, built with clang's libFuzzer, ASan and
# UBSan in build-fuzz/ (clang comes from Debian: tools/install-deps.sh
# clang). `make fuzz-smoke` runs each over its seeds and a fixed number of
# mutations (FUZZ_RUNS); `build-fuzz/fuzz/fuzz_NAME dir` fuzzes for as long
# as it is left.
FUZZERS   = slc slo rib
FUZZ_SAN  = -fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -fno-sanitize-recover=undefined
FUZZ_RUNS ?= 4000
.PHONY: fuzz fuzz-bins fuzz-smoke
fuzz:
	@sh tools/install-deps.sh clang
	$(MAKE) BUILD=build-fuzz CC=clang OPT=-O1 SAN="$(FUZZ_SAN)" fuzz-bins
fuzz-bins: $(patsubst %,$(BUILD)/fuzz/fuzz_%,$(FUZZERS)) $(SHADER_SLO) $(SLC)
	@mkdir -p $(BUILD)/fuzz/seeds/slo
	@for f in fuzz/corpus/slc/*.sl; do \
	    (cd $(BUILD)/fuzz/seeds/slo && $(abspath $(SLC)) -o $$(basename $$f .sl).slo $(abspath $$f) 2>/dev/null) || true; done
$(BUILD)/fuzz/fuzz_%: $(call obj,fuzz/fuzz_%.c) $(LIB_RENDER) $(LIB_SLC) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -fsanitize=fuzzer -o $@ $^ $(EXR_LIBS) $(LDLIBS_ALL)
fuzz-smoke: fuzz
	@BUILD=build-fuzz FUZZ_RUNS=$(FUZZ_RUNS) FUZZERS="$(FUZZERS)" sh fuzz/smoke.sh

golden-update: all
	@BUILD=$(BUILD) BIN=$(BIN_DIR) NAME="$(NAME)" sh tests/golden/update.sh

# Benchmarks: programs that run contender and baseline in one process and
# print the ratio (bench/README.md). Never part of `make test`.
$(BUILD)/bench/%: $(call obj,bench/%.c) $(LIB_RENDER) $(LIB_SLC) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ $(EXR_LIBS) $(LDLIBS_ALL)

bench-bvh: $(BUILD)/bench/bvh_bench
	$(BUILD)/bench/bvh_bench

bench-vm: $(BUILD)/bench/vm_bench
	$(BUILD)/bench/vm_bench

# The timer of the scripts that time whole renderer processes.
$(BUILD)/bench/cputime: bench/cputime.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS_ALL) -o $@ $<

bench-ao: all $(BUILD)/bench/cputime
	sh bench/ao_convergence.sh 1
	CPUTIME=$(BUILD)/bench/cputime sh bench/ao_cache.sh

bench-cull: all
	sh bench/cull_bench.sh

bench-mesh: all $(BUILD)/bench/mesh_bench
	$(BUILD)/bench/mesh_bench

# BASE=path/to/another/rendrib: its peak memory beside this one's
bench-film: all
	sh bench/film_rss.sh $(RENDRIB) $(BASE)

bench-tess: $(BUILD)/bench/tess_bench
	$(BUILD)/bench/tess_bench

# rendrib against Pixie and Aqsis on the scenes of bench/peers/: installed
# peers from PIXIE_HOME and AQSIS_HOME, or built first from PIXIE_SRC,
# AQSIS_SRC and PARTIO_SRC with the scripts in PEER_SCRIPTS.
bench-peers: all $(BUILD)/bench/cputime
	CPUTIME=$(BUILD)/bench/cputime sh bench/peers/run.sh

# The ray service against Embree 3, which only this benchmark uses: Debian's
# libembree-dev, installed here (as root) when it is missing.
EMBREE_PKG = libembree-dev
$(BUILD)/.embree-ok:
	@mkdir -p $(@D)
	@test -f /usr/include/embree3/rtcore.h || { \
	  if [ "$$(id -u)" = 0 ]; then DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(EMBREE_PKG) >/dev/null; \
	  else echo "error: bench-trace needs Embree 3; run: sudo apt-get install -y $(EMBREE_PKG)" >&2; exit 1; fi; }
	@touch $@
$(BUILD)/bench/trace_bench.o: | $(BUILD)/.embree-ok
$(BUILD)/bench/trace_bench: $(call obj,bench/trace_bench.c) $(LIB_RENDER) $(LIB_SLC) $(LIB_VM) $(LIB_STDLIB) $(LIB_BASE)
	@mkdir -p $(@D)
	$(CC) $(SAN) -o $@ $^ -lembree3 $(EXR_LIBS) $(LDLIBS_ALL)

bench-trace: $(BUILD)/bench/trace_bench
	nice -n 5 $(BUILD)/bench/trace_bench

# The chapter's figures. Never part of make test (tests/scripts/figures.sh
# renders the list small).
figures: all
	sh tools/figures.sh -o $(BUILD)/figures

# The report of speed against error: its renders, numbers and gnuplot
# plots (gnuplot-nox is installed by the report itself when missing).
report: all $(BUILD)/testtools/imgtool
	BIN=$(BIN_DIR) BUILD=$(BUILD) sh tools/report.sh -o $(BUILD)/report

# make compat CORPUS=dir [COMPAT_OUT=dir] [COMPAT_ARGS=...]: compile every .sl
# and render every .rib of a corpus written elsewhere; per-file failures in
# COMPAT_OUT/compat.log, and the RMS difference from each image shipped with
# a scene in COMPAT_OUT/rmse.txt
.PHONY: compat
compat: all
	@test -n "$(CORPUS)" || { echo "usage: make compat CORPUS=dir [COMPAT_OUT=dir]" >&2; exit 2; }
	bash tools/compat.sh $(COMPAT_ARGS) $(if $(COMPAT_OUT),-o $(COMPAT_OUT)) $(CORPUS)

clean:
	rm -rf build build-asan build-ci build-fuzz build-tsan bin lib

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
