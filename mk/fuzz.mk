# mk/fuzz.mk - libFuzzer targets (fuzz/, docs/fuzzing.md). Included by the
# top-level Makefile; needs clang with libFuzzer (clang 14 on Debian 12).
#
#   make fuzz         build every fuzzer into build/fuzz/ and run each one for
#                     FUZZ_SECONDS (default 60) on its seed corpus
#                     fuzz/corpus/NAME/; new inputs go to build/fuzz/corpus/NAME/,
#                     crashes to build/fuzz/artifacts/NAME/
#   make fuzz-check   build them and run a short fixed-seed pass of each
#                     (fuzz/fuzz-check.sh); ends with "N passed, N failed"
#   make fuzz-build   only build
#
# The kernel, arena and tool sources are compiled into each fuzzer (objects
# per configuration under build/fuzz/obj/CFG/), with the fuzzer flags.

FUZZ_CC ?= clang
FUZZ_SECONDS ?= 60
FUZZ_DIR := $(BUILD)/fuzz
FUZZ_FLAGS := -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
              -ffp-contract=off -fno-omit-frame-pointer
FUZZ_INCLUDES := -Ikernel -Iarena -Iport -Iconfig -Itools -Itests/harness -Ifuzz
FUZZ_STD := -std=c99 -D_POSIX_C_SOURCE=200809L

# NAME -> source and configuration. The readers run in the tool's
# configuration (double / uint32); import and ops in both tested ones.
FUZZERS := msh medit import_f16 import_d32 ops_f16 ops_d32
fuzz_src_msh := fuzz/fuzz_msh.c
fuzz_src_medit := fuzz/fuzz_medit.c
fuzz_src_import_f16 := fuzz/fuzz_import.c
fuzz_src_import_d32 := fuzz/fuzz_import.c
fuzz_src_ops_f16 := fuzz/fuzz_ops.c
fuzz_src_ops_d32 := fuzz/fuzz_ops.c
fuzz_cfg_msh := d32
fuzz_cfg_medit := d32
fuzz_cfg_import_f16 := f16
fuzz_cfg_import_d32 := d32
fuzz_cfg_ops_f16 := f16
fuzz_cfg_ops_d32 := d32
# Seed corpus directory of each fuzzer.
fuzz_corpus_msh := msh
fuzz_corpus_medit := medit
fuzz_corpus_import_f16 := import
fuzz_corpus_import_d32 := import
fuzz_corpus_ops_f16 := ops
fuzz_corpus_ops_d32 := ops

FUZZ_KERNEL_SRCS := $(sort $(wildcard kernel/*.c)) arena/rmk_arena.c port/host/rmk_port_host.c
FUZZ_TOOL_SRCS := tools/meshio.c tools/meshio_fmt.c tools/meshio_lex.c tools/meshio_msh.c tools/meshio_medit.c \
                  tools/meshio_vtk.c tools/meshio_svg.c tools/kmesh.c
fuzz_objs = $(patsubst %.c,$(FUZZ_DIR)/obj/$(1)/%.o,$(2))
FUZZ_BINS := $(addprefix $(FUZZ_DIR)/fuzz_,$(FUZZERS))

.PHONY: fuzz fuzz-build fuzz-check

# $(1) = configuration
define fuzz_cfg_rules
$(FUZZ_DIR)/obj/$(1)/%.o: %.c
	@mkdir -p $$(dir $$@)
	$$(FUZZ_CC) $$(FUZZ_FLAGS) $$(FUZZ_STD) $$(cfg_flags_$(1)) $$(FUZZ_INCLUDES) -MMD -MP -c $$< -o $$@
-include $$(patsubst %.c,$(FUZZ_DIR)/obj/$(1)/%.d,$$(FUZZ_KERNEL_SRCS) $$(FUZZ_TOOL_SRCS) fuzz/fuzz_msh.c fuzz/fuzz_medit.c fuzz/fuzz_import.c fuzz/fuzz_ops.c)
endef
$(foreach c,f16 d32,$(eval $(call fuzz_cfg_rules,$(c))))

# $(1) = fuzzer name
define fuzz_bin_rule
$(FUZZ_DIR)/fuzz_$(1): $(call fuzz_objs,$(fuzz_cfg_$(1)),$(fuzz_src_$(1)) $(FUZZ_KERNEL_SRCS) \
    $(if $(filter msh medit,$(1)),$(FUZZ_TOOL_SRCS)))
	$$(FUZZ_CC) $$(FUZZ_FLAGS) $$^ -lm -o $$@
endef
$(foreach f,$(FUZZERS),$(eval $(call fuzz_bin_rule,$(f))))

fuzz-build: $(FUZZ_BINS)

# Every fuzzer runs even when one finds a crash; the target fails at the end.
fuzz: $(FUZZ_BINS)
	@failed=""; \
	$(foreach f,$(FUZZERS),mkdir -p $(FUZZ_DIR)/corpus/$(f) $(FUZZ_DIR)/artifacts/$(f); \
	  echo "== fuzz_$(f) for $(FUZZ_SECONDS) s"; \
	  ./$(FUZZ_DIR)/fuzz_$(f) -max_total_time=$(FUZZ_SECONDS) -timeout=10 -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_DIR)/artifacts/$(f)/ $(FUZZ_DIR)/corpus/$(f) \
	    fuzz/corpus/$(fuzz_corpus_$(f)) || failed="$$failed $(f)";) \
	if [ -n "$$failed" ]; then echo "fuzz: crashes in:$$failed (see $(FUZZ_DIR)/artifacts/)"; exit 1; fi

fuzz-check: $(FUZZ_BINS)
	@FUZZ_DIR=$(FUZZ_DIR) bash fuzz/fuzz-check.sh \
	  $(foreach f,$(FUZZERS),$(f):$(fuzz_corpus_$(f)))
