# Build the embedding example against a generated model directory.
#   make                       # uses ../../generated/smallsat_mw (flexmex generate)
#   make MODEL_DIR=/path/to/generated/smallsat_mw BUILD=/tmp/embed-build
MODEL_DIR ?= ../../generated/smallsat_mw
BUILD ?= .
CC ?= cc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -Wpedantic
LDLIBS ?= -lm

EXE := $(BUILD)/embed

.PHONY: all run clean
all: $(EXE)

$(EXE): main.c $(MODEL_DIR)/smallsat_mw.c $(MODEL_DIR)/smallsat_mw.h
	$(CC) $(CFLAGS) -I$(MODEL_DIR) -o $@ main.c $(MODEL_DIR)/smallsat_mw.c $(LDLIBS)

run: $(EXE)
	$(EXE)

clean:
	rm -f $(EXE)
