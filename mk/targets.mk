# mk/targets.mk - bare-metal targets of rmk (included by the top-level Makefile).
#
# Relies only on these variables from the including Makefile:
#   KERNEL_SRCS  kernel + arena C sources (freestanding)
#   TEST_SRCS    portable test sources (harness + suites + test_main.c)
#   INCLUDES     -I flags for kernel, arena, port, harness, config
#   KERNEL_WARN  warning flags for kernel code (-Werror included)
#   COMMON_FLAGS flags for every compile (-ffp-contract=off ...)
#   BUILD        build directory
#
# Rules (see docs/targets.md):
#   targets             $(BUILD)/<t>/tests.elf for the four targets
#   check-targets       run all four under QEMU (all run; fails at the end if any failed)
#   check-<t>           run one: check-cortex-m3 check-cortex-m4f check-cortex-m7 check-rv32imac
#   target-<t>          build one ELF
#   freestanding        prove the kernel links with nothing but itself (+ libgcc on soft float)
#   size                .text/.data/.bss of the kernel per target (-Os)
#   stack               worst-case stack per public function (cortex-m4f f16, cortex-m7 d32; -Os)
#   clean-targets       remove what these rules built

# Where this file's tree is: empty when included as mk/targets.mk from the
# repository root (the normal case), else an absolute path with a slash.
TGT_MKFILE := $(lastword $(MAKEFILE_LIST))
TGT_MKDIR := $(dir $(TGT_MKFILE))
TGT_ROOT := $(if $(filter mk/ ./mk/,$(TGT_MKDIR)),,$(abspath $(TGT_MKDIR)..)/)

TGT_NAMES := cortex-m3 cortex-m4f cortex-m7 rv32imac

TGT_ARM_PREFIX ?= arm-none-eabi-
TGT_RV_PREFIX ?= riscv64-unknown-elf-

# Sources, each once ($(sort) also drops duplicates such as tests/test_main.c
# matched both by name and by tests/test_*.c).
TGT_KSRCS = $(sort $(KERNEL_SRCS))
TGT_TSRCS = $(sort $(TEST_SRCS))

# ---- per-target configuration ----------------------------------------------
TGT_CM_SUPPORT := targets/cortex-m/startup.c port/cortex-m/rmk_port_cortexm.c
TGT_RV_SUPPORT := targets/riscv/start.S targets/riscv/trap.c port/riscv/rmk_port_riscv.c
TGT_COMMON_SUPPORT := targets/common/crt.c targets/common/semihost.c targets/common/target_main.c

TGT_CFG_F16 := -DRMK_CONFIG_HEADER='"rmk_config_f16.h"'
TGT_CFG_D32 := -DRMK_CONFIG_HEADER='"rmk_config_d32.h"'

TGT_PREFIX_cortex-m3 := $(TGT_ARM_PREFIX)
TGT_ARCH_cortex-m3 := -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
TGT_CONFIG_cortex-m3 := $(TGT_CFG_F16)
TGT_SOFTFP_cortex-m3 := soft
TGT_SUPPORT_cortex-m3 := $(TGT_CM_SUPPORT)

TGT_PREFIX_cortex-m4f := $(TGT_ARM_PREFIX)
TGT_ARCH_cortex-m4f := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
TGT_CONFIG_cortex-m4f := $(TGT_CFG_F16)
TGT_SOFTFP_cortex-m4f := hard
TGT_SUPPORT_cortex-m4f := $(TGT_CM_SUPPORT)

TGT_PREFIX_cortex-m7 := $(TGT_ARM_PREFIX)
TGT_ARCH_cortex-m7 := -mcpu=cortex-m7 -mthumb -mfloat-abi=hard -mfpu=fpv5-d16
TGT_CONFIG_cortex-m7 := $(TGT_CFG_D32)
TGT_SOFTFP_cortex-m7 := hard
TGT_SUPPORT_cortex-m7 := $(TGT_CM_SUPPORT)

TGT_PREFIX_rv32imac := $(TGT_RV_PREFIX)
TGT_ARCH_rv32imac := -march=rv32imac -mabi=ilp32 -mcmodel=medany
TGT_CONFIG_rv32imac := $(TGT_CFG_F16)
TGT_SOFTFP_rv32imac := soft
TGT_SUPPORT_rv32imac := $(TGT_RV_SUPPORT)

# ---- flags -------------------------------------------------------------------
# Test ELFs: -O2 -g; kernel sources also get KERNEL_WARN.
TGT_ELF_CFLAGS = -ffreestanding -fno-builtin -O2 -g $(COMMON_FLAGS) \
                 -ffunction-sections -fdata-sections $(INCLUDES)
TGT_TEST_WARN := -std=c99 -Wall -Wextra
TGT_SUPPORT_INC = -I$(TGT_ROOT)targets/common
# freestanding / size / stack: the kernel alone, -Os.
TGT_OS_CFLAGS = -ffreestanding -nostdlib -fno-builtin -Os $(KERNEL_WARN) $(COMMON_FLAGS) $(INCLUDES)
TGT_LDFLAGS := -nostdlib -Wl,--gc-sections -Wl,--no-warn-rwx-segments

# ---- helpers -----------------------------------------------------------------
# $(call tgt_obj,<target>,<subdir>,<sources>): object paths under $(BUILD)/<target>/<subdir>/;
# an absolute source path /x/y.c maps to _abs/x/y.o.
tgt_obj = $(addprefix $(BUILD)/$(1)/$(2)/,$(addsuffix .o,$(basename \
          $(patsubst /%,_abs/%,$(if $(TGT_ROOT),$(patsubst $(TGT_ROOT)%,%,$(3)),$(3))))))

# $(call tgt_compile,<target>,<object>,<source>,<extra flags>)
define tgt_compile
$(2): $(3) $(TGT_MKFILE) | tgt-tools
	@mkdir -p $$(@D)
	$$(TGT_PREFIX_$(1))gcc $$(TGT_ARCH_$(1)) $$(TGT_CONFIG_$(1)) $(4) -MMD -MP -c $$< -o $$@
TGT_ALL_OBJS += $(2)
endef

# $(call tgt_rules,<target>)
define tgt_rules
TGT_KOBJS_$(1) := $$(call tgt_obj,$(1),obj,$$(TGT_KSRCS))
TGT_TOBJS_$(1) := $$(call tgt_obj,$(1),obj,$$(TGT_TSRCS))
TGT_SSRCS_$(1) := $$(addprefix $$(TGT_ROOT),$$(TGT_SUPPORT_$(1)) $$(TGT_COMMON_SUPPORT))
TGT_SOBJS_$(1) := $$(call tgt_obj,$(1),obj,$$(TGT_SSRCS_$(1)))
TGT_OSOBJS_$(1) := $$(call tgt_obj,$(1),os,$$(TGT_KSRCS))

$$(foreach s,$$(TGT_KSRCS),$$(eval $$(call tgt_compile,$(1),$$(call tgt_obj,$(1),obj,$$(s)),$$(s),$$$$(TGT_ELF_CFLAGS) $$$$(KERNEL_WARN))))
$$(foreach s,$$(TGT_TSRCS),$$(eval $$(call tgt_compile,$(1),$$(call tgt_obj,$(1),obj,$$(s)),$$(s),$$$$(TGT_ELF_CFLAGS) $$$$(TGT_TEST_WARN))))
$$(foreach s,$$(filter %.c,$$(TGT_SSRCS_$(1))),$$(eval $$(call tgt_compile,$(1),$$(call tgt_obj,$(1),obj,$$(s)),$$(s),$$$$(TGT_ELF_CFLAGS) $$$$(KERNEL_WARN) $$$$(TGT_SUPPORT_INC))))
$$(foreach s,$$(filter %.S,$$(TGT_SSRCS_$(1))),$$(eval $$(call tgt_compile,$(1),$$(call tgt_obj,$(1),obj,$$(s)),$$(s),-g $$$$(TGT_SUPPORT_INC))))
$$(foreach s,$$(TGT_KSRCS),$$(eval $$(call tgt_compile,$(1),$$(call tgt_obj,$(1),os,$$(s)),$$(s),$$$$(TGT_OS_CFLAGS))))

$(BUILD)/$(1)/tests.elf: $$(TGT_SOBJS_$(1)) $$(TGT_KOBJS_$(1)) $$(TGT_TOBJS_$(1)) \
                         $(TGT_ROOT)linker/$(1).ld $(wildcard $(TGT_ROOT)linker/*-common.ld)
	$$(TGT_PREFIX_$(1))gcc $$(TGT_ARCH_$(1)) $$(TGT_LDFLAGS) -T $(TGT_ROOT)linker/$(1).ld \
	    -L$(TGT_ROOT)linker -Wl,-Map=$(BUILD)/$(1)/tests.map -o $$@ \
	    $$(TGT_SOBJS_$(1)) $$(TGT_KOBJS_$(1)) $$(TGT_TOBJS_$(1)) -lgcc

# The kernel as one relocatable object (-Os), for size.
$(BUILD)/$(1)/kernel-Os.o: $$(TGT_OSOBJS_$(1))
	$$(TGT_PREFIX_$(1))gcc $$(TGT_ARCH_$(1)) -nostdlib -r -o $$@ $$^

.PHONY: target-$(1) check-$(1)
target-$(1): $(BUILD)/$(1)/tests.elf

check-$(1): $(BUILD)/$(1)/tests.elf | tgt-tools
	@$(TGT_ROOT)scripts/run-qemu.sh $(1) $(BUILD)/$(1)/tests.elf $(BUILD)/$(1)/tests.log
endef

$(foreach t,$(TGT_NAMES),$(eval $(call tgt_rules,$(t))))

# ---- rules -------------------------------------------------------------------
.PHONY: targets check-targets freestanding size stack tgt-tools clean-targets

# Installs missing cross tools (quiet when all are there); runs once per make.
tgt-tools:
	@$(TGT_ROOT)scripts/ensure-tools.sh

targets: $(foreach t,$(TGT_NAMES),$(BUILD)/$(t)/tests.elf)

# Every target runs even when an earlier one fails; the failures are listed
# and make the rule fail at the end.
check-targets: $(foreach t,$(TGT_NAMES),$(BUILD)/$(t)/tests.elf) | tgt-tools
	@failed=""; \
	for t in $(TGT_NAMES); do \
	    $(TGT_ROOT)scripts/run-qemu.sh $$t $(BUILD)/$$t/tests.elf $(BUILD)/$$t/tests.log \
	        || failed="$$failed $$t"; \
	done; \
	if [ -n "$$failed" ]; then echo "check-targets: FAILED:$$failed"; exit 1; fi; \
	echo "check-targets: all $(words $(TGT_NAMES)) targets passed"

# The kernel compiled alone for cortex-m4f, cortex-m3 and rv32imac must need
# no symbol from outside itself but the port hooks (and, on soft float,
# libgcc's arithmetic helpers). See scripts/check-freestanding.sh.
TGT_FREESTANDING := cortex-m4f cortex-m3 cortex-m7 rv32imac
freestanding: $(foreach t,$(TGT_FREESTANDING),$(TGT_OSOBJS_$(t))) | tgt-tools
	@$(if $(strip $(TGT_KSRCS)),,echo "freestanding: KERNEL_SRCS is empty"; exit 1;) \
	failed=""; \
	$(foreach t,$(TGT_FREESTANDING),$(TGT_ROOT)scripts/check-freestanding.sh $(t) \
	    $(TGT_PREFIX_$(t))nm $(TGT_SOFTFP_$(t)) $(TGT_OSOBJS_$(t)) || failed="$$failed $(t)";) \
	if [ -n "$$failed" ]; then echo "freestanding: FAILED:$$failed"; exit 1; fi

# text = .text + .rodata (Berkeley size format) of `ld -r` of the -Os kernel.
size: $(foreach t,$(TGT_NAMES),$(BUILD)/$(t)/kernel-Os.o)
	@printf '%-12s %10s %10s %10s %10s\n' target text data bss total; \
	$(foreach t,$(TGT_NAMES),$(TGT_PREFIX_$(t))size $(BUILD)/$(t)/kernel-Os.o | \
	    awk -v t=$(t) 'NR == 2 { printf "%-12s %10d %10d %10d %10d\n", t, $$1, $$2, $$3, $$1 + $$2 + $$3 }';) \
	echo "(kernel + arena only, -Os, $(words $(TGT_KSRCS)) sources; text includes .rodata)"

# Worst-case stack per public function, from GCC's call graphs (-Os): the
# float configuration on cortex-m4f against RMK_STACK_BUDGET (2048), the
# double one on cortex-m7 against RMK_STACK_BUDGET_D32 (3072: its reals are
# 8 bytes; docs/footprint.md).
RMK_STACK_BUDGET_D32 ?= 3072
TGT_STACK_OBJS := $(call tgt_obj,stack,cortex-m4f,$(TGT_KSRCS))
TGT_STACK_OBJS_D32 := $(call tgt_obj,stack,cortex-m7,$(TGT_KSRCS))
$(foreach s,$(TGT_KSRCS),$(eval $(call tgt_compile,cortex-m4f,$(call tgt_obj,stack,cortex-m4f,$(s)),$(s),$$(TGT_OS_CFLAGS) -fstack-usage -fcallgraph-info=su)))
$(foreach s,$(TGT_KSRCS),$(eval $(call tgt_compile,cortex-m7,$(call tgt_obj,stack,cortex-m7,$(s)),$(s),$$(TGT_OS_CFLAGS) -fstack-usage -fcallgraph-info=su)))
stack: $(TGT_STACK_OBJS) $(TGT_STACK_OBJS_D32)
	@python3 $(TGT_ROOT)scripts/stack-report.py --target cortex-m4f $(TGT_STACK_OBJS:.o=.ci)
	@RMK_STACK_BUDGET=$(RMK_STACK_BUDGET_D32) python3 $(TGT_ROOT)scripts/stack-report.py --target cortex-m7 $(TGT_STACK_OBJS_D32:.o=.ci)

clean-targets:
	rm -rf $(foreach t,$(TGT_NAMES),$(BUILD)/$(t)) $(BUILD)/stack

-include $(TGT_ALL_OBJS:.o=.d)
