# Bare-metal test programs for QEMU Cortex-M4F boards.  Normally driven by scripts/firmware-test.
#
#   make [BOARDS="netduinoplus2 mps2-an386"] [PROGRAMS="demo"] \
#        [RUST_PROGRAMS="bench_x"] [RUST_LIB=/abs/path/libgvf_dcf.a] [INCLUDE="/abs/include ..."]
#
# RUST_LIB defaults to <repo>/target/thumbv7em-none-eabihf/release/libgvf_dcf.a (what
# scripts/build-thumbv7em makes) and INCLUDE to <repo>/include (for gvf_dcf.h).
#
# Each program NAME is NAME.c in this folder (plus optional NAME_SRCS = more .c files), linked
# with common/ into $(BUILD)/BOARD/NAME.elf with a link map $(BUILD)/BOARD/NAME.map.
# PROGRAMS are plain C; RUST_PROGRAMS additionally link $(RUST_LIB), placed AFTER -lm -lc -lgcc
# so that C code resolves memcpy, the math API and __aeabi_* against newlib/libgcc, not against
# the weak copies inside the Rust staticlib.
# Relative paths given to RUST_LIB / INCLUDE are taken relative to this folder.
#
#   make all          build every program for every board
#   make print-elfs   one line per ELF: BOARD PROGRAM PATH
#   make clean

BOARDS        ?= netduinoplus2 mps2-an386
PROGRAMS      ?= demo
RUST_PROGRAMS ?= api_test closed_loop golden_ticks bench_step bench_ellipse bench_wind link_circle link_glue
REPO          := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))../..)
RUST_LIB      ?= $(REPO)/target/thumbv7em-none-eabihf/release/libgvf_dcf.a
INCLUDE       ?= $(REPO)/include
BUILD         ?= build
EXTRA_CFLAGS  ?=
EXTRA_LDFLAGS ?=

CROSS   ?= arm-none-eabi-
CC      := $(CROSS)gcc
# hard: floats passed in FPU registers (RUST_LIB for thumbv7em-none-eabihf); softfp: in core
# registers, the FPU used inside functions (RUST_LIB for thumbv7em-none-eabi), as Paparazzi's
# USE_FPU=softfp boards (Apogee) build
FLOAT_ABI ?= hard
ARCH    := -mcpu=cortex-m4 -mthumb -mfloat-abi=$(FLOAT_ABI) -mfpu=fpv4-sp-d16
CFLAGS  := $(ARCH) -O2 -g -std=gnu11 -ffunction-sections -fdata-sections \
           -Wall -Wextra -Wno-unused-parameter -MMD -MP \
           -Icommon $(addprefix -I,$(INCLUDE)) -I$(REPO)/sim/model $(EXTRA_CFLAGS)
LDFLAGS := $(ARCH) -nostartfiles --specs=rdimon.specs -Lcommon -Wl,--gc-sections -Wl,-z,noexecstack \
           $(EXTRA_LDFLAGS)
LIBS    := -lm -lc -lgcc

COMMON_SRCS := common/startup.c common/fw.c

ifneq ($(strip $(RUST_PROGRAMS)),)
ifeq ($(wildcard $(RUST_LIB)),)
$(error RUST_PROGRAMS="$(RUST_PROGRAMS)" need $(RUST_LIB): run scripts/build-thumbv7em or set RUST_LIB=)
endif
endif

ALL_PROGRAMS := $(PROGRAMS) $(RUST_PROGRAMS)
ELFS := $(foreach b,$(BOARDS),$(foreach p,$(ALL_PROGRAMS),$(BUILD)/$(b)/$(p).elf))

.PHONY: all clean print-elfs
all: $(ELFS)

print-elfs:
	@$(foreach b,$(BOARDS),$(foreach p,$(ALL_PROGRAMS),echo "$(b) $(p) $(abspath $(BUILD)/$(b)/$(p).elf)";))

clean:
	rm -rf $(BUILD)

# $(1) = board
define BOARD_RULES
$(BUILD)/$(1)/%.o: %.c
	@mkdir -p $$(dir $$@)
	$$(CC) $$(CFLAGS) -DFW_BOARD='"$(1)"' -DFW_BOARD_$(subst -,_,$(1))=1 -c $$< -o $$@

$(BUILD)/$(1)/common/%.o: common/%.c
	@mkdir -p $$(dir $$@)
	$$(CC) $$(CFLAGS) -DFW_BOARD='"$(1)"' -DFW_BOARD_$(subst -,_,$(1))=1 -c $$< -o $$@
endef

# $(1) = board, $(2) = program, $(3) = extra link input (the Rust staticlib or empty)
define PROGRAM_RULES
$(BUILD)/$(1)/$(2).elf: $(addprefix $(BUILD)/$(1)/,$(patsubst %.c,%.o,$(2).c $($(2)_SRCS) $(COMMON_SRCS))) \
                        boards/$(1).ld common/sections.ld $(3)
	$$(CC) $$(LDFLAGS) -Tboards/$(1).ld -Wl,-Map=$(BUILD)/$(1)/$(2).map \
	    $$(filter %.o,$$^) $$(LIBS) $(3) $(if $(3),$$(LIBS)) -o $$@
endef

$(foreach b,$(BOARDS),$(eval $(call BOARD_RULES,$(b))))
$(foreach b,$(BOARDS),$(foreach p,$(PROGRAMS),$(eval $(call PROGRAM_RULES,$(b),$(p),))))
$(foreach b,$(BOARDS),$(foreach p,$(RUST_PROGRAMS),$(eval $(call PROGRAM_RULES,$(b),$(p),$(RUST_LIB)))))

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
