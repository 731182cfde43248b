/* session.h - the state commands act on: the loaded vehicle and everything computed from
 * it. A command either replaces this state whole or leaves it untouched. */
#ifndef SPLANE_CMD_SESSION_H
#define SPLANE_CMD_SESSION_H

#include "core/analysis.h"
#include "core/vehicle.h"
#include "io/vehfile.h"

#include <stdio.h>

struct strbuf;
struct session_log;

/* One parameter changed by an edit. */
struct edit_change {
    int id;                        /* enum param_id */
    unsigned char old_set, new_set; /* isset before and after */
    double old_val, new_val;        /* values before and after */
};

/* One undoable edit: every parameter it changed. */
struct edit {
    int n;
    struct edit_change *ch; /* owned */
};

#define SESSION_MAX_UNDO 1000 /* edits undo keeps; older ones are dropped (and said so) */
#define SESSION_PLOT_W 1000 /* default plot size, pixels */
#define SESSION_PLOT_H 750

struct session {
    struct vehicle *veh;      /* loaded vehicle, or NULL */
    struct analysis *an;      /* its analysis (valid when veh is set) */
    struct analysis *spare;   /* buffer the next analysis is built in */
    struct analysis *an_pair; /* the one allocation an, spare and before point into (see
                               * session_new) */
    struct analysis *before;  /* the analysis before the last edit (plot splane's hollow
                               * markers), valid when has_before */
    int has_before;           /* set by an edit (set, reset, undo, redo), cleared by load */
    struct vehicle *before_veh; /* the vehicle before the last adopt (before's vehicle after
                               * an edit, to complete it: analysis_complete), or NULL */
    int lin_named;            /* a command named full12, lon6 or lat6: edits' reports follow
                               * the linearized models from then on (cmd_edit.c commit) */
    unsigned long generation; /* bumped on every change, for observers */
    int quit;                 /* set by 'quit' */
    int keep_going;           /* -k: a failed command does not end its line or script */
    char *outdir;             /* where plots and exports go, NULL: current directory */
    struct gp *gp;            /* the gnuplot child (plot/gnuplot.h), started on first use */
    int plot_dryrun;          /* 'set plot.dryrun on': write FILE.gp instead of rendering */
    int report_approx;        /* 'set report.approx on': edit reports show the approximations */
    int plot_width;           /* pixels of a PNG/SVG plot (SESSION_PLOT_W/H by default) */
    int plot_height;
    int interactive;          /* a person at a terminal (plots without a file go there) */
    /* set together with veh by 'load' (never one without the others): */
    struct vehicle *orig;     /* the vehicle as loaded (diff, reset, save), or NULL */
    struct vehicle *base;     /* the vehicle as last loaded or saved, with its file lines */
    char *base_text;          /* that file's text, for save with the same layout */
    char *save_path;          /* where 'save' without FILE writes (the loaded file) */
    struct vehfile_ident file_id; /* save_path as last loaded or saved (changes elsewhere) */
    struct session_log *log;  /* the undo log, private to session.c: read and changed only
                               * through the session_edit_* and session_undo_* functions */
    FILE *record;             /* 'record FILE': the journal being written, or NULL */
    char *record_path;
    int source_depth;         /* nesting of 'source' */
    struct strbuf *record_held; /* inside 'source' while recording: its journal lines, held
                                 * until it ends (cmd_journal.c), or NULL */
    int want_tui;             /* 'tui' asked the front end for the screen */
    /* asks the person at the front end a yes/no question (text ending in "[y/N] "): 1 yes,
     * 0 no, -1 the session must end (the front end then ends it); NULL when no one can be
     * asked (scripts, -c): set by the front ends (ui/repl.c for the prompt) */
    int (*confirm)(struct session *s, const char *question);
};

/* Makes (base, text, path) the file the session's vehicle was last loaded from or saved
 * to, taking ownership and freeing the previous ones. */
void session_set_file(struct session *s, struct vehicle *base, char *text, char *path);

/* Forgets the undo log (after a load): nothing to undo or redo, and the vehicle is as
 * last loaded or saved. */
void session_clear_edits(struct session *s);

/* Makes room in the undo log for one more edit, so that session_edit_push cannot fail
 * (a command reserves before it changes anything). Returns 0, or -1 when out of memory
 * (the log as it was). */
int session_edit_reserve(struct session *s);

/* Records e as the newest edit (after session_edit_reserve), taking ownership of e->ch:
 * what could be redone is dropped, and when the log holds SESSION_MAX_UNDO edits the
 * oldest goes (session_undo_dropped counts it). Cannot fail. */
void session_edit_push(struct session *s, const struct edit *e);

/* The edit 'undo' would take back, or NULL when there is none; it stays the session's. */
const struct edit *session_undo_next(const struct session *s);
/* The edit 'redo' would make again, or NULL when there is none. */
const struct edit *session_redo_next(const struct session *s);

/* Moves the log's position one edit back (after session_undo_next's edit was undone) or
 * forward (after session_redo_next's was redone); nothing when there is no such edit. */
void session_undo_step(struct session *s);
void session_redo_step(struct session *s);

/* How many edits 'undo' can take back, and how many 'redo' can make again. */
int session_undo_count(const struct session *s);
int session_redo_count(const struct session *s);

/* How many edits were dropped from the front of the log (SESSION_MAX_UNDO) since the
 * load. */
long session_undo_dropped(const struct session *s);

/* Records that the vehicle as it is now was saved (session_dirty is 0 until the next
 * edit, undo or redo). */
void session_mark_saved(struct session *s);

/* Whether the vehicle differs from what was last loaded or saved. */
int session_dirty(const struct session *s);

/* A new session with nothing loaded; NULL when out of memory. */
struct session *session_new(void);
void session_free(struct session *s);

/* Makes v the session's vehicle if its analysis builds: on success the session owns v and
 * the old vehicle is freed; on failure returns -1 with *err allocated, frees v and leaves
 * the session exactly as it was. */
int session_replace(struct session *s, struct vehicle *v, char **err);
/* The second half of session_replace, for a command that builds v's analysis into s->spare
 * itself (analysis_build) and then checks what it needs: v and that analysis become the
 * session's (cannot fail). */
void session_adopt(struct session *s, struct vehicle *v);
/* session_adopt for an edit (set, reset, undo, redo): the analysis v's replaces is kept as
 * the one before the edit (s->before, has_before: plot splane's hollow markers). */
void session_adopt_edit(struct session *s, struct vehicle *v);

/* Completes the session's analysis (analysis_complete: the linearized models an edit
 * left to be built on first use). A cache filled: the session shows nothing new, so a
 * const session may be given (completion). Returns 0 (also with no vehicle), or -1 with
 * *err allocated (out of memory). */
int session_lin_ready(const struct session *s, char **err);

#endif
