/* repl.h - the interactive prompt over GNU readline, and what the prompt, the screen and
 * main share: the signals, the end of a session its user did not quit, the recovery file. */
#ifndef SPLANE_UI_REPL_H
#define SPLANE_UI_REPL_H

#include "cmd/session.h"
#include "io/out.h"

/* Reads and runs commands until quit or end of input; returns the last failure's status
 * (interactive failures do not end the session), or ui_end's status when the terminal went
 * away or a SIGTERM or SIGHUP came. */
int repl_run(struct session *s, struct out *o);

/* Installs the handlers, once, before anything runs: SIGINT sets the interrupt flag
 * (base/interrupt.h); SIGTERM and SIGHUP set it too and ask the session to end
 * (ui_end_signal). A signal ignored when splane started (nohup, a background job) stays
 * ignored. The handlers only set flags; without SA_RESTART, so blocking reads return. */
void ui_signals_init(void);

/* The SIGTERM or SIGHUP received, or 0. */
int ui_end_signal(void);

/* Whether Ctrl-C came since the last call (clears it and the interrupt flag). */
int ui_take_interrupt(void);

/* Waits until fd has input or a signal of ui_signals_init arrives (no race with a signal
 * that arrives just before the wait). 1: something to read; 0: a signal came (or had come
 * and was not taken yet); -1: the terminal hung up (it went away). */
int ui_wait_input(int fd);

/* Writes the session's unsaved edits, as a vehicle file, atomically to FILE.splane-recover
 * beside the vehicle file, else in the current folder, else in $XDG_STATE_HOME/splane;
 * where that name is taken (another session's recovery, or an older one), the first free
 * one of FILE.splane-recover.2 ... .99. Never replaces a file but the one this process
 * wrote before (a second call replaces that). Returns the allocated path written, or NULL
 * with *err allocated. */
char *ui_recover(const struct session *s, char **err);

/* Ends an interactive session that its user did not quit; why names the cause ("the terminal
 * went away", "SIGTERM"). Unsaved edits go to a recovery file (ui_recover) and stderr says
 * where, or why they could not be kept. Returns the exit status: 1 with unsaved edits, else
 * 0. ui_ended tells whether it was called. */
int ui_end(const struct session *s, const char *why);
int ui_ended(void);

/* The name of a signal of ui_signals_init ("SIGTERM"). */
const char *ui_signal_name(int sig);

#endif
