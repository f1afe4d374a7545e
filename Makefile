# viscon: `make demo` and `make test` work on a fresh machine: each installs missing Debian
# packages (scripts/install-deps.sh), configures, builds with -j2 and runs.
BUILD     ?= build
JOBS      ?= 2
BUILD_TYPE ?= Release
DEMO_OUT  ?= out/demo
CMAKE_ARGS ?=
ASAN_BUILD ?= build-asan
FUZZ_SECONDS ?= 60

# ccache (installed by scripts/install-deps.sh) when it is there: its cache lives in the
# home folder (~/.cache/ccache) and survives between builds and CI runs on one machine.
# Paths under the source tree are hashed relative to it, so that another clone of the
# repository (CI's) hits the same entries. Recursive (=): evaluated when a recipe runs,
# after `deps` has installed it.
CCACHE = $(shell command -v ccache 2>/dev/null)
LAUNCHER = $(if $(CCACHE),"-DCMAKE_CXX_COMPILER_LAUNCHER=env;CCACHE_BASEDIR=$(CURDIR);CCACHE_NOHASHDIR=true;$(CCACHE)")

.PHONY: all deps configure build test demo images bench clean asan asan-configure \
        asan-build fuzz

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(LAUNCHER) $(CMAKE_ARGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS) --timeout 900

demo: build
	$(BUILD)/apps/viscon/viscon demo --out $(DEMO_OUT)

# The figures and the report's screenshot under docs/images/, from a real demo run.
images: build
	bash scripts/make-images.sh $(BUILD)

bench: build
	@for b in $(BUILD)/bench/viscon_bench_*; do \
	  echo "== $$b"; $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true || exit 1; \
	done

# Sanitizer build of all tests and the fuzz targets (AddressSanitizer +
# UndefinedBehaviorSanitizer, clang so that libFuzzer links in the same build), at -O1 with
# line tables only: fast to build, readable stack traces. Each fuzz target replays its
# corpus (fuzz/corpus/) as a test. The heavy Monte Carlo tests run fewer trials there
# (ASan makes them 5-10x slower; what they cover is the same code paths): the physics
# world 8 trials per plan instead of 200 (VISCON_PHYSICS_TRIALS), the model world 1,000
# instead of 10,000 (VISCON_MODEL_TRIALS). The end-to-end demo and its browser check
# (minutes of the same code paths the library tests cover) run in the normal build only,
# and so do the exhaustive planner suites on the larger scenes (PreimageExact, PlannerScenes:
# 1-6 min each under ASan, 2,200 s of the 3,900 s the sanitizer tests took, measured
# 2026-12-18); their fig3, fig4, small-cone, start-above-hole, wide-hole and random-scene
# cases (and PlannerScenes on the narrow-hole and camera scenes) still run here. The
# time-budget test on a 9,750-obstacle scene (app_plan_timeout_large_scene) checks wall-clock
# time, which the sanitizers stretch to minutes before planning starts: normal build only. The
# Slurm sweep test (app_slurm) runs the same sweep code as app_sweep, through a job array:
# normal build only. The Python module is not built with the sanitizers (CMakeLists.txt).
# intercept_tls_get_addr=0: clang 15's LeakSanitizer, walking the dynamic TLS blocks it
# recorded through __tls_get_addr, reads a stale block of the main thread in binaries that
# load OpenCV's image libraries and crashes its tracer ("Tracer caught signal 11") at exit;
# without the interception it still scans every thread's static TLS and reports leaks.
ASAN_SKIP = ^app_(demo|report_browser|plan_timeout_large_scene|plan_timeout_while_reading|slurm)$$|PreimageExact\..*/(large_uncertainty|friction|second_hole|camera_blind|fig3_two_features|camera_right|fig3_force_only|narrow_hole)(_| |$$)|PlannerScenes\..*/(large_uncertainty|second_hole|fig3_two_features|friction)( |$$)

asan-configure: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None \
	      "-DCMAKE_CXX_FLAGS=-O1 -g1" -DVISCON_SANITIZE=ON -DVISCON_FUZZ=ON \
	      -DVISCON_BUILD_BENCH=OFF $(LAUNCHER) $(CMAKE_ARGS)

asan-build: asan-configure
	cmake --build $(ASAN_BUILD) -j$(JOBS)

asan: asan-build
	VISCON_PHYSICS_TRIALS=8 VISCON_MODEL_TRIALS=1000 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j$(JOBS) --timeout 900 -E '$(ASAN_SKIP)'

# Fuzzes each reader FUZZ_SECONDS (the fuzz targets of the sanitizer build).
fuzz: asan-configure
	FUZZ_BUILD=$(ASAN_BUILD) bash scripts/fuzz.sh $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) build-fuzz out
