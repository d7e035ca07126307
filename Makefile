# rmk - top-level Makefile.
#
#   make            the host tool build/host/rmk and the host test binaries
#   make demo       the main job: a sample mesh to SVG, with its quality
#   make check      every test: host (4 configurations), sanitized host,
#                   tools, freestanding proof, the four QEMU targets
#   make size       kernel .text/.data/.bss per target (-Os)
#   make stack      worst-case stack of each public function (cortex-m4f f16, cortex-m7 d32)
#
# Every compile uses -ffp-contract=off: the same real type gives the same
# bits on the host and on every target.

BUILD ?= build
CC ?= cc
ifeq ($(origin CC),default)
CC := gcc
endif

KERNEL_SRCS := $(sort $(wildcard kernel/*.c)) arena/rmk_arena.c
# The portable demos (demo/): freestanding like the kernel, linked into the
# tests, the tool and the target benchmarks.
DEMO_SRCS := $(sort $(wildcard demo/*.c))
TEST_SRCS := tests/harness/rmk_test.c tests/fixtures.c \
             $(sort $(wildcard tests/test_*.c)) $(DEMO_SRCS)
TOOL_SRCS := $(sort $(wildcard tools/*.c)) $(DEMO_SRCS)
TOOL_TEST_SRCS := $(sort $(wildcard tests/tools/*.c))
INCLUDES := -Ikernel -Iarena -Iport -Itests/harness -Iconfig -Idemo
KERNEL_WARN := -std=c99 -Wall -Wextra -Wconversion -Wsign-conversion -Wdouble-promotion \
               -Wcast-align -Wshadow -Werror
TEST_WARN := -std=c99 -Wall -Wextra -Wshadow -Werror
COMMON_FLAGS := -ffp-contract=off -fno-math-errno -fno-tree-loop-distribute-patterns
HOST_OPT ?= -O2 -g
SAN_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

# Host configurations: real type x index type. f16 = float/uint16,
# d32 = double/uint32 (the two the targets use), f32 and d16 the other two.
HOST_CONFIGS := f16 d32 f32 d16
cfg_flags_f16 := -DRMK_REAL_DOUBLE=0 -DRMK_INDEX_BITS=16
cfg_flags_d32 := -DRMK_REAL_DOUBLE=1 -DRMK_INDEX_BITS=32
cfg_flags_f32 := -DRMK_REAL_DOUBLE=0 -DRMK_INDEX_BITS=32
cfg_flags_d16 := -DRMK_REAL_DOUBLE=1 -DRMK_INDEX_BITS=16

.PHONY: all bench host-tests demo check check-host check-asan check-tools bounds size stack \
        freestanding targets check-targets clean help

all: $(BUILD)/host/rmk host-tests

help:
	@sed -n '3,12p' Makefile

# ---------------------------------------------------------------- host tests
# $(1) = build dir, $(2) = config, $(3) = extra flags
define host_build
$(1)/$(2)/obj/%.o: %.c
	@mkdir -p $$(dir $$@)
	$$(CC) $$(HOST_OPT) $$(COMMON_FLAGS) $$(cfg_flags_$(2)) $(3) $$(INCLUDES) \
	  $$(if $$(filter kernel/% arena/% demo/%,$$<),$$(KERNEL_WARN),$$(TEST_WARN)) -MMD -MP -c $$< -o $$@

$(1)/$(2)/tests: $$(patsubst %.c,$(1)/$(2)/obj/%.o,$$(KERNEL_SRCS) $$(TEST_SRCS) tests/host_main.c \
    port/host/rmk_port_host.c)
	$$(CC) $(3) $$^ -o $$@

-include $$(patsubst %.c,$(1)/$(2)/obj/%.d,$$(KERNEL_SRCS) $$(TEST_SRCS) tests/host_main.c)
endef

$(foreach c,$(HOST_CONFIGS),$(eval $(call host_build,$(BUILD)/host,$(c),)))
$(foreach c,f16 d32,$(eval $(call host_build,$(BUILD)/asan,$(c),$(SAN_FLAGS))))

HOST_TEST_BINS := $(foreach c,$(HOST_CONFIGS),$(BUILD)/host/$(c)/tests)
ASAN_TEST_BINS := $(foreach c,f16 d32,$(BUILD)/asan/$(c)/tests)

host-tests: $(HOST_TEST_BINS)

# ------------------------------------------------------------ the rmk tool
TOOL_CFG := d32
TOOL_OBJS := $(patsubst %.c,$(BUILD)/host/tool/obj/%.o,$(KERNEL_SRCS) port/host/rmk_port_host.c)
TOOL_MAIN_OBJS := $(patsubst %.c,$(BUILD)/host/tool/obj/%.o,$(TOOL_SRCS))
TOOL_LIB_OBJS := $(filter-out %/rmk_main.o,$(TOOL_MAIN_OBJS))

$(BUILD)/host/tool/obj/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(HOST_OPT) $(COMMON_FLAGS) $(cfg_flags_$(TOOL_CFG)) $(INCLUDES) -Itools \
	  $(if $(filter kernel/% arena/% demo/%,$<),$(KERNEL_WARN),$(TEST_WARN) -D_POSIX_C_SOURCE=200809L) \
	  -MMD -MP -c $< -o $@

$(BUILD)/host/rmk: $(TOOL_OBJS) $(TOOL_MAIN_OBJS)
	$(CC) $^ -lm -o $@

$(BUILD)/host/test_tools: $(TOOL_OBJS) $(TOOL_LIB_OBJS) \
    $(patsubst %.c,$(BUILD)/host/tool/obj/%.o,$(TOOL_TEST_SRCS) tests/harness/rmk_test.c)
	$(CC) $^ -lm -o $@

-include $(patsubst %.c,$(BUILD)/host/tool/obj/%.d,$(KERNEL_SRCS) $(TOOL_SRCS) $(TOOL_TEST_SRCS))

# ---------------------------------------------------------------- benchmarks
BENCH_SRCS := $(sort $(wildcard bench/*.c))
BENCH_BINS := $(patsubst bench/%.c,$(BUILD)/host/bench/%,$(BENCH_SRCS))

$(BUILD)/host/bench/%: bench/%.c $(TOOL_OBJS)
	@mkdir -p $(dir $@)
	$(CC) -O2 -g $(COMMON_FLAGS) $(cfg_flags_$(TOOL_CFG)) $(INCLUDES) $(TEST_WARN) $< $(TOOL_OBJS) -lm -o $@

# Each benchmark prints JSON lines on stdout; then the case and remeshing
# runs of the rmk tool (bench/bench_cases.sh, bench/bench_remesh.sh).
bench: $(BENCH_BINS) $(BUILD)/host/rmk
	@for b in $(BENCH_BINS); do ./$$b; done
	@RMK=$(BUILD)/host/rmk bash bench/bench_cases.sh
	@RMK=$(BUILD)/host/rmk bash bench/bench_remesh.sh
	@RMK=$(BUILD)/host/rmk bash bench/bench_move.sh
	@bash bench/bench_move_scan.sh

# ---------------------------------------------------------------- checks
check-host: $(HOST_TEST_BINS)
	@for b in $^; do echo "== $$b"; ./$$b || exit 1; done

check-asan: $(ASAN_TEST_BINS)
	@for b in $^; do echo "== $$b"; ./$$b || exit 1; done

check-tools: $(BUILD)/host/test_tools $(BUILD)/host/rmk
	./$(BUILD)/host/test_tools

# Every loop in kernel/ and arena/ states its bound (docs/bounds.md).
bounds:
	@bash scripts/check-loop-bounds.sh -q

# The whole suite; scripts/check-all.sh runs each part, keeps going after a
# failure, and sums the "N passed, N failed" lines into one total.
check:
	@bash scripts/check-all.sh

demo: $(BUILD)/host/rmk
	@bash scripts/demo.sh

clean:
	rm -rf $(BUILD)

include mk/targets.mk
include mk/bench.mk
include mk/fuzz.mk
