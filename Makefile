# The two set-up commands: `make demo` and `make test`. Both install what is
# missing (scripts/install-deps.sh), configure and build first.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
DEMO_OUT ?= $(CURDIR)/demo-output

.PHONY: all deps configure build python demo test test-sanitize bench format clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The Python module (off in the default build: this turns it on, and the
# python tests with it; build/python; PYTHONPATH=build/python python3 -c 'import cmotion').
python: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DCMOTION_BUILD_PYTHON=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) --target python -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD)/src/cmotion/cmotion $(DEMO_OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The same tests under AddressSanitizer and UndefinedBehaviorSanitizer (the
# Python module is not built there: an ASan-built extension needs libasan
# preloaded into python, so its tests run in `make test` only).
test-sanitize: deps
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMOTION_ENABLE_ASAN=ON -DCMOTION_ENABLE_UBSAN=ON -DCMOTION_BUILD_PYTHON=OFF
	cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS)

bench: build
	$(BUILD)/src/cmotion/cmotion bench

format:
	clang-format -i $$(git ls-files '*.cc' '*.h')

clean:
	rm -rf $(BUILD) build-sanitize
