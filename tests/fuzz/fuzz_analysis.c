/* fuzz_analysis.c - fuzz target: a vehicle file, 'load', then 2 to 5 of the nonlinear and
 * analysis commands (trim, linearize, sim, sweep, hq, sens, shape, tf, modes, compare, eig,
 * assert, show, diff) and the edits between them (set, reset, undo, redo). The input is a
 * vehicle file's text, optionally followed by a line "%%" and command lines: the lines that
 * start with one of those commands and hold no ';' are run (at most 5); when fewer than 2
 * are given, the rest are drawn from a table of typical command lines by a hash of the
 * input. The vehicle
 * is written to v.veh in the target's own temporary folder and loaded as a user would;
 * plots are not among the commands, and sweep and sim lines with a number above 2000 are
 * skipped (the limits of points make them slow, not wrong).
 * Properties: no crash, leak or sanitizer report; each command's status is 0, 1 or 3; the
 * session's vehicle and its file are set together; a command that is not an edit, and an
 * edit that fails, leave the vehicle's numbers and the undo log as they were. */
#include "config.h"

#include "fuzz.h"

#include "cmd/cmd.h"
#include "cmd/session.h"
#include "core/params.h"
#include "core/vehicle.h"
#include "io/out.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_CMDS 5


/* The commands a command line may start with, and whether each is an edit. */
static const struct {
    const char *name;
    int edit;
} allowed[] = {
    {"trim", 0},  {"linearize", 0}, {"sim", 0},     {"sweep", 0}, {"hq", 0},
    {"sens", 0},  {"shape", 0},     {"tf", 0},      {"modes", 0}, {"compare", 0},
    {"eig", 0},   {"assert", 0},    {"show", 0},    {"diff", 0},  {"set", 1},
    {"reset", 1}, {"undo", 1},      {"redo", 1},
};

/* Typical command lines, drawn when the input gives fewer than 2. */
static const char *const drawn[] = {
    "trim",
    "trim turn 5",
    "trim bank 30",
    "trim beta 5",
    "trim v 110 gamma 3",
    "trim v 100 h 1000 gamma -3",
    "linearize",
    "linearize turn 10",
    "linearize beta 5",
    "linearize bank 30",
    "linearize v 120 gamma 3",
    "sim nonlinear doublet dE 2deg 1 tmax 10",
    "sim nonlinear initial lat beta=5deg tmax 20",
    "sim nonlinear step lat v_w 5 tmax 20",
    "sim nonlinear step dT 0.1 tmax 5",
    "sim initial lat beta=5",
    "sim step lon dE 1deg",
    "sim doublet lat dA 2deg 1 tmax 30 dt 0.05",
    "sim impulse dr dR",
    "hq",
    "hq III B",
    "hq II-L C",
    "sens",
    "sens lat dutch_roll",
    "shape lat",
    "shape lon",
    "shape full12",
    "tf lat beta dR",
    "tf lon q dE",
    "modes",
    "modes full12",
    "compare",
    "eig lat",
    "eig full12",
    "sweep Nr -0.5 -5 11 lat",
    "sweep V 60 200 11 log lat",
    "sweep Nr -0.1 -3 5 Lp -0.5 -2 4 of lat dutch_roll zeta",
    "assert lat dutch_roll zeta >= 0.08",
    "set Nr -0.5",
    "set V 150",
    "set h 3000",
    "set turn 5",
    "set beta 3",
    "set gamma 2",
    "reset",
    "undo",
    "redo",
};

/* The entry of allowed[] line starts with (a whole first word), or -1. */
static int allowed_index(const char *line)
{
    while (*line == ' ' || *line == '\t')
        line++;
    size_t n = strcspn(line, " \t;#");
    for (size_t i = 0; i < sizeof allowed / sizeof allowed[0]; i++)
        if (strlen(allowed[i].name) == n && strncmp(line, allowed[i].name, n) == 0)
            return (int)i;
    return -1;
}

/* Whether a sweep or sim line has a word that is a number above 2000 in magnitude. */
static int too_long(const char *line)
{
    while (*line == ' ' || *line == '\t')
        line++;
    if (strncmp(line, "sweep", 5) != 0 && strncmp(line, "sim", 3) != 0)
        return 0;
    for (const char *p = line; *p;) {
        char *end;
        double x = strtod(p, &end);
        if (end != p) {
            if (!(fabs(x) <= 2000)) /* NaN too */
                return 1;
            p = end;
        } else
            p++;
    }
    return 0;
}

/* Removes every file of the folder (the vehicle, and anything a command made). */
static void empty_dir(void)
{
    DIR *d = opendir(".");
    if (!d)
        abort();
    struct dirent *de;
    while ((de = readdir(d)))
        if (strcmp(de->d_name, ".") && strcmp(de->d_name, ".."))
            unlink(de->d_name);
    closedir(d);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    fuzz_absolute_args(*argc, *argv);
    fuzz_workdir();
    return 0;
}

/* Whether a and b hold the same numbers (every numeric parameter; NaN equals NaN). */
static int same_numbers(const struct vehicle *a, const struct vehicle *b)
{
    for (int i = 0; i < P_COUNT; i++) {
        if (param_table[i].kind != PK_NUM || !vehicle_param_differs(a, b, (enum param_id)i))
            continue;
        if (a->isset[i] != b->isset[i] || !isnan(a->val[i]) || !isnan(b->val[i]))
            return 0;
    }
    return 1;
}

/* Runs line on s as the fuzz's line lineno and checks the properties. */
static void run_line(struct session *s, struct out *o, const char *line, int lineno)
{
    int k = allowed_index(line);
    int edit = k < 0 || allowed[k].edit;
    struct vehicle *before = s->veh ? vehicle_clone(s->veh) : NULL;
    if (s->veh && !before)
        abort();
    int nundo = session_undo_count(s), nredo = session_redo_count(s);
    char where[32];
    snprintf(where, sizeof where, "fuzz:%d", lineno);
    int rc = cmd_exec_line(s, line, where, o);
    FUZZ_CHECK(rc == 0 || rc == 1 || rc == 3, "a status other than 0, 1 or 3");
    FUZZ_CHECK(!s->veh == !s->orig && !s->veh == !s->base && !s->veh == !s->base_text &&
                   !s->veh == !s->save_path,
               "vehicle, orig, base and its file not set together");
    FUZZ_CHECK(session_undo_count(s) >= 0 && session_redo_count(s) >= 0, "undo position outside the log");
    if (before && (!edit || rc == 1)) {
        FUZZ_CHECK(s->veh && same_numbers(before, s->veh),
                   "a command that is not an edit, or a failed edit, changed the vehicle");
        FUZZ_CHECK(session_undo_count(s) == nundo && session_redo_count(s) == nredo,
                   "a command that is not an edit, or a failed edit, changed the undo log");
    }
    vehicle_free(before);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    /* the vehicle, and the command lines after a "%%" line */
    char *cmds = NULL;
    if (strncmp(text, "%%\n", 3) == 0) {
        cmds = text + 3;
        text[0] = 0;
    } else if ((cmds = strstr(text, "\n%%\n"))) {
        cmds[1] = 0;
        cmds += 4;
    }
    FILE *f = fopen("v.veh", "wb");
    if (!f || fputs(text, f) < 0 || fclose(f))
        abort();
    const char *line[MAX_CMDS];
    int n = 0;
    for (char *p = cmds, *nl; p && n < MAX_CMDS; p = nl ? nl + 1 : NULL) {
        nl = strchr(p, '\n');
        if (nl)
            *nl = 0;
        /* one command a line: no ';' (which could run any command after it) */
        if (allowed_index(p) >= 0 && !strchr(p, ';') && !too_long(p))
            line[n++] = p;
    }
    /* FNV-1a of the input picks the drawn lines */
    uint64_t h = 14695981039346656037ull;
    for (size_t i = 0; i < size; i++)
        h = (h ^ data[i]) * 1099511628211ull;
    int want = n >= 2 ? n : 2 + (int)(h % 4);
    for (int i = n; i < want && i < MAX_CMDS; i++) {
        h = h * 6364136223846793005ull + 1442695040888963407ull; /* Knuth's MMIX LCG */
        line[n++] = drawn[(h >> 33) % (sizeof drawn / sizeof drawn[0])];
    }
    struct session *s = session_new();
    if (!s)
        abort();
    s->plot_dryrun = 1;
    s->keep_going = 1;
    struct out_buffer ob = {0};
    struct out o;
    out_init_buffer(&o, &ob, (h >> 7) & 1);
    run_line(s, &o, "load v.veh", 1);
    for (int i = 0; i < n && s->veh && !s->quit; i++)
        run_line(s, &o, line[i], i + 2);
    if (getenv("FUZZ_SHOW") && ob.data) /* FUZZ_SHOW=1: what the session printed */
        fprintf(stderr, "%s", ob.data);
    session_free(s);
    out_buffer_free(&ob);
    empty_dir();
    free(text);
    return 0;
}
