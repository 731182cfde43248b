/* interrupt.c - storage for the interrupt flag (see interrupt.h). */
#include "config.h"

#include "base/interrupt.h"

volatile sig_atomic_t core_interrupt = 0;
