/* session.c - session state and its all-or-nothing replacement; no I/O. */
#include "config.h"

#include "cmd/session.h"
#include "plot/gnuplot.h"

#include <stdlib.h>
#include <string.h>

/* The undo log: edits[0..n-1], the first pos of them applied to the vehicle. */
struct session_log {
    struct edit *edits; /* owned, with their changes */
    int n;              /* edits held */
    int pos;            /* edits applied: undo takes back edits[pos-1], redo makes edits[pos] */
    int cap;            /* edits allocated */
    int saved_pos;      /* pos of the last load or save, -1 when undo and redo cannot reach it */
    long dropped;       /* edits dropped from the front (SESSION_MAX_UNDO) since the load */
};

struct session *session_new(void)
{
    struct session *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    /* both analyses in one block: large enough for malloc to map fresh zero pages instead
     * of clearing 240 kB that a session mostly never touches (start-up time, 'make bench') */
    s->an_pair = calloc(3, sizeof *s->an_pair);
    if (s->an_pair) {
        s->an = &s->an_pair[0];
        s->spare = &s->an_pair[1];
        s->before = &s->an_pair[2];
    }
    s->gp = gp_new();
    s->log = calloc(1, sizeof *s->log);
    s->plot_width = SESSION_PLOT_W;
    s->plot_height = SESSION_PLOT_H;
    if (!s->an || !s->spare || !s->gp || !s->log) {
        session_free(s);
        return NULL;
    }
    return s;
}

void session_free(struct session *s)
{
    if (!s)
        return;
    vehicle_free(s->veh);
    vehicle_free(s->before_veh);
    free(s->an_pair);
    free(s->outdir);
    gp_free(s->gp);
    vehicle_free(s->orig);
    vehicle_free(s->base);
    free(s->base_text);
    free(s->save_path);
    if (s->log) {
        session_clear_edits(s);
        free(s->log->edits);
        free(s->log);
    }
    if (s->record)
        fclose(s->record);
    free(s->record_path);
    free(s);
}

int session_replace(struct session *s, struct vehicle *v, char **err)
{
    if (analysis_build(v, s->spare, err)) {
        vehicle_free(v);
        return -1;
    }
    session_adopt(s, v);
    return 0;
}

void session_adopt(struct session *s, struct vehicle *v)
{
    struct analysis *t = s->an;
    s->an = s->spare;
    s->spare = t;
    vehicle_free(s->before_veh);
    s->before_veh = s->veh; /* an edit's s->before is its analysis (session_adopt_edit) */
    s->veh = v;
    s->has_before = 0; /* an edit sets it again (session_adopt_edit) */
    s->generation++;
}

void session_adopt_edit(struct session *s, struct vehicle *v)
{
    session_adopt(s, v);
    memcpy(s->before, s->spare, sizeof *s->before);
    s->has_before = 1;
}

void session_clear_edits(struct session *s)
{
    struct session_log *l = s->log;
    for (int i = 0; i < l->n; i++)
        free(l->edits[i].ch);
    l->n = l->pos = 0;
    l->dropped = 0;
    l->saved_pos = 0;
}

int session_edit_reserve(struct session *s)
{
    struct session_log *l = s->log;
    if (l->pos < l->cap)
        return 0;
    int cap = l->cap ? l->cap * 2 : 16;
    struct edit *ne = realloc(l->edits, sizeof *ne * (size_t)cap);
    if (!ne)
        return -1;
    l->edits = ne;
    l->cap = cap;
    return 0;
}

void session_edit_push(struct session *s, const struct edit *e)
{
    struct session_log *l = s->log;
    for (int i = l->pos; i < l->n; i++)
        free(l->edits[i].ch);
    if (l->saved_pos > l->pos)
        l->saved_pos = -1; /* the saved state can no longer be reached by undo/redo */
    if (l->pos == SESSION_MAX_UNDO) {
        /* the log is full: the oldest edit goes (with the saved state, if it was that) */
        free(l->edits[0].ch);
        memmove(l->edits, l->edits + 1, sizeof *l->edits * (size_t)(SESSION_MAX_UNDO - 1));
        l->pos--;
        l->saved_pos = l->saved_pos > 0 ? l->saved_pos - 1 : -1;
        l->dropped++;
    }
    l->edits[l->pos++] = *e;
    l->n = l->pos;
}

const struct edit *session_undo_next(const struct session *s)
{
    return s->log->pos > 0 ? &s->log->edits[s->log->pos - 1] : NULL;
}

const struct edit *session_redo_next(const struct session *s)
{
    return s->log->pos < s->log->n ? &s->log->edits[s->log->pos] : NULL;
}

void session_undo_step(struct session *s)
{
    if (s->log->pos > 0)
        s->log->pos--;
}

void session_redo_step(struct session *s)
{
    if (s->log->pos < s->log->n)
        s->log->pos++;
}

int session_undo_count(const struct session *s)
{
    return s->log->pos;
}

int session_redo_count(const struct session *s)
{
    return s->log->n - s->log->pos;
}

long session_undo_dropped(const struct session *s)
{
    return s->log->dropped;
}

void session_mark_saved(struct session *s)
{
    s->log->saved_pos = s->log->pos;
}

int session_dirty(const struct session *s)
{
    return s->veh && s->log->pos != s->log->saved_pos;
}

void session_set_file(struct session *s, struct vehicle *base, char *text, char *path)
{
    vehicle_free(s->base);
    free(s->base_text);
    free(s->save_path);
    s->base = base;
    s->base_text = text;
    s->save_path = path;
}

int session_lin_ready(const struct session *s, char **err)
{
    return s->veh ? analysis_complete(s->veh, s->an, err) : 0;
}
