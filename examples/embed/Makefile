# Build the embedding example against any generated model directory.
#   make                              # ../../generated/smallsat_mw
#   make MODEL=hubble                 # ../../generated/hubble
#   make MODEL_DIR=/path/to/generated/smallsat_cmg BUILD=/tmp/embed-build   (MODEL from the directory name)
#   make run MODEL=hubble             # build and run (exit 1 if the momentum drift exceeds the bound)
MODEL_DIR ?= ../../generated/$(MODEL)
MODEL ?= $(if $(MODEL_DIR),$(notdir $(patsubst %/,%,$(MODEL_DIR))),smallsat_mw)
ifeq ($(MODEL),)
MODEL := smallsat_mw
endif
MODEL_UPPER := $(shell echo '$(MODEL)' | tr a-z A-Z)
BUILD ?= .
CC ?= cc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -Wpedantic
LDLIBS ?= -lm

EXE := $(BUILD)/embed

.PHONY: all run clean
all: $(EXE)

$(EXE): main.c $(MODEL_DIR)/$(MODEL).c $(MODEL_DIR)/$(MODEL).h
	$(CC) $(CFLAGS) -I$(MODEL_DIR) -DMODEL=$(MODEL) -DMODEL_UPPER=$(MODEL_UPPER) '-DMODEL_HEADER="$(MODEL).h"' \
	    -o $@ main.c $(MODEL_DIR)/$(MODEL).c $(LDLIBS)

run: $(EXE)
	$(EXE)

clean:
	rm -f $(EXE)
