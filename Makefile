# viscon: `make demo` and `make test` work on a fresh machine: each installs missing Debian
# packages (scripts/install-deps.sh), configures, builds with -j2 and runs.
BUILD     ?= build
JOBS      ?= 2
BUILD_TYPE ?= Release
DEMO_OUT  ?= out/demo
CMAKE_ARGS ?=

.PHONY: all deps configure build test demo images bench clean asan

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_ARGS)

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

# Sanitizer build of all tests (AddressSanitizer + UndefinedBehaviorSanitizer), at -O1 with
# line tables only: fast to build, readable stack traces. The physics world's Monte Carlo
# tests run 8 trials per plan there instead of 200 (its MuJoCo stepping is ~10x slower),
# and the end-to-end demo and its browser check (minutes of the same code paths the library
# tests cover) run in the normal build only.
asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1" \
	      -DVISCON_SANITIZE=ON -DVISCON_BUILD_BENCH=OFF $(CMAKE_ARGS)
	cmake --build build-asan -j$(JOBS)
	VISCON_PHYSICS_TRIALS=8 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir build-asan --output-on-failure -j$(JOBS) --timeout 900 \
	        -E '^app_(demo|report_browser)$$'

clean:
	rm -rf $(BUILD) build-asan out
