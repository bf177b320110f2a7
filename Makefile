# categorize: the two commands of the README, and a few more.
#   make run    install what is missing, build (Release), run the default experiment
#   make test   install, build, run the whole test suite through CTest
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
BIN := $(BUILD)/categorize
MAKEFLAGS += --no-print-directory

.PHONY: build deps configure run test test-asan bench golden docs reproduce reproduce-h reproduce-s clean format tidy

build: configure
	cmake --build $(BUILD) -j $(JOBS)

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

# --fresh: a folder left by an older build is run again, one of this build is resumed
run: build
	$(BIN) run experiments/default.toml --fresh

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# the same tests under AddressSanitizer + UndefinedBehaviorSanitizer, in build-asan/
test-asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCATEGORIZE_SANITIZE=ON >/dev/null
	cmake --build build-asan -j $(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j $(JOBS) -LE slow

bench: build
	@for b in $(BUILD)/bench/*/bench_*; do [ -x "$$b" ] && $$b; done

# regenerate the golden files under tests/golden/ and show what changed
golden: build
	scripts/update-golden.sh $(BIN)
	scripts/update-report-fixtures.sh $(BIN)
	git --no-pager diff --stat -- tests/golden tests/report

docs: build
	$(BIN) validate --reference > docs/PARAMETERS.md

# the full paper experiments, each followed by its report (claims table printed)
reproduce-h: build
	-$(BIN) run experiments/conductive-objects.toml --fresh
	$(BIN) report out/conductive-objects

reproduce-s: build
	-$(BIN) run experiments/graspable-pegs.toml --fresh
	$(BIN) report out/graspable-pegs

reproduce: reproduce-h reproduce-s

format:
	clang-format -i $$(git ls-files 'src/*.cpp' 'src/*.h' 'tests/*.cpp' 'bench/*.cpp')

tidy: configure
	clang-tidy -p $(BUILD) $$(git ls-files 'src/*.cpp')

clean:
	rm -rf $(BUILD) build-asan
