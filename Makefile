# cpgwalk — the two commands of the README, and a few more.
CARGO ?= cargo
OUT ?= out
CPGWALK := target/release/cpgwalk
SCENARIOS := $(wildcard scenarios/paper/*.toml scenarios/networks/*.toml scenarios/terrain/*.toml)

.PHONY: demo test build bench check-scenarios clean

## demo: run every paper and network scenario, write figures and metrics to out/
demo: build
	@for s in $(SCENARIOS); do \
	  n=$$(basename $$s .toml); \
	  $(CPGWALK) run $$s --out $(OUT)/$$n --quiet --png || exit $$?; \
	  echo "$$s -> $(OUT)/$$n/"; \
	done
	@echo "figures and metrics are in $(OUT)/: waveforms.svg for networks, strobe.svg/.png for walkers"

build:
	$(CARGO) build --release -p cpgwalk-cli

## test: every test of the workspace
test:
	$(CARGO) test --workspace --all-targets
	$(CARGO) test --workspace --doc

## bench: criterion benchmarks (ns per PG-step)
bench:
	$(CARGO) bench -p cpgwalk --bench step
	$(CARGO) bench -p cpgwalk --bench walker

## check-scenarios: validate every scenario file
check-scenarios: build
	@for s in $(SCENARIOS); do $(CPGWALK) check $$s > /dev/null || exit $$?; done; echo "all scenarios valid"

clean:
	$(CARGO) clean
	rm -rf $(OUT)
