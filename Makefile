# Lockstep: the two commands of the README.
#   make demo   installs what is missing, builds, renders the desk fan on GL and Vulkan, compares
#   make test   installs what is missing, builds, runs every test with ctest
#   make install  builds the command and installs it as $(PREFIX)/bin/lockstep (PREFIX=/usr/local)
BUILD ?= build
JOBS ?= 2
PREFIX ?= /usr/local
export XDG_RUNTIME_DIR ?= $(CURDIR)/$(BUILD)/xdg-runtime

.PHONY: demo test build build-lockstep install deps bench clean fuzz-readers
.PHONY: test-sanitize soak

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: deps $(BUILD)/CMakeCache.txt
	@mkdir -p $(XDG_RUNTIME_DIR) && chmod 700 $(XDG_RUNTIME_DIR)
	cmake --build $(BUILD) -j$(JOBS)

# Only the command (not the tests and benchmarks): what the demo and install need.
build-lockstep: deps $(BUILD)/CMakeCache.txt
	@mkdir -p $(XDG_RUNTIME_DIR) && chmod 700 $(XDG_RUNTIME_DIR)
	cmake --build $(BUILD) -j$(JOBS) --target lockstep

demo: build-lockstep
	$(BUILD)/app/lockstep render --out out/demo

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 300

install: build-lockstep
	cmake --install $(BUILD) --prefix $(PREFIX)

bench: build
	./scripts/bench.sh $(BUILD) docs/performance.md

# libFuzzer harnesses of the glTF/GLB, 3DS and case readers, FUZZ_SECONDS each (tests/fuzz/run.sh).
FUZZ_SECONDS ?= 60
fuzz-readers: build
	@./scripts/install-deps.sh --fuzz
	./tests/fuzz/run.sh $(FUZZ_SECONDS)

# The whole ctest suite built with ASan + UBSan in $(SAN_BUILD); any sanitizer report fails (tests/sanitize/run.sh).
SAN_BUILD ?= build-asan
test-sanitize: deps
	./tests/sanitize/run.sh $(SAN_BUILD)

# The long soak: thousands of frames on both backends, the viewer's loop, conform rounds (scripts/soak.sh).
soak: build
	./scripts/soak.sh $(BUILD)

clean:
	rm -rf $(BUILD) out
