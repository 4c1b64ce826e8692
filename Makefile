# Makefile - builds syncplan into build/, runs every test, installs what a fresh machine lacks.

CC       ?= cc
CSTD      = -std=c11
WARN      = -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wstrict-prototypes \
            -Wmissing-prototypes -Wformat=2 -Wdouble-promotion -Werror
CPPFLAGS += -D_POSIX_C_SOURCE=200809L
CFLAGS   ?= -O2 -g
SAN       = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# The promises (core/sync_assert.h) are checked in every build that tests: build/san, build/chk
# (the unit tests), the fuzz, replay and ThreadSanitizer builds. build/syncplan has none.
CHECKS    = -DSYNC_CHECKS=1
# CVODES: headers unpacked from Debian's libsundials-dev .deb into build/ by tests/deps.sh (make
# run never installs that package: it pulls in PETSc, MPI and valgrind; README "Dependencies"),
# the runtime library linked by its soname (libsundials_cvodes.so is -dev's link). Where
# $(SUNDIALS) is absent (NO_DEPS=1 with libsundials-dev installed, as in the image's build
# stage), the system's headers are found instead.
SUNDIALS  = $(B)/sundials
CPPFLAGS += -isystem $(SUNDIALS)/usr/include
LIBS      = -lcjson -l:libsundials_cvodes.so.6 -lnlopt -lm
SVC_LIBS  = -lmicrohttpd -lpthread
B         = build

CORE_SRC    = $(wildcard core/*.c)
API_SRC     = $(wildcard api/*.c api/*/*.c)
SVC_SRC     = $(wildcard service/*.c service/*/*.c)
HEADERS     = $(wildcard core/*.h api/*.h api/*/*.h service/*/*.h)
UNIT_SRC    = $(wildcard tests/unit/test_*.c)
UNIT_HELPER = tests/unit/helpers.c

CORE_OBJ = $(CORE_SRC:%.c=$(B)/%.o)
API_OBJ  = $(API_SRC:%.c=$(B)/%.o)
SVC_OBJ  = $(SVC_SRC:%.c=$(B)/%.o) $(B)/gen/svc_openapi.o
UNIT_BIN = $(UNIT_SRC:tests/unit/%.c=$(B)/tests/%)

SAN_CORE_OBJ = $(CORE_SRC:%.c=$(B)/san/%.o)
SAN_API_OBJ  = $(API_SRC:%.c=$(B)/san/%.o)
SAN_SVC_OBJ  = $(SVC_SRC:%.c=$(B)/san/%.o) $(B)/gen/svc_openapi.o
SAN_UNIT_BIN = $(UNIT_SRC:tests/unit/%.c=$(B)/san/tests/%)

CHK_CORE_OBJ = $(CORE_SRC:%.c=$(B)/chk/%.o)
CHK_API_OBJ  = $(API_SRC:%.c=$(B)/chk/%.o)

PY = /usr/bin/python3
FUZZ_SECONDS ?= 60

.PHONY: fuzz fuzz-build fuzz-replay valgrind browser clients figures figures-check bytes docs docs-page-check
.PHONY: all deps test-deps deps-check docs-check install uninstall install-check run test layers limits numbers unit unit-tsan unit-san cli cli-san http http-san scale k8s scipy openapi format \
        format-check container-test bench bench-http bench-promises bench-isolation load clean
.DEFAULT_GOAL := all

all: $(B)/syncplan

# NO_DEPS=1 skips the package check (the container build installs its own). deps: what building
# and serving need (make run); test-deps: that and every suite's tools (make test and each suite).
deps:
	@[ -n "$(NO_DEPS)" ] || tests/deps.sh build $(SUNDIALS)
test-deps:
	@[ -n "$(NO_DEPS)" ] || tests/deps.sh test $(SUNDIALS)
TEST_TARGETS = test numbers layers limits unit unit-tsan unit-san cli cli-san http http-san load scale \
               k8s fuzz-build fuzz-replay valgrind browser clients figures-check scipy openapi \
               format-check bytes bench bench-http bench-promises bench-isolation deps-check \
               install-check docs-check docs docs-page-check
$(TEST_TARGETS): | test-deps

$(B)/%.o: %.c $(HEADERS) | deps
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) $(CPPFLAGS) $(CFLAGS) -c $< -o $@

$(B)/san/%.o: %.c $(HEADERS) | deps
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) $(CPPFLAGS) $(CHECKS) -O1 -g $(SAN) -c $< -o $@

# The release objects with the promises checked: what the unit tests link.
$(B)/chk/%.o: %.c $(HEADERS) | deps
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) $(CPPFLAGS) $(CHECKS) $(CFLAGS) -c $< -o $@

# /openapi.yaml is served from the binary: the document as a C array.
# and the playground page with the examples it offers, and the API reference (api/docs.html)
$(B)/gen/svc_openapi.c: api/openapi.yaml service/server/playground.html api/docs.html $(wildcard api/examples/*.json) service/server/gen_embed.py | deps
	@mkdir -p $(dir $@)
	python3 service/server/gen_embed.py svc_openapi_yaml api/openapi.yaml \
	    svc_playground_html service/server/playground.html svc_examples_json api/examples \
	    svc_docs_html api/docs.html > $@
$(B)/gen/svc_openapi.o: $(B)/gen/svc_openapi.c service/server/svc_server.h
	$(CC) $(CSTD) $(CPPFLAGS) -O2 -c $< -o $@

$(B)/libsynccore.a: $(CORE_OBJ)
	rm -f $@ && ar rcs $@ $^
$(B)/libsyncapi.a: $(API_OBJ)
	rm -f $@ && ar rcs $@ $^
$(B)/chk/libsynccore.a: $(CHK_CORE_OBJ)
	rm -f $@ && ar rcs $@ $^
$(B)/chk/libsyncapi.a: $(CHK_API_OBJ)
	rm -f $@ && ar rcs $@ $^
$(B)/san/libsynccore.a: $(SAN_CORE_OBJ)
	rm -f $@ && ar rcs $@ $^
$(B)/san/libsyncapi.a: $(SAN_API_OBJ)
	rm -f $@ && ar rcs $@ $^

$(B)/syncplan: $(SVC_OBJ) $(B)/libsyncapi.a $(B)/libsynccore.a
	$(CC) $(CFLAGS) -o $@ $(SVC_OBJ) $(B)/libsyncapi.a $(B)/libsynccore.a $(LIBS) $(SVC_LIBS)
$(B)/san/syncplan: $(SAN_SVC_OBJ) $(B)/san/libsyncapi.a $(B)/san/libsynccore.a
	$(CC) -g $(SAN) -o $@ $(SAN_SVC_OBJ) $(B)/san/libsyncapi.a $(B)/san/libsynccore.a $(LIBS) $(SVC_LIBS)

# test_request_memory counts the api's heap bytes: its malloc calls reach the test's wrappers.
WRAP_test_request_memory = -Wl,--wrap=malloc,--wrap=free,--wrap=calloc,--wrap=realloc

# Unit tests link the service's thread pool too (test_parallel shares requests out over it).
$(B)/tests/%: tests/unit/%.c $(UNIT_HELPER) $(wildcard tests/unit/*.h) $(B)/chk/service/base/svc_pool.o $(B)/chk/libsyncapi.a $(B)/chk/libsynccore.a | test-deps
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) -Wno-missing-prototypes $(CPPFLAGS) $(CHECKS) $(CFLAGS) -o $@ $< $(UNIT_HELPER) \
	    $(B)/chk/service/base/svc_pool.o $(B)/chk/libsyncapi.a $(B)/chk/libsynccore.a -lcmocka $(LIBS) -lpthread $(WRAP_$*)
$(B)/san/tests/%: tests/unit/%.c $(UNIT_HELPER) $(wildcard tests/unit/*.h) $(B)/san/service/base/svc_pool.o $(B)/san/libsyncapi.a $(B)/san/libsynccore.a | test-deps
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) -Wno-missing-prototypes $(CPPFLAGS) $(CHECKS) -O1 -g $(SAN) -o $@ $< $(UNIT_HELPER) \
	    $(B)/san/service/base/svc_pool.o $(B)/san/libsyncapi.a $(B)/san/libsynccore.a -lcmocka $(LIBS) -lpthread $(WRAP_$*)

# Serves on 127.0.0.1:8080 (SYNCPLAN_* variables and `make run ARGS="--port 9000"` change it).
run: $(B)/syncplan
	$(B)/syncplan serve $(ARGS)

# make install PREFIX=... (default /usr/local; DESTDIR for packaging): the binary and its man
# page, written from the program's own --help texts by service/gen_man.py.
PREFIX ?= /usr/local
$(B)/syncplan.1: $(B)/syncplan service/gen_man.py
	python3 service/gen_man.py $(B)/syncplan > $@.tmp && mv $@.tmp $@
install: $(B)/syncplan $(B)/syncplan.1
	install -d "$(DESTDIR)$(PREFIX)/bin" "$(DESTDIR)$(PREFIX)/share/man/man1"
	install -m 0755 $(B)/syncplan "$(DESTDIR)$(PREFIX)/bin/syncplan"
	install -m 0644 $(B)/syncplan.1 "$(DESTDIR)$(PREFIX)/share/man/man1/syncplan.1"
uninstall:
	rm -f "$(DESTDIR)$(PREFIX)/bin/syncplan" "$(DESTDIR)$(PREFIX)/share/man/man1/syncplan.1"
install-check: $(B)/syncplan
	@tests/install/check.sh
# GET /docs: api/docs.html, Redoc's page of api/openapi.yaml, committed so that building needs no
# npm; make docs writes it again (npm: tests/openapi/package.json), docs-page-check compares.
docs:
	@tests/openapi/docs.sh
docs-page-check:
	@tests/openapi/docs.sh --check
# Every `$ command` of README.md and api/README.md, run; its output as printed there, byte for byte.
docs-check: $(B)/syncplan
	@$(PY) tests/docs/examples.py $(B)/syncplan

# Number printing: Ryu's tables are what the generator writes; the digits are Python's repr's.
numbers: $(B)/tests/print_doubles $(B)/san/tests/print_doubles
	@python3 api/base/gen_ryu_tables.py | cmp - api/base/api_ryu_tables.h
	@python3 tests/unit/shortest.py $(B)/tests/print_doubles 1000000
	@python3 tests/unit/shortest.py $(B)/san/tests/print_doubles 100000
# The floors of the code (tests/layers/check.py): includes never point up, no circle of files.
layers: $(B)/syncplan
	@python3 tests/layers/check.py . $(B)
# Every limit in core/sync_limits.h, and the README tables and OpenAPI saying the same values.
limits:
	@python3 tests/limits/check.py .
unit: $(UNIT_BIN)
	@tests/run-unit.sh $(UNIT_BIN)
# The thread pool and the shared-out endpoints under ThreadSanitizer: no data race.
$(B)/tsan/test_%: tests/unit/test_%.c $(UNIT_HELPER) service/base/svc_pool.c $(CORE_SRC) $(API_SRC) | test-deps
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(WARN) -Wno-missing-prototypes $(CPPFLAGS) $(CHECKS) -O1 -g -fsanitize=thread -o $@ \
	    $< $(UNIT_HELPER) service/base/svc_pool.c $(CORE_SRC) $(API_SRC) -lcmocka $(LIBS) -lpthread
unit-tsan: $(B)/tsan/test_parallel $(B)/tsan/test_pool
	@TSAN_OPTIONS=halt_on_error=1:exitcode=66 $(B)/tsan/test_parallel
	@TSAN_OPTIONS=halt_on_error=1:exitcode=66 $(B)/tsan/test_pool
unit-san: $(SAN_UNIT_BIN)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	    tests/run-unit.sh $(SAN_UNIT_BIN)
cli: $(B)/syncplan
	@tests/cli/run.sh $(B)/syncplan
cli-san: $(B)/san/syncplan
	@ASAN_OPTIONS=detect_leaks=1 tests/cli/run.sh $(B)/san/syncplan
http: $(B)/syncplan
	@tests/http/run.sh $(B)/syncplan
http-san: $(B)/san/syncplan
	@ASAN_OPTIONS=detect_leaks=1 SYNCPLAN_UNDER_ASAN=1 tests/http/run.sh $(B)/san/syncplan
load: $(B)/syncplan
	@tests/http/load.sh $(B)/syncplan
scale: $(B)/syncplan
	@tests/scale/run.sh $(B)/syncplan
k8s:
	@tests/k8s/run.sh
# The image for real with podman (root): build, run, SIGTERM, compose. .ci/run calls it.
container-test: $(B)/syncplan
	@tests/container/run.sh
# libFuzzer harnesses (clang), one per endpoint, over decode -> solve -> encode.
FUZZ_CC    = clang
FUZZ_FLAGS = $(CSTD) $(CPPFLAGS) $(CHECKS) -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
FUZZ_EPS   = plan pareto sweep batch inverse tolerance gearbox shift optimize
FUZZ_SRC   = $(CORE_SRC) $(API_SRC)
ep_enum    = API_$(shell echo $1 | tr a-z A-Z)
FUZZ_ORACLE = tests/fuzz/render_oracle.c
FUZZ_HEADERS = $(wildcard tests/fuzz/oracle_*.h) tests/fuzz/render_oracle.h
$(B)/fuzz/fuzz_%: tests/fuzz/fuzz_api.c $(FUZZ_HEADERS) $(FUZZ_ORACLE) $(FUZZ_SRC) $(HEADERS) | test-deps
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) -DFUZZ_ENDPOINT=$(call ep_enum,$*) -o $@ $< $(FUZZ_ORACLE) $(FUZZ_SRC) $(LIBS)
# the same harness without libFuzzer, to replay files under ASan+UBSan in make test
$(B)/fuzz/replay_%: tests/fuzz/fuzz_api.c $(FUZZ_HEADERS) tests/fuzz/replay.c $(FUZZ_ORACLE) $(FUZZ_SRC) $(HEADERS) | test-deps
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(CPPFLAGS) $(CHECKS) -g -O1 $(SAN) -DFUZZ_ENDPOINT=$(call ep_enum,$*) -o $@ tests/fuzz/fuzz_api.c \
	    tests/fuzz/replay.c $(FUZZ_ORACLE) $(FUZZ_SRC) $(LIBS)
fuzz-build: $(FUZZ_EPS:%=$(B)/fuzz/fuzz_%)
fuzz: fuzz-build
	@FUZZ_SECONDS=$(FUZZ_SECONDS) tests/fuzz/run.sh
fuzz-replay: $(FUZZ_EPS:%=$(B)/fuzz/replay_%)
	@set -e; for ep in $(FUZZ_EPS); do \
	    ASAN_OPTIONS=detect_leaks=1 $(B)/fuzz/replay_$$ep tests/fuzz/regressions/* api/examples/*.json; done
valgrind: $(B)/syncplan
	@tests/valgrind.sh $(B)/syncplan
# The README's figures, one per kind, written by syncplan itself from the examples.
FIGURES = plan:vibration-phase0 sweep:sweep-phase sweep:sweep-grid pareto:pareto \
          tolerance:tolerance-design-lhs inverse:inverse-vibration-window batch:batch \
          gearbox:gearbox-layshaft \
          shift:shift-robot-position shift:shift-bump-distribution \
          optimize:optimize-triple-cone-ramp
figures: $(B)/syncplan
	@mkdir -p api/figures; for f in $(FIGURES); do \
	    $(B)/syncplan solve --format svg $${f%%:*} api/examples/$${f#*:}.json > api/figures/$${f#*:}.svg; done
figures-check: $(B)/syncplan
	@for f in $(FIGURES); do $(B)/syncplan solve --format svg $${f%%:*} api/examples/$${f#*:}.json | \
	    cmp -s - api/figures/$${f#*:}.svg || { echo "api/figures/$${f#*:}.svg is stale: make figures"; exit 1; }; done
browser: $(B)/syncplan
	@tests/browser/run.sh $(B)/syncplan
clients: $(B)/syncplan
	@tests/clients/run.sh $(B)/syncplan
scipy: $(B)/syncplan
	@$(PY) tests/scipy/cross_check.py --syncplan $(B)/syncplan --count 60
	@$(PY) tests/scipy/tolerance_check.py --syncplan $(B)/syncplan
	@$(PY) tests/scipy/coupled_check.py --syncplan $(B)/syncplan --count 8
	@$(PY) tests/scipy/shift_check.py --syncplan $(B)/syncplan --count 20
openapi: $(B)/syncplan
	@tests/openapi/lint.sh $(B)/syncplan
format-check:
	@clang-format --dry-run --Werror $$(git ls-files '*.c' '*.h' 2>/dev/null || ls core/*.[ch] api/*.[ch] service/*.[ch] tests/unit/*.[ch])
format:
	clang-format -i $$(git ls-files "*.c" "*.h")

# Every test: unit tests, the same under ASan+UBSan, the CLI suite plain and sanitized,
# the SciPy cross-check and the OpenAPI lint. The summary line counts the suites.
test:
	@tests/run-all.sh
# make run installs no test tool: tests/deps.sh's lists, and what apt would install on a fresh machine
deps-check:
	@SUNDIALS=$(SUNDIALS) tests/deps/check.sh

# every example of BASE answered by this build byte for byte as BASE's build answers it
BASE ?= main
bytes: $(B)/syncplan
	@tests/bytes/same_as.sh $(BASE)

bench: $(B)/syncplan $(B)/bench_core
	@tests/bench/run.sh
bench-http: $(B)/syncplan $(B)/ceiling
	@tests/bench/http.sh
# What the promises cost: main's release bench_core, this tree's and its checked build, one run
# (and the instructions each build of syncplan executes over every example, by callgrind).
bench-promises:
	@tests/bench/promises.sh
$(B)/chk/syncplan: $(SVC_OBJ) $(B)/chk/libsyncapi.a $(B)/chk/libsynccore.a
	$(CC) $(CFLAGS) -o $@ $(SVC_OBJ) $(B)/chk/libsyncapi.a $(B)/chk/libsynccore.a $(LIBS) $(SVC_LIBS)
$(B)/chk/bench_core: tests/bench/bench_core.c $(B)/chk/service/base/svc_pool.o $(B)/chk/libsyncapi.a $(B)/chk/libsynccore.a
	$(CC) $(CSTD) $(WARN) $(CPPFLAGS) $(CHECKS) -O2 -g -o $@ $< $(B)/chk/service/base/svc_pool.o \
	    $(B)/chk/libsyncapi.a $(B)/chk/libsynccore.a $(LIBS) -lpthread
# A small plan's latency from a second client under each kind of load, beside the idle figure.
bench-isolation: $(B)/syncplan
	@$(PY) tests/bench/isolation.py $(B)/syncplan
$(B)/ceiling: tests/bench/ceiling.c | test-deps
	$(CC) $(CSTD) $(WARN) $(CPPFLAGS) -O2 -o $@ $< -lmicrohttpd -lpthread
$(B)/bench_core: tests/bench/bench_core.c $(B)/service/base/svc_pool.o $(B)/libsyncapi.a $(B)/libsynccore.a
	$(CC) $(CSTD) $(WARN) $(CPPFLAGS) -O2 -g -o $@ $< $(B)/service/base/svc_pool.o $(B)/libsyncapi.a \
	    $(B)/libsynccore.a $(LIBS) -lpthread

clean:
	rm -rf $(B)
