/* interrupt.h - the flag a front end sets on Ctrl-C, SIGTERM and SIGHUP (src/ui/repl.c);
 * long computations check it at safe points and stop with an error "interrupted" (the
 * linear sim's loop, every step of the nonlinear integration through num/ode.h's cancel
 * pointer, each point of a sweep and so of a grid's rows, the time plots' data, the wait
 * for gnuplot, save's wait for its folder's lock), and command lines and scripts stop
 * after a command that saw it (src/cmd). Never set by the engine itself. */
#ifndef SPLANE_BASE_INTERRUPT_H
#define SPLANE_BASE_INTERRUPT_H

#include <signal.h>

extern volatile sig_atomic_t core_interrupt;

#endif
