# The two commands of the README: `make run` and `make test`.
BUILD ?= build
JOBS  ?= $(shell nproc)
OUT   ?= results/quick

.PHONY: all deps configure build run test bench clean

all: build

deps:
	@bash tools/install_deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > $(BUILD).configure.log 2>&1 || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# The main job: the quick demonstration sweep (docs/scenario.md). It builds only the
# `arches` command (the tests, tools, benchmarks and viewer are for `make test`), so that
# set-up, build and sweep fit in 10 minutes on 2 cores. --resume makes a second
# `make run` continue an interrupted run in $(OUT), or do nothing if it is complete.
run: configure
	@cmake --build $(BUILD) -j$(JOBS) --target arches_cli
	./$(BUILD)/bin/arches run scenarios/quick.json --out $(OUT) --resume --jobs $(JOBS)
	./$(BUILD)/bin/arches report $(OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: build
	./$(BUILD)/bin/arches_bench

clean:
	rm -rf $(BUILD) $(BUILD).configure.log
