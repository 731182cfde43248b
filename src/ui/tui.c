/* tui.c - the ncurses screen. Left: the derivatives (j/k, Enter edits, +/- nudge); right:
 * each mode of the full models beside its approximations, changed cells highlighted;
 * bottom: an s-plane in text. Keys are bound to command strings run through the command
 * table, so every keystroke has a scriptable twin; key handlers return what to redraw. The
 * only file that knows curses. */
#include "config.h"

#include "ui/tui.h"
#include "cmd/cmd.h"
#include "cmd/complete.h"
#include "cmd/handlers.h"
#include "core/analysis_diff.h"
#include "base/interrupt.h"
#include "io/out.h"
#include "io/result.h"
#include "base/strbuf.h"
#include "ui/repl.h"

#include <ctype.h>
#include <curses.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* What a key does: run a command string (%p: the selected parameter, %v: the vehicle name),
 * or one of the screen's own actions. */
/* What a key does: run a command string (%p: the selected parameter, %v: the vehicle name),
 * or one of the screen's own actions. */
enum tui_action {
    TA_CMD, TA_UP, TA_DOWN, TA_EDIT, TA_COLON, TA_HELP, TA_QUIT, TA_REDRAW, TA_CMP_DOWN,
    TA_CMP_UP
};

struct tui_key {
    int key;             /* curses key code */
    const char *name;    /* how the help screen shows it */
    enum tui_action act; /* what it does */
    const char *cmd;     /* TA_CMD: the command string */
    const char *help;    /* one line for the help screen */
};

/* The one key table: the help screen is generated from it. */
static const struct tui_key KEYS[] = {
    {'k', "k, Up", TA_UP, NULL, "previous parameter"},
    {KEY_UP, NULL, TA_UP, NULL, NULL},
    {'j', "j, Down", TA_DOWN, NULL, "next parameter"},
    {KEY_DOWN, NULL, TA_DOWN, NULL, NULL},
    {'\n', "Enter", TA_EDIT, NULL, "edit the value (same checks as 'set')"},
    {KEY_ENTER, NULL, TA_EDIT, NULL, NULL},
    {'+', "+", TA_CMD, "set %p *= 1.01", "nudge the value by +1 %"},
    {'-', "-", TA_CMD, "set %p *= 0.99", "nudge the value by -1 %"},
    {'>', ">", TA_CMD, "set %p *= 1.1", "nudge the value by +10 %"},
    {'<', "<", TA_CMD, "set %p *= 0.9", "nudge the value by -10 %"},
    {'u', "u", TA_CMD, "undo", "undo the last edit"},
    {'r', "r", TA_CMD, "redo", "redo"},
    {'R', "R", TA_CMD, "reset %p", "reset the parameter to its loaded value"},
    {'d', "d", TA_CMD, "diff", "what changed since the load"},
    {'S', "S", TA_CMD, "sens %f %m", "sensitivities of the comparison's top mode (J/K scroll)"},
    {'s', "s", TA_CMD, "save", "save the vehicle file"},
    {'p', "p", TA_CMD, "plot splane %v-splane.png; plot time initial lat beta=5deg %v-beta.png",
     "render the s-plane and a beta(0) = 5 deg response as PNGs"},
    {':', ":", TA_COLON, NULL, "command line (any command, TAB completes)"},
    {'?', "?", TA_HELP, NULL, "this help"},
    {'J', "J, PgDn", TA_CMP_DOWN, NULL, "scroll the comparison down a page"},
    {KEY_NPAGE, NULL, TA_CMP_DOWN, NULL, NULL},
    {'K', "K, PgUp", TA_CMP_UP, NULL, "scroll the comparison up a page"},
    {KEY_PPAGE, NULL, TA_CMP_UP, NULL, NULL},
    {12, "Ctrl-L", TA_REDRAW, NULL, "redraw"},
    {'q', "q", TA_QUIT, NULL, "quit (asks y/n about unsaved edits)"},
};
#define NKEYS ((int)(sizeof KEYS / sizeof KEYS[0]))

enum { CP_HI = 1, CP_FULL, CP_BAD, CP_TITLE };

/* The smallest terminal the screen is laid out for; below it a notice says so. */
#define TUI_MIN_W 80
#define TUI_MIN_H 24

/* What a key changed, so what must be drawn again: key handlers return these and draw()
 * redraws only those parts (the others stay as curses holds them). */
enum {
    RD_TITLE = 1,    /* the title bar (vehicle, [modified]) */
    RD_PARAMS = 2,   /* the parameter table */
    RD_COMPARE = 4,  /* the comparison table */
    RD_SPLANE = 8,   /* the s-plane */
    RD_STATUS = 16,  /* the bottom line */
    RD_LAYOUT = 32,  /* sizes or the analysis changed: lay out and draw everything */
    RD_CLEAR = 64,   /* Ctrl-L: repaint the terminal from scratch */
    RD_TOUCH = 128,  /* a popup closed: send all of the screen again, nothing recomputed */
    RD_ALL = RD_TITLE | RD_PARAMS | RD_COMPARE | RD_SPLANE | RD_STATUS | RD_LAYOUT
};

/* Columns of the comparison: mode, model, then these numbers (widths with their leading
 * spaces), and on a wide terminal the extra ones. */
#define CMP_FIXED (3 + 6 + 8 + 8 + 6) /* three spaces, zeta, wn, tau/T2, err% */
#define CMP_EXTRA (10 + 9 + 9 + 8)    /* re, im, period, wn err% */

/* One row of the comparison table, kept from one analysis to the next change: a mode of a
 * full model (approx = 0) or an approximation's root for that mode. */
struct tui_cmp {
    char mode[MODE_NAME_MAX];   /* the full model's mode */
    char model[MODEL_NAME_MAX]; /* the model of this row */
    struct mode_metrics m;      /* its root */
    double ez, ewn;             /* errors of zeta and wn (or the root), %; NAN: none */
    int approx;                 /* 1: an approximation's row */
    unsigned char hz, hwn;      /* zeta, wn moved with the last change (highlighted) */
    int level;                  /* a full model's mode: its MIL-F-8785C level (core/hq.h)
                                 * when the vehicle names its class and category; 0: none */
};

/* Where the panes go at the terminal's size (layout()). */
struct tui_layout {
    int cols, lines; /* the size it was made for */
    int small;  /* below TUI_MIN_W x TUI_MIN_H: only a notice is drawn */
    int pw;     /* columns of the parameter table (the rule is the next one) */
    int units;  /* the parameter table has a unit column */
    int mcol;   /* columns of the comparison's mode names (longer ones get a row) */
    int acol;   /* columns of its model names */
    int wide;   /* the comparison has the extra columns */
    int top_h;  /* rows of the two tables, headers included */
    int sp_h;   /* rows of the s-plane, its legend included */
};

struct tui {
    struct session *s;
    int sel;                /* selected parameter row */
    int top;                /* first parameter row shown */
    int cmp_top;            /* first comparison row shown (of vrow) */
    int cmp_page;           /* comparison rows on the page shown (set by draw_compare) */
    int color;              /* colours in use */
    char *status;           /* bottom line message, allocated (NULL: none) */
    const char *end_why;    /* set when the session must end: SIGTERM, SIGHUP, no terminal */
    struct analysis *prev;  /* the analysis before the last change, for highlights */
    struct analysis *snap;  /* scratch: the analysis before the running command */
    int have_prev;
    struct tui_cmp *cmp;    /* the comparison rows of s->an, allocated */
    int ncmp, cmp_cap;
    int *vrow;              /* rows as drawn: i is cmp[i], -1 - i the own row of its mode */
    int nv;
    unsigned long cmp_gen;  /* s->generation the rows were made for */
    int cmp_valid;          /* cmp holds that generation's rows */
    struct tui_layout L;
    unsigned long nbuild;   /* comparison rebuilds (SPLANE_TUI_STATS) */
    unsigned long ndraw[6]; /* draws of title, params, compare, s-plane, status, layout */
};

const char *tui_unavailable(void)
{
    if (!isatty(STDOUT_FILENO))
        return "the screen needs a terminal (stdout is not one)";
    if (!isatty(STDIN_FILENO))
        return "the screen needs a terminal (stdin is not one)";
    const char *t = getenv("TERM");
    if (!t || !*t || strcmp(t, "dumb") == 0)
        return "the screen needs a capable terminal (TERM is unset or dumb)";
    return NULL;
}

/* Sets the bottom line message (printf format); out of memory leaves it empty. */
static void status_set(struct tui *t, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void status_set(struct tui *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    free(t->status);
    if (vasprintf(&t->status, fmt, ap) < 0)
        t->status = NULL;
    va_end(ap);
}

/* Sets the bottom line message to the n bytes at text. */
static void status_setn(struct tui *t, const char *text, size_t n)
{
    free(t->status);
    t->status = strndup(text, n);
}

/* What tui_key returns for Ctrl-C (no curses key code is negative). */
#define TUI_CTRL_C (-2)

/* The next key for window w; TUI_CTRL_C for Ctrl-C; ERR when the screen must close, with
 * t->end_why set (SIGTERM, SIGHUP, the terminal gone). Waits in ui_wait_input, so that a
 * signal or a hung-up terminal is seen at once and nothing spins. */
static int tui_key(struct tui *t, WINDOW *w)
{
    int idle = 0; /* input said to be there that curses did not turn into a key */
    wtimeout(w, 0);
    for (;;) {
        if (ui_end_signal()) {
            t->end_why = ui_signal_name(ui_end_signal());
            return ERR;
        }
        if (ui_take_interrupt())
            return TUI_CTRL_C;
        int ch = wgetch(w);
        if (ch != ERR)
            return ch;
        int r = ui_wait_input(STDIN_FILENO);
        if (r < 0 || (r > 0 && ++idle > 1000)) {
            t->end_why = "the terminal went away";
            return ERR;
        }
    }
}

/* The parameters shown on the left: derivatives in use, then the flight condition. */
static int param_rows(const struct session *s, int *ids)
{
    int n = 0;
    if (!s->veh)
        return 0;
    for (int i = 0; i < P_COUNT; i++)
        if ((param_table[i].flags & PF_DERIV) && param_table[i].kind == PK_NUM &&
            vehicle_param_applies(s->veh, (enum param_id)i) &&
            strcmp(param_table[i].section, "hydrodynamic") != 0)
            ids[n++] = i;
    for (int i = 0; i < P_COUNT; i++) {
        const struct param *p = &param_table[i];
        if (!(p->flags & PF_DERIV) && p->kind == PK_NUM && s->veh->isset[i] &&
            vehicle_param_applies(s->veh, (enum param_id)i))
            ids[n++] = i;
    }
    /* underwater vehicles: their prime coefficients */
    if (vehicle_lat_source(s->veh) == AXIS_HYDRO)
        for (int i = 0; i < P_COUNT; i++)
            if (strcmp(param_table[i].section, "hydrodynamic") == 0 && (param_table[i].flags & PF_DERIV))
                ids[n++] = i;
    return n;
}

/* Draws what flags (RD_*) name (defined with the panes below). */
static void draw(struct tui *t, int flags);

/* The columns of text a popup shows without scrolling sideways (its frame and margins take
 * four): what commands run from the screen lay their output out to. */
static int popup_text_width(void)
{
    return COLS - 4 < 40 ? 40 : COLS - 4;
}

/* A popup over the screen with text, its title on the frame: j/k, the arrows, PgDn/PgUp
 * (space, b), g/G (Home/End) scroll it, h/l sideways; q or Esc closes it (other keys do
 * nothing). A resize draws the screen under it again and the popup at the new size; the
 * end of the session (t->end_why) closes it. Returns the redraw flags for the screen. */
static int popup(struct tui *t, const char *title, const char *text)
{
    /* the lines: start and length of each */
    int n = 0, cap = 0, wmax = 0;
    const char **ls = NULL;
    int *ll = NULL;
    for (const char *p = text;;) {
        const char *e = strchr(p, '\n');
        int l = e ? (int)(e - p) : (int)strlen(p);
        if (n == cap) {
            cap = cap ? 2 * cap : 64;
            const char **nls = realloc(ls, (size_t)cap * sizeof *ls);
            int *nll = nls ? realloc(ll, (size_t)cap * sizeof *ll) : NULL;
            if (nls)
                ls = nls;
            if (nll)
                ll = nll;
            if (!nls || !nll) {
                free(ls);
                free(ll);
                status_set(t, "out of memory");
                return RD_STATUS;
            }
        }
        ls[n] = p;
        ll[n++] = l;
        if (l > wmax)
            wmax = l;
        if (!e)
            break;
        p = e + 1;
    }
    int top = 0, left = 0, done = 0;
    while (!done) {
        int H = LINES, W = COLS;
        int h = n + 2 > H - 2 ? H - 2 : n + 2;
        int tw = (int)strlen(title) + 6;
        int w = (wmax > tw ? wmax : tw) + 4;
        if (w < 44)
            w = 44; /* room for the position and the keys on the frame */
        if (w > W)
            w = W; /* the whole width: nothing of the screen shows beside it */
        if (h < 3)
            h = 3;
        if (w < 8)
            w = 8;
        int body = h - 2, bw = w - 4;
        WINDOW *win = newwin(h, w, (H - h) / 2, (W - w) / 2);
        if (!win)
            break;
        keypad(win, TRUE);
        for (;;) {
            if (top > n - body)
                top = n - body > 0 ? n - body : 0;
            if (top < 0)
                top = 0;
            if (left > wmax - bw)
                left = wmax - bw > 0 ? wmax - bw : 0;
            werase(win);
            box(win, 0, 0);
            mvwaddnstr(win, 0, 2, " ", w - 4);
            waddnstr(win, title, w - 8 > 0 ? w - 8 : 0);
            waddstr(win, " ");
            for (int r = 0; r < body && top + r < n; r++)
                if (ll[top + r] > left)
                    mvwaddnstr(win, 1 + r, 2, ls[top + r] + left, ll[top + r] - left < bw ? ll[top + r] - left : bw);
            char foot[96];
            const char *side = wmax > bw ? "h/l  " : "";
            if (n > body)
                snprintf(foot, sizeof foot, " %d-%d of %d  j/k g/G  %sq closes ", top + 1,
                         top + body < n ? top + body : n, n, side);
            else
                snprintf(foot, sizeof foot, " %sq closes ", side);
            int fl = (int)strlen(foot);
            if (fl <= w - 2)
                mvwaddstr(win, h - 1, w - 1 - fl, foot);
            wrefresh(win);
            int ch = tui_key(t, win);
            if (ch == ERR || ch == 'q' || ch == 27 || ch == TUI_CTRL_C) {
                done = 1;
                break;
            }
            if (ch == KEY_RESIZE)
                break;
            if (ch == 'j' || ch == KEY_DOWN || ch == '\n')
                top++;
            else if (ch == 'k' || ch == KEY_UP)
                top--;
            else if (ch == KEY_NPAGE || ch == ' ' || ch == 'J' || ch == 6) /* Ctrl-F */
                top += body;
            else if (ch == KEY_PPAGE || ch == 'b' || ch == 'K' || ch == 2) /* Ctrl-B */
                top -= body;
            else if (ch == 'g' || ch == KEY_HOME)
                top = 0;
            else if (ch == 'G' || ch == KEY_END)
                top = n;
            else if (ch == 'l' || ch == KEY_RIGHT)
                left += 8;
            else if (ch == 'h' || ch == KEY_LEFT)
                left = left > 8 ? left - 8 : 0;
        }
        delwin(win);
        if (!done)
            draw(t, RD_ALL); /* the resized screen under the popup */
    }
    free(ls);
    free(ll);
    return RD_TOUCH | RD_STATUS;
}

/* Asks question on the bottom line and waits for a single key: y or Y is yes; n, N, Esc,
 * Enter or Ctrl-C is no; other keys are not an answer. A resize draws the screen again and
 * asks on; the end of the session (t->end_why) is no. Returns 1 for yes. */
static int ask_yn(struct tui *t, const char *question)
{
    for (;;) {
        move(LINES - 1, 0);
        clrtoeol();
        attron(A_BOLD);
        addnstr(question, COLS - 1);
        attroff(A_BOLD);
        refresh();
        int ch = tui_key(t, stdscr);
        if (ch == 'y' || ch == 'Y')
            return 1;
        if (ch == ERR || ch == 'n' || ch == 'N' || ch == 27 || ch == TUI_CTRL_C || ch == '\n' ||
            ch == '\r' || ch == KEY_ENTER)
            return 0;
        if (ch == KEY_RESIZE)
            draw(t, RD_ALL);
    }
}

/* The growing text of line_edit. */
struct tui_line {
    char *s;    /* text, NUL-terminated */
    size_t len; /* bytes before the NUL */
    size_t cap; /* bytes allocated */
};

/* Replaces the n bytes at pos of l by the m bytes at ins. 0, or -1 (l unchanged) when out of
 * memory. */
static int line_splice(struct tui_line *l, size_t pos, size_t n, const char *ins, size_t m)
{
    if (l->len - n + m + 1 > l->cap) {
        size_t cap = l->cap ? l->cap : 64;
        while (cap < l->len - n + m + 1)
            cap *= 2;
        char *p = realloc(l->s, cap);
        if (!p)
            return -1;
        if (!l->s)
            p[0] = 0;
        l->s = p;
        l->cap = cap;
    }
    memmove(l->s + pos + m, l->s + pos + n, l->len - pos - n + 1);
    memcpy(l->s + pos, ins, m);
    l->len = l->len - n + m;
    return 0;
}

/* TAB in line_edit: the word before pos completed through the command layer as far as the
 * candidates agree, and when several remain, they are listed on the status line (file names
 * from their last '/' on, as readline shows them). Moves *pos. */
static void line_complete(struct tui *t, struct tui_line *l, size_t *pos)
{
    size_t ws;
    char **c = cmd_complete(t->s, l->s, *pos, &ws);
    int n = 0;
    for (char **q = c; q && *q; q++)
        n++;
    if (n > 0 && ws <= *pos) {
        /* the longest common prefix of the candidates */
        size_t cl = strlen(c[0]);
        for (int i = 1; i < n; i++) {
            size_t k = 0;
            while (k < cl && c[i][k] == c[0][k])
                k++;
            cl = k;
        }
        int space = n == 1 && cl && c[0][cl - 1] != '/' && c[0][cl - 1] != '=';
        if (!line_splice(l, ws, *pos - ws, c[0], cl)) {
            *pos = ws + cl;
            if (space && !line_splice(l, *pos, 0, " ", 1))
                (*pos)++;
        }
        if (n > 1) {
            size_t off = 0;
            for (size_t k = 0; k < cl; k++)
                if (c[0][k] == '/')
                    off = k + 1;
            struct strbuf sb = {0};
            for (int i = 0; i < n; i++)
                sb_printf(&sb, "%s  ", c[i] + off);
            status_set(t, "%s", sb_str(&sb));
            sb_free(&sb);
            move(LINES - 2, 0);
            clrtoeol();
            addnstr(t->status ? t->status : "", COLS - 1);
        }
    }
    cmd_complete_free(c);
}

/* A one-line editor on the bottom row: returns an allocated line, or NULL when cancelled
 * (Esc, Ctrl-G, Ctrl-C) or when the session must end (t->end_why). TAB completes through
 * the command layer when complete is set. */
static char *line_edit(struct tui *t, const char *prompt, const char *init, int complete)
{
    struct tui_line l = {0};
    const char *i0 = init ? init : "";
    if (line_splice(&l, 0, 0, i0, strlen(i0)))
        return NULL;
    size_t pos = l.len;
    curs_set(1);
    for (;;) {
        int y = LINES - 1;
        move(y, 0);
        clrtoeol();
        attron(A_BOLD);
        addstr(prompt);
        attroff(A_BOLD);
        int px = (int)strlen(prompt);
        int room = COLS - px - 1;
        size_t off = room > 0 && pos > (size_t)room ? pos - (size_t)room : 0;
        addnstr(l.s + off, room);
        move(y, px + (int)(pos - off));
        refresh();
        int ch = tui_key(t, stdscr);
        if (ch == '\n' || ch == KEY_ENTER || ch == '\r') {
            curs_set(0);
            return l.s;
        }
        if (ch == ERR || ch == TUI_CTRL_C || ch == 27 || ch == 7) { /* Esc, Ctrl-G */
            curs_set(0);
            free(l.s);
            return NULL;
        }
        if (ch == KEY_RESIZE) {
            draw(t, RD_ALL); /* the line is drawn again at the new size */
        } else if ((ch == KEY_BACKSPACE || ch == 127 || ch == 8) && pos > 0) {
            line_splice(&l, pos - 1, 1, "", 0);
            pos--;
        } else if (ch == KEY_DC && pos < l.len) {
            line_splice(&l, pos, 1, "", 0);
        } else if (ch == KEY_LEFT && pos > 0) {
            pos--;
        } else if (ch == KEY_RIGHT && pos < l.len) {
            pos++;
        } else if (ch == KEY_HOME || ch == 1) {
            pos = 0;
        } else if (ch == KEY_END || ch == 5) {
            pos = l.len;
        } else if (ch == 21) { /* Ctrl-U */
            line_splice(&l, 0, pos, "", 0);
            pos = 0;
        } else if (ch == '\t' && complete) {
            line_complete(t, &l, &pos);
        } else if (ch >= 32 && ch < 256 && ch != 127) {
            char b = (char)ch;
            if (!line_splice(&l, pos, 0, &b, 1))
                pos++;
        }
    }
}

/* Runs a command line through the command table; its output goes to the status line, or to
 * a popup when it has several lines (show_popup). Returns the redraw flags: everything when
 * the command changed the session's analysis, else the title, the parameters and the
 * bottom line. */
static int run_command(struct tui *t, const char *line, int show_popup)
{
    struct out o;
    struct out_buffer b;
    out_init_buffer(&o, &b, 0);
    o.width = o.err_width = popup_text_width(); /* a popup shows it whole */
    int had = t->s->veh != NULL;
    if (had)
        memcpy(t->snap, t->s->an, sizeof *t->snap);
    unsigned long gen = t->s->generation;
    ui_take_interrupt(); /* an earlier Ctrl-C does not cancel this command */
    int rc = cmd_exec_line(t->s, line, "tui", &o);
    int cut = ui_take_interrupt(); /* Ctrl-C during the command cancelled it */
    const char *text = b.data ? b.data : "";
    int fl = RD_TITLE | RD_PARAMS | RD_STATUS;
    if (gen != t->s->generation) {
        /* highlight what this command changed */
        struct analysis *x = t->prev;
        t->prev = t->snap;
        t->snap = x;
        t->have_prev = had;
        fl |= RD_ALL;
    }
    /* trim the trailing newline, count lines */
    size_t len = strlen(text);
    while (len > 0 && text[len - 1] == '\n')
        len--;
    int lines = 0;
    for (size_t i = 0; i < len; i++)
        lines += text[i] == '\n';
    if ((show_popup || rc) && lines >= 1) { /* an error is read whole, in a popup */
        char *cp = strndup(text, len);
        if (cp) {
            if (fl & RD_LAYOUT)
                draw(t, fl); /* the popup over the changed screen */
            fl |= popup(t, rc ? "error" : line, cp);
            free(cp);
        }
        status_set(t, "%s", rc ? "command failed" : "");
    } else if (cut && !rc) {
        status_set(t, "interrupted");
    } else {
        /* the first line of the output (for an edit: "Nr = -0.4 1/s (was ...)") */
        const char *nl = memchr(text, '\n', len);
        status_setn(t, text, nl ? (size_t)(nl - text) : len);
    }
    out_buffer_free(&b);
    return fl;
}


/* The mode of the comparison's first row shown (the one S asks sens about) into *mode and
 * its full model into *full; "" when there are no rows. */
static void top_mode(const struct tui *t, const char **full, const char **mode)
{
    *full = *mode = "";
    if (!t->cmp_valid || t->cmp_top < 0 || t->cmp_top >= t->nv)
        return;
    int v = t->vrow[t->cmp_top];
    int i = v >= 0 ? v : -1 - v;
    *mode = t->cmp[i].mode;
    while (i > 0 && t->cmp[i].approx)
        i--;
    *full = t->cmp[i].model;
}

/* A key's command with %p (the selected parameter), %v (the vehicle name), %m and %f (the
 * comparison's top mode and its full model) put in, those reduced to file-name
 * characters; allocated, or NULL when out of memory. */
static char *expand(const struct tui *t, const char *cmd, const char *param)
{
    struct strbuf sb = {0};
    const char *full, *mode;
    top_mode(t, &full, &mode);
    for (const char *p = cmd; *p; p++) {
        if (p[0] == '%' && p[1] && strchr("pvmf", p[1])) {
            const char *r = p[1] == 'p'   ? param
                            : p[1] == 'm' ? mode
                            : p[1] == 'f' ? full
                                          : (t->s->veh ? t->s->veh->name : "splane");
            for (; *r; r++) {
                char ch = (isalnum((unsigned char)*r) || strchr("._-", *r)) ? *r : '_';
                sb_append(&sb, &ch, 1);
            }
            p++;
        } else {
            sb_append(&sb, p, 1);
        }
    }
    if (sb.oom) {
        sb_free(&sb);
        return NULL;
    }
    return sb.s ? sb.s : strdup(""); /* the buffer's text is the caller's now */
}


/* Whether a metric moved between the previous analysis and now (for highlighting). */
static int moved(const struct tui *t, const char *model, const char *mode, double now, int which)
{
    return t->have_prev && analysis_diff_metric_changed(t->prev, model, mode, now, which);
}

/* Appends a comparison row to t->cmp: of mode (its root full) of the full model, or (ca
 * set) of the approximation ca for that mode, with what the last change moved. Returns 0,
 * or -1 when out of memory. */
static int cmp_push(struct tui *t, const char *mode, const struct mode_metrics *full,
                    const char *model, const struct cmp_approx *ca)
{
    if (t->ncmp == t->cmp_cap) {
        int cap = t->cmp_cap ? 2 * t->cmp_cap : 64;
        struct tui_cmp *c = realloc(t->cmp, (size_t)cap * sizeof *c);
        int *v = c ? realloc(t->vrow, 2 * (size_t)cap * sizeof *v) : NULL;
        if (c)
            t->cmp = c;
        if (!v)
            return -1;
        t->vrow = v;
        t->cmp_cap = cap;
    }
    struct tui_cmp *r = &t->cmp[t->ncmp++];
    snprintf(r->mode, sizeof r->mode, "%s", mode);
    snprintf(r->model, sizeof r->model, "%s", model);
    r->approx = ca != NULL;
    r->m = ca ? ca->m : *full;
    r->ez = ca ? ca->err_zeta_pct : NAN;
    r->ewn = ca ? ca->err_wn_pct : NAN;
    r->hz = (unsigned char)moved(t, model, mode, r->m.zeta, 0);
    r->hwn = (unsigned char)moved(t, model, mode, r->m.wn, 1);
    r->level = 0;
    return 0;
}

/* The handling-quality level of root r (its index among the modes) of full model model in
 * the reports rep[0..n-1]: its mode's, or a divergence's, or 4 for an unstable root no
 * criterion reads (core/hq.h; 0: none graded). */
static int mode_level(const struct hq_report *rep, int n, const char *model, int r)
{
    for (int i = 0; rep && i < n; i++)
        if (strcmp(rep[i].model, model) == 0)
            return r >= 0 && r < rep[i].nroot ? rep[i].root[r].level : 0;
    return 0;
}

/* Makes t->cmp the comparison of every full model of s->an with its approximations (as
 * 'compare' has it: analysis_compare), unless it already is. Once per change of the
 * analysis, never per key. */
static void cmp_update(struct tui *t)
{
    const struct session *s = t->s;
    if (t->cmp_valid && t->cmp_gen == s->generation)
        return;
    t->cmp_valid = 1;
    t->cmp_gen = s->generation;
    t->ncmp = 0;
    t->nbuild++;
    if (!s->veh)
        return;
    const struct analysis *an = s->an;
    struct comparison *cmp = malloc(sizeof *cmp);
    if (!cmp)
        goto oom;
    /* the levels, live, when the vehicle file names its class and category */
    struct hq_report *rep = NULL;
    int nrep = 0;
    if (s->veh->isset[P_CLASS] && s->veh->isset[P_CATEGORY]) {
        rep = malloc(ANALYSIS_MAX_MODELS * sizeof *rep);
        if (!rep)
            status_set(t, "out of memory: the handling-quality levels are not shown");
        else
            nrep = hq_grade_analysis(an, (enum hq_class)(int)vehicle_get(s->veh, P_CLASS),
                                     (enum hq_category)(int)vehicle_get(s->veh, P_CATEGORY),
                                     cmd_hq_n_alpha(s->veh, an), rep, ANALYSIS_MAX_MODELS);
    }
    for (int f = 0; f < an->n; f++) {
        if (!analysis_is_full(an, f) || analysis_compare(an, an->model[f].name, cmp, NULL))
            continue;
        for (int r = 0; r < cmp->n; r++) {
            const struct cmp_row *row = &cmp->row[r];
            if (cmp_push(t, row->mode, &row->full, cmp->model, NULL)) {
                free(rep);
                goto oom;
            }
            t->cmp[t->ncmp - 1].level = mode_level(rep, nrep, cmp->model, r);
            for (int a = 0; a < row->na; a++)
                if (cmp_push(t, row->mode, &row->full, row->a[a].model, &row->a[a])) {
                    free(rep);
                    goto oom;
                }
        }
    }
    free(rep);
    free(cmp);
    return;
oom:
    free(cmp);
    t->ncmp = 0;
    status_set(t, "out of memory: the comparison is not shown");
}

/* Lays the screen out for its size and the analysis: the columns of the tables (the mode
 * names' column fits the longest, else long names get a row of their own), the rows of
 * the tables (as many as they need) and of the s-plane (the rest). */
static void layout(struct tui *t, int nparams)
{
    struct tui_layout *L = &t->L;
    int W = COLS, H = LINES;
    L->cols = W;
    L->lines = H;
    L->small = W < TUI_MIN_W || H < TUI_MIN_H;
    L->units = W >= 120;
    L->pw = L->units ? 37 : 25;
    int budget = W - L->pw - 2; /* the comparison's columns; its last would wrap */
    int mw = 4, aw = 5;         /* "mode", "model" */
    for (int i = 0; i < t->ncmp; i++) {
        int a = (int)strlen(t->cmp[i].mode), b = (int)strlen(t->cmp[i].model);
        mw = a > mw ? a : mw;
        aw = b > aw ? b : aw;
    }
    if (aw > budget - CMP_FIXED - 4)
        aw = budget - CMP_FIXED - 4 > 5 ? budget - CMP_FIXED - 4 : 5;
    L->acol = aw;
    L->mcol = mw + aw + CMP_FIXED <= budget ? mw : budget - CMP_FIXED - aw;
    if (L->mcol < 4)
        L->mcol = 4;
    L->wide = L->mcol + aw + CMP_FIXED + CMP_EXTRA <= budget;
    t->nv = 0;
    for (int i = 0; i < t->ncmp; i++) {
        if (!t->cmp[i].approx && (int)strlen(t->cmp[i].mode) > L->mcol)
            t->vrow[t->nv++] = -1 - i;
        t->vrow[t->nv++] = i;
    }
    int need = 1 + (nparams > t->nv ? nparams : t->nv);
    int sp_min = H >= 30 ? ((H - 2) / 3 > 10 ? (H - 2) / 3 : 10) : 7;
    L->top_h = need < H - 2 - sp_min ? need : H - 2 - sp_min;
    if (L->top_h < 2)
        L->top_h = 2;
    L->sp_h = H - 2 - L->top_h;
}

/* The parameter table at rows y0.. (h rows, header included), w columns. */
static void draw_params(struct tui *t, int y0, int h, int w)
{
    int ids[P_COUNT];
    int n = param_rows(t->s, ids);
    if (t->sel >= n)
        t->sel = n > 0 ? n - 1 : 0;
    if (t->sel < t->top)
        t->top = t->sel;
    if (t->sel >= t->top + h - 1)
        t->top = t->sel - h + 2;
    attron(A_BOLD);
    mvprintw(y0, 0, "%-*.*s", w, w, t->L.units ? " parameter      value     unit" : " parameter      value");
    attroff(A_BOLD);
    for (int r = 1; r < h; r++)
        mvprintw(y0 + r, 0, "%*s", w, "");
    if (n == 0) {
        mvaddnstr(y0 + 1, 1, t->s->veh ? "no derivatives to edit" : "no vehicle loaded", w - 1);
        if (t->s->veh && h > 2)
            mvaddnstr(y0 + 2, 1, "(a state space)", w - 1);
        return;
    }
    for (int r = 1; r < h && t->top + r - 1 < n; r++) {
        int i = t->top + r - 1, id = ids[i];
        const struct vehicle *v = t->s->veh;
        double x = vehicle_get(v, (enum param_id)id);
        int changed = t->s->orig && vehicle_param_differs(t->s->orig, v, (enum param_id)id);
        char b[40];
        out_num(b, sizeof b, x, 6);
        if (i == t->sel)
            attron(A_REVERSE);
        mvprintw(y0 + r, 0, " %-10.10s %11s %c", param_table[id].name, b, changed ? '*' : ' ');
        if (t->L.units)
            printw(" %-10.10s", vehicle_unit(v, (enum param_id)id));
        int x1 = getcurx(stdscr);
        for (int c = x1; c < w; c++)
            addch(' ');
        if (i == t->sel)
            attroff(A_REVERSE);
    }
}

static void cell(struct tui *t, int hi, const char *fmt, const char *s)
{
    if (hi)
        attron(t->color ? (COLOR_PAIR(CP_HI) | A_BOLD) : (A_BOLD | A_UNDERLINE));
    printw(fmt, s);
    if (hi)
        attroff(t->color ? (COLOR_PAIR(CP_HI) | A_BOLD) : (A_BOLD | A_UNDERLINE));
}

/* A percentage for a 5-place column: "" (none), "-" (undefined), +N, or >1e4 / <-1e4. */
static void pct(char *e, size_t n, double ev, int none)
{
    if (none)
        snprintf(e, n, "%s", "");
    else if (isnan(ev))
        snprintf(e, n, "%s", "-");
    else if (fabs(ev) < 9999.5)
        snprintf(e, n, "%+.0f", ev);
    else /* the column has 5 places; "%+.0f" of 1e300 would be 302 characters */
        snprintf(e, n, "%s", ev > 0 ? ">1e4" : "<-1e4");
}

/* x with 3 significant digits in at most w characters (fewer digits, then "%.0e" when
 * the plain form is longer), into b. */
static void fit(char *b, size_t n, double x, int w)
{
    out_num(b, n, x, 3);
    if ((int)strlen(b) > w)
        snprintf(b, n, "%.1e", x);
    if ((int)strlen(b) > w)
        snprintf(b, n, "%.0e", x);
}

/* One comparison row at (y, x0): mode (on the full model's row, or name_mode), model,
 * zeta, wn, tau or T2, err %, and on a wide screen re, im, period and the wn error. */
static void compare_row(struct tui *t, int y, int x0, const struct tui_cmp *c, int name_mode)
{
    const struct mode_metrics *m = &c->m;
    char z[32], wn[32], tt[32], e[32];
    fit(z, sizeof z, m->zeta, 6);
    fit(wn, sizeof wn, m->wn, 7);
    double tv = !isnan(m->t_double) ? m->t_double : m->tau;
    fit(tt, sizeof tt, tv, isnan(m->t_double) ? 7 : 6);
    if (!isnan(m->t_double))
        strncat(tt, "d", sizeof tt - strlen(tt) - 1);
    double ev = !isnan(c->ez) ? c->ez : c->ewn;
    pct(e, sizeof e, ev, !c->approx);
    if (!c->approx && c->level > 0) /* a full model's row: the mode's level there instead */
        snprintf(e, sizeof e, c->level > 3 ? "L>3" : "L%d", c->level);
    const char *mode = name_mode && (int)strlen(c->mode) <= t->L.mcol ? c->mode : "";
    move(y, x0);
    if (!c->approx && t->color)
        attron(COLOR_PAIR(CP_FULL));
    printw(" %-*s %-*.*s ", t->L.mcol, mode, t->L.acol, t->L.acol, c->model);
    if (!c->approx && t->color)
        attroff(COLOR_PAIR(CP_FULL));
    cell(t, c->hz, "%6s", z);
    cell(t, c->hwn, "%8s", wn);
    cell(t, 0, "%8s", tt);
    int bad = ((c->approx && !isnan(ev) && fabs(ev) > 20) || (!c->approx && c->level >= 3)) &&
              t->color;
    if (bad)
        attron(COLOR_PAIR(CP_BAD));
    printw(" %5s", e);
    if (bad)
        attroff(COLOR_PAIR(CP_BAD));
    if (t->L.wide) {
        char re[32], im[32], per[32], ew[32];
        fit(re, sizeof re, m->re, 9);
        fit(im, sizeof im, m->im, 8);
        fit(per, sizeof per, m->period, 8);
        pct(ew, sizeof ew, c->ewn, !c->approx || isnan(c->ez));
        printw("%10s%9s%9s", re, m->im > 0 ? im : "-", isnan(m->period) ? "-" : per);
        printw("%8s", ew);
    }
    clrtoeol();
}

/* A mode's own row, for a name longer than the mode column. */
static void mode_row(struct tui *t, int y, int x0, const char *mode, int cont)
{
    move(y, x0);
    if (t->color)
        attron(COLOR_PAIR(CP_FULL));
    printw(" %s%s", mode, cont ? " (cont.)" : "");
    if (t->color)
        attroff(COLOR_PAIR(CP_FULL));
    clrtoeol();
}

/* Whether a page starting at row i of t->vrow needs its mode's own row first: an
 * approximation's row under a mode name too long for the column. */
static int cont_row(const struct tui *t, int i)
{
    int v = i < t->nv ? t->vrow[i] : -1;
    return v >= 0 && t->cmp[v].approx && (int)strlen(t->cmp[v].mode) > t->L.mcol;
}

/* The comparison of every full model with its approximations, from row t->cmp_top on, at
 * rows y0.. (h rows, header included); a last line says how many rows lie below (J or PgDn
 * shows them). */
static void draw_compare(struct tui *t, int y0, int x0, int h)
{
    int room = h - 1; /* screen rows below the header */
    int max_top = t->nv > room ? t->nv - room : 0;
    if (max_top > 0 && cont_row(t, max_top))
        max_top++; /* that page starts with its mode's own row */
    if (t->cmp_top > max_top)
        t->cmp_top = max_top;
    if (t->cmp_top < 0)
        t->cmp_top = 0;
    move(y0, x0);
    attron(A_BOLD);
    printw(" %-*s %-*s %6s%8s%8s %5s", t->L.mcol, "mode", t->L.acol, "model", "zeta", "wn",
           "tau/T2", "err%");
    if (t->L.wide)
        printw("%10s%9s%9s%8s", "re", "im", "period", "wn err%");
    clrtoeol();
    if (t->cmp_top > 0)
        mvaddch(y0, x0, '^'); /* rows above */
    attroff(A_BOLD);
    int i = t->cmp_top, row = 1;
    if (t->s->veh && i < t->nv) {
        /* the first row of a page names its mode: in the column, or on a row of its own */
        int v = t->vrow[i];
        if (cont_row(t, i))
            mode_row(t, y0 + row++, x0, t->cmp[v].mode, 1);
        int more = 0;
        for (; i < t->nv && row <= room; i++) {
            if (row == room && t->nv - i > 1) {
                more = 1;
                break;
            }
            v = t->vrow[i];
            if (v < 0)
                mode_row(t, y0 + row++, x0, t->cmp[-1 - v].mode, 0);
            else
                compare_row(t, y0 + row++, x0, &t->cmp[v], i == t->cmp_top || !t->cmp[v].approx);
        }
        if (more) {
            mvprintw(y0 + row++, x0, " ... %d more rows (J or PgDn)", t->nv - i);
            clrtoeol();
        }
    }
    t->cmp_page = i - t->cmp_top > 1 ? i - t->cmp_top : 1;
    for (; row < h; row++) {
        move(y0 + row, x0);
        clrtoeol();
    }
}

/* The s-plane at rows y0.. (h rows, its legend included), w columns: every root of the
 * models, the full models' on top. */
static void draw_splane(struct tui *t, int y0, int h, int w)
{
    const struct analysis *an = t->s->an;
    static const char glyphs[] = "xo+*#%&=~^";
    char legend[512] = " s-plane @ full";
    int cut = 0; /* entries that did not fit */
    double R = 0, IM = 0;
    int nm = 0;
    for (int k = 0; t->s->veh && k < an->n; k++) {
        if (an->prime[k] || (an->linear[k] && !analysis_is_full(an, k))) /* as modes without MODEL */
            continue;
        for (int i = 0; i < an->modes[k].n; i++) {
            R = fmax(R, fabs(an->modes[k].mode[i].m.re));
            IM = fmax(IM, an->modes[k].mode[i].m.im);
        }
        if (an->parent[k][0]) {
            char g[32];
            snprintf(g, sizeof g, " %c %s", glyphs[nm % 10], an->model[k].name);
            if ((int)(strlen(legend) + strlen(g)) <= w - 6 && strlen(legend) + strlen(g) < sizeof legend)
                strcat(legend, g);
            else
                cut++;
        }
        if (an->parent[k][0])
            nm++;
    }
    if (cut)
        snprintf(legend + strlen(legend), sizeof legend - strlen(legend), " +%d", cut);
    attron(A_BOLD);
    mvprintw(y0, 0, "%-*.*s", w, w, legend);
    attroff(A_BOLD);
    int gh = h - 1, gw = w;
    for (int r = 0; r < gh; r++) {
        move(y0 + 1 + r, 0);
        clrtoeol();
    }
    if (gh < 3 || !t->s->veh)
        return;
    if (!(R > 0))
        R = 1;
    if (!(IM > 0))
        IM = R;
    double xl = -1.1 * R, xr = 0.3 * R, yt = 1.15 * IM;
    int x0col = (int)lround((0 - xl) / (xr - xl) * (gw - 1));
    int yrow0 = (gh - 1) / 2;
    double half = (gh - 1) / 2.0;
    for (int r = 0; r < gh; r++) {
        move(y0 + 1 + r, 0);
        for (int c = 0; c < gw; c++)
            addch(c == x0col ? '|' : r == yrow0 ? '-' : ' ');
    }
    mvprintw(y0 + 1, x0col + 1, "+%.2g", yt);
    mvprintw(y0 + gh, 0, "%.3g", xl);
    /* approximations first, the full models on top */
    for (int pass = 0; pass < 2; pass++) {
        int a = 0;
        for (int k = 0; k < an->n; k++) {
            if (an->prime[k] || (an->linear[k] && !analysis_is_full(an, k)))
                continue;
            int full = an->parent[k][0] == 0;
            char g = full ? '@' : glyphs[a % 10];
            if (!full)
                a++;
            if (full != pass)
                continue;
            for (int i = 0; i < an->modes[k].n; i++) {
                const struct mode_metrics *m = &an->modes[k].mode[i].m;
                for (int sg = 1; sg >= (m->im > 0 ? -1 : 1); sg -= 2) {
                    int c = (int)lround((m->re - xl) / (xr - xl) * (gw - 1));
                    int r = (int)lround(yrow0 - sg * m->im / yt * half);
                    if (c < 0 || c >= gw || r < 0 || r >= gh)
                        continue;
                    int bad = m->re > 0 && t->color;
                    if (full)
                        attron(A_BOLD | (bad ? COLOR_PAIR(CP_BAD) : t->color ? COLOR_PAIR(CP_FULL) : 0));
                    mvaddch(y0 + 1 + r, c, (chtype)(unsigned char)g);
                    if (full)
                        attroff(A_BOLD | (bad ? COLOR_PAIR(CP_BAD) : t->color ? COLOR_PAIR(CP_FULL) : 0));
                }
            }
        }
    }
}

/* The notice of a terminal below TUI_MIN_W x TUI_MIN_H, in place of the panes. */
static void draw_small(void)
{
    char a[96], b[64];
    snprintf(a, sizeof a, "terminal too small (%dx%d needed, this is %dx%d)", TUI_MIN_W,
             TUI_MIN_H, COLS, LINES);
    snprintf(b, sizeof b, "enlarge it, or q to quit");
    int y = LINES / 2 - 1 > 0 ? LINES / 2 - 1 : 0;
    int la = (int)strlen(a), lb = (int)strlen(b);
    attron(A_BOLD);
    mvaddnstr(y, la < COLS ? (COLS - la) / 2 : 0, a, COLS);
    attroff(A_BOLD);
    if (y + 1 < LINES)
        mvaddnstr(y + 1, lb < COLS ? (COLS - lb) / 2 : 0, b, COLS);
}

/* Draws what flags (RD_*) name; a change of the analysis or of the size lays out and draws
 * everything. */
static void draw(struct tui *t, int flags)
{
    const struct session *s = t->s;
    int W = COLS, H = LINES;
    if (!t->cmp_valid || t->cmp_gen != s->generation || W != t->L.cols || H != t->L.lines)
        flags |= RD_ALL;
    if (!t->cmp_valid || t->cmp_gen != s->generation)
        cmp_update(t);
    if (flags & RD_LAYOUT) {
        int ids[P_COUNT];
        layout(t, param_rows(s, ids));
        if (flags & RD_CLEAR)
            clear();
        else
            erase();
        flags |= RD_ALL;
        t->ndraw[5]++;
    } else if (flags & RD_CLEAR) {
        clearok(curscr, TRUE);
    }
    if (t->L.small) {
        if (flags & RD_LAYOUT)
            draw_small();
        if (flags & RD_STATUS) {
            move(H - 1, 0);
            clrtoeol();
        }
        refresh();
        return;
    }
    if (flags & RD_TITLE) {
        struct strbuf title = {0};
        /* the vehicle's name (a file's text) with its control characters escaped */
        const char *vn = s->veh ? s->veh->name : "(no vehicle)";
        char *esc = out_escape(vn, strlen(vn), NULL);
        sb_printf(&title, " splane  %s%s   ?:help  ::command  q:quit", esc ? esc : "?",
                  session_dirty(s) ? " [modified]" : "");
        free(esc);
        if (t->color)
            attron(COLOR_PAIR(CP_TITLE));
        attron(A_REVERSE);
        mvprintw(0, 0, "%-*.*s", W, W, sb_str(&title));
        sb_free(&title);
        attroff(A_REVERSE);
        if (t->color)
            attroff(COLOR_PAIR(CP_TITLE));
        t->ndraw[0]++;
    }
    int top_h = t->L.top_h, pw = t->L.pw;
    if (flags & RD_PARAMS) {
        draw_params(t, 1, top_h, pw);
        t->ndraw[1]++;
    }
    if (flags & RD_LAYOUT) {
        for (int y = 1; y < 1 + top_h; y++)
            mvaddch(y, pw, ACS_VLINE);
        mvhline(1 + top_h, 0, ACS_HLINE, W);
    }
    if (flags & RD_COMPARE) {
        draw_compare(t, 1, pw + 1, top_h);
        t->ndraw[2]++;
    }
    if (flags & RD_SPLANE) {
        draw_splane(t, 1 + top_h, t->L.sp_h, W);
        t->ndraw[3]++;
    }
    if (flags & RD_STATUS) {
        move(H - 1, 0);
        clrtoeol();
        addnstr(t->status ? t->status : "", W - 1);
        t->ndraw[4]++;
    }
    if (flags & RD_TOUCH)
        touchwin(stdscr);
    refresh();
}

/* The key help (from KEYS) in a popup. Returns the redraw flags. */
static int help_screen(struct tui *t)
{
    /* each key's line wrapped to the popup, its continuation under the text */
    struct out o;
    struct out_buffer b;
    out_init_buffer(&o, &b, 0);
    int width = popup_text_width();
    for (int i = 0; i < NKEYS; i++)
        if (KEYS[i].name) {
            struct strbuf line = {0};
            sb_printf(&line, "%-8s %s%s%s%s", KEYS[i].name, KEYS[i].help,
                      KEYS[i].cmd ? "  [" : "", KEYS[i].cmd ? KEYS[i].cmd : "",
                      KEYS[i].cmd ? "]" : "");
            res_wrap_text(&o, OUT_STDOUT, sb_str(&line), 9, width);
            o.oom |= line.oom;
            sb_free(&line);
        }
    out_printf(&o, "\n");
    res_wrap_text(&o, OUT_STDOUT, "In a popup (this help, a command's output): j/k or the "
                                  "arrows, PgDn/PgUp, g/G scroll, h/l sideways; q or Esc "
                                  "closes it.", 0, width);
    int fl;
    if (o.oom || b.oom || !b.data) {
        status_set(t, "out of memory");
        fl = RD_STATUS;
    } else {
        size_t len = strlen(b.data);
        while (len > 0 && b.data[len - 1] == '\n')
            b.data[--len] = 0;
        fl = popup(t, "keys", b.data);
    }
    out_buffer_free(&b);
    return fl;
}

/* The selected parameter's name, or NULL. */
static const char *selected(const struct tui *t)
{
    int ids[P_COUNT];
    int n = param_rows(t->s, ids);
    return n > 0 && t->sel < n ? param_table[ids[t->sel]].name : NULL;
}

/* SPLANE_TUI_STATS=FILE: at the end, how often the screen rebuilt the comparison and drew
 * each part, and the time keys took (handling and drawing), into FILE. For the tests and
 * for measuring; nothing is written without it. */
static void write_stats(const struct tui *t, unsigned long nkeys, double key_s)
{
    const char *path = getenv("SPLANE_TUI_STATS");
    if (!path || !*path)
        return;
    FILE *f = fopen(path, "w");
    if (!f)
        return;
    fprintf(f, "keys %lu\ncompare_builds %lu\ndraw_title %lu\ndraw_params %lu\n"
               "draw_compare %lu\ndraw_splane %lu\ndraw_status %lu\nlayouts %lu\n"
               "cpu_us_per_key %.1f\n",
            nkeys, t->nbuild, t->ndraw[0], t->ndraw[1], t->ndraw[2], t->ndraw[3], t->ndraw[4],
            t->ndraw[5], nkeys ? key_s / (double)nkeys * 1e6 : 0.0);
    fclose(f);
}

/* Seconds of CPU time of the process (the screen's own work, not its waits on the terminal). */
static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* What the key k does, with p the selected parameter (NULL: none); sets *back when q goes
 * back to the prompt. Returns the redraw flags. */
static int handle_key(struct tui *t, const struct tui_key *k, const char *p, int from_prompt,
                      int *back)
{
    struct session *s = t->s;
    switch (k->act) {
    case TA_UP:
        if (t->sel > 0)
            t->sel--;
        return RD_PARAMS;
    case TA_DOWN:
        t->sel++;
        return RD_PARAMS;
    case TA_REDRAW:
        return RD_ALL | RD_CLEAR;
    case TA_CMP_DOWN:
        t->cmp_top += t->cmp_page;
        return RD_COMPARE;
    case TA_CMP_UP:
        t->cmp_top = t->cmp_top > t->cmp_page ? t->cmp_top - t->cmp_page : 0;
        return RD_COMPARE;
    case TA_HELP:
        return help_screen(t);
    case TA_CMD: {
        if (strstr(k->cmd, "%p") && !p)
            return 0;
        char *cmd = expand(t, k->cmd, p ? p : "");
        int fl = RD_STATUS;
        if (cmd)
            fl = run_command(t, cmd, !strcmp(k->cmd, "diff") || !strncmp(k->cmd, "sens", 4));
        else
            status_set(t, "out of memory");
        free(cmd);
        return fl;
    }
    case TA_EDIT: {
        if (!p)
            return 0;
        char init[64];
        out_num(init, sizeof init, vehicle_get(s->veh, vehicle_param_lookup(s->veh, p)->id), 10);
        struct strbuf pr = {0};
        sb_printf(&pr, "%s = ", p);
        char *v = line_edit(t, sb_str(&pr), init, 0);
        sb_free(&pr);
        int fl = RD_STATUS;
        if (v) {
            struct strbuf cmd = {0};
            sb_printf(&cmd, "set %s %s", p, v);
            if (cmd.oom)
                status_set(t, "out of memory");
            else
                fl = run_command(t, sb_str(&cmd), 0);
            sb_free(&cmd);
            free(v);
        }
        return fl;
    }
    case TA_COLON: {
        char *line = line_edit(t, ":", "", 1);
        int fl = RD_STATUS | RD_SPLANE; /* TAB's list of candidates is above the line */
        if (line && line[strspn(line, " \t")]) {
            /* edits report on the status line (the tables show the rest) */
            const char *w = line + strspn(line, " \t");
            int edit = !strncmp(w, "set ", 4) || !strncmp(w, "undo", 4) ||
                       !strncmp(w, "redo", 4) || !strncmp(w, "reset", 5);
            fl |= run_command(t, line, !edit);
        }
        free(line);
        return fl;
    }
    case TA_QUIT:
        if (from_prompt)
            *back = 1;
        else
            s->quit = 1;
        return 0;
    }
    return 0;
}

static struct tui *g_tui; /* the running screen, for tui_confirm */

/* The session's confirmation hook in the screen (s->confirm): one key on the bottom line;
 * -1 when the session ended meanwhile (a lost terminal, a signal). */
static int tui_confirm(struct session *s, const char *q)
{
    (void)s;
    int a = ask_yn(g_tui, q);
    return g_tui->end_why ? -1 : a;
}

int tui_run(struct session *s, int from_prompt)
{
    const char *why = tui_unavailable();
    if (why) {
        fprintf(stderr, "splane: %s\n", why);
        return 2;
    }
    setlocale(LC_ALL, "");
    if (!initscr()) {
        fprintf(stderr, "splane: cannot start the screen\n");
        return 2;
    }
    cbreak();
    noecho();
    keypad(stdscr, TRUE);
    curs_set(0);
#ifdef NCURSES_VERSION
    set_escdelay(50); /* Esc alone closes a popup or a prompt at once */
#endif
    struct tui t = {.s = s};
    t.prev = calloc(1, sizeof *t.prev);
    t.snap = calloc(1, sizeof *t.snap);
    if (!t.prev || !t.snap) {
        endwin();
        free(t.prev);
        free(t.snap);
        return 1;
    }
    s->interactive = 1;
    int (*saved_confirm)(struct session *, const char *) = s->confirm;
    g_tui = &t;
    s->confirm = tui_confirm; /* 'load' over unsaved edits asks here */
    t.color = has_colors() && !getenv("NO_COLOR");
    if (t.color) {
        start_color();
        use_default_colors();
        init_pair(CP_HI, COLOR_YELLOW, -1);
        init_pair(CP_FULL, COLOR_CYAN, -1);
        init_pair(CP_BAD, COLOR_RED, -1);
        init_pair(CP_TITLE, COLOR_WHITE, COLOR_BLUE);
    }
    status_set(&t, "%s", s->veh ? "j/k select, Enter edit, +/- nudge, ? help"
                                : "no vehicle: ':load FILE'");
    int back = 0; /* q from the prompt's screen: back to the prompt */
    int fl = RD_ALL;
    unsigned long nkeys = 0;
    double key_s = 0, t0 = 0;
    while (!t.end_why && !back) {
        draw(&t, fl);
        if (nkeys)
            key_s += now_s() - t0;
        fl = 0;
        int ch = tui_key(&t, stdscr);
        if (ch == ERR)
            break; /* t.end_why */
        nkeys++;
        t0 = now_s();
        if (ch == TUI_CTRL_C) {
            status_set(&t, "Ctrl-C cancels a running command; q quits");
            fl = RD_STATUS;
            continue;
        }
        if (ch == KEY_RESIZE) {
            fl = RD_ALL;
            continue;
        }
        const struct tui_key *k = NULL;
        for (int i = 0; i < NKEYS; i++)
            if (KEYS[i].key == ch)
                k = &KEYS[i];
        /* too small a terminal: only quitting and redrawing */
        if (!k || (t.L.small && k->act != TA_QUIT && k->act != TA_REDRAW))
            continue;
        fl = handle_key(&t, k, selected(&t), from_prompt, &back);
        if (!t.end_why && ui_end_signal())
            t.end_why = ui_signal_name(ui_end_signal()); /* came during a command */
        if (s->quit && !t.end_why) {
            if (session_dirty(s)) {
                draw(&t, fl);
                fl = RD_STATUS;
                if (!ask_yn(&t, "unsaved edits: quit anyway? [y/N] ") && !t.end_why) {
                    s->quit = 0;
                    continue;
                }
            }
            if (!t.end_why)
                break;
        }
    }
    endwin();
    s->confirm = saved_confirm;
    g_tui = NULL;
    write_stats(&t, nkeys, key_s);
    free(t.prev);
    free(t.snap);
    free(t.status);
    free(t.cmp);
    free(t.vrow);
    return t.end_why ? ui_end(s, t.end_why) : 0;
}
