/* test_session.c - the session's undo log through its functions (cmd/session.h): push,
 * undo and redo next/step/count, a new edit dropping what could be redone, the saved
 * state (dirty) reached or lost, the log full at SESSION_MAX_UNDO (the oldest dropped and
 * counted), and clearing it. */
#include "cmd/session.h"
#include "testutil.h"

#include <stdlib.h>

/* Pushes an edit of one change whose new value is x (its old value x - 1). */
static void push(struct session *s, double x)
{
    struct edit e = {.n = 1, .ch = malloc(sizeof *e.ch)};
    ck_assert_ptr_nonnull(e.ch);
    e.ch[0] = (struct edit_change){P_NR, 1, 1, x - 1, x};
    ck_assert_int_eq(session_edit_reserve(s), 0);
    session_edit_push(s, &e);
}

/* The new value of edit e's one change. */
static double val(const struct edit *e)
{
    ck_assert_ptr_nonnull(e);
    ck_assert_int_eq(e->n, 1);
    return e->ch[0].new_val;
}

static struct session *with_vehicle(void)
{
    struct session *s = session_new();
    ck_assert_ptr_nonnull(s);
    s->veh = vehicle_new("t"); /* dirty needs a vehicle */
    ck_assert_ptr_nonnull(s->veh);
    return s;
}

START_TEST(undo_redo)
{
    struct session *s = with_vehicle();
    ck_assert_ptr_null(session_undo_next(s));
    ck_assert_ptr_null(session_redo_next(s));
    ck_assert_int_eq(session_undo_count(s), 0);
    ck_assert_int_eq(session_redo_count(s), 0);
    ck_assert_int_eq(session_dirty(s), 0);
    session_undo_step(s); /* nothing to undo: no change */
    ck_assert_int_eq(session_undo_count(s), 0);
    push(s, 1);
    push(s, 2);
    ck_assert_int_eq(session_undo_count(s), 2);
    ck_assert(val(session_undo_next(s)) == 2);
    ck_assert_int_eq(session_dirty(s), 1);
    session_mark_saved(s);
    ck_assert_int_eq(session_dirty(s), 0);
    session_undo_step(s);
    ck_assert_int_eq(session_dirty(s), 1);
    ck_assert_int_eq(session_undo_count(s), 1);
    ck_assert_int_eq(session_redo_count(s), 1);
    ck_assert(val(session_undo_next(s)) == 1);
    ck_assert(val(session_redo_next(s)) == 2);
    session_redo_step(s);
    ck_assert_int_eq(session_dirty(s), 0); /* back at the saved state */
    ck_assert_ptr_null(session_redo_next(s));
    session_redo_step(s); /* nothing to redo: no change */
    ck_assert_int_eq(session_undo_count(s), 2);
    /* undo, then a new edit: what could be redone goes, and the saved state with it */
    session_undo_step(s);
    push(s, 3);
    ck_assert_int_eq(session_redo_count(s), 0);
    ck_assert_int_eq(session_undo_count(s), 2);
    ck_assert(val(session_undo_next(s)) == 3);
    ck_assert_int_eq(session_dirty(s), 1);
    session_undo_step(s);
    ck_assert_int_eq(session_dirty(s), 1); /* edits[1] was the saved one: out of reach */
    session_redo_step(s);
    ck_assert_int_eq(session_dirty(s), 1);
    session_clear_edits(s);
    ck_assert_int_eq(session_undo_count(s) + session_redo_count(s), 0);
    ck_assert_int_eq(session_dirty(s), 0);
    session_free(s);
}
END_TEST

START_TEST(full_log)
{
    struct session *s = with_vehicle();
    for (int i = 0; i < SESSION_MAX_UNDO + 5; i++)
        push(s, i);
    ck_assert_int_eq(session_undo_count(s), SESSION_MAX_UNDO);
    ck_assert_int_eq(session_undo_dropped(s), 5);
    ck_assert(val(session_undo_next(s)) == SESSION_MAX_UNDO + 4);
    for (int i = 0; i < SESSION_MAX_UNDO - 1; i++)
        session_undo_step(s);
    ck_assert(val(session_undo_next(s)) == 5); /* the oldest kept */
    session_undo_step(s);
    ck_assert_ptr_null(session_undo_next(s));
    ck_assert_int_eq(session_redo_count(s), SESSION_MAX_UNDO);
    /* the state as loaded went with the first edit dropped */
    ck_assert_int_eq(session_dirty(s), 1);
    session_clear_edits(s);
    ck_assert_int_eq(session_undo_dropped(s), 0);
    session_free(s);
}
END_TEST

START_TEST(saved_state_dropped_from_the_front)
{
    /* saved after the first edit: it stays reachable until the log drops that edit */
    struct session *s = with_vehicle();
    push(s, 0);
    session_mark_saved(s);
    for (int i = 1; i < SESSION_MAX_UNDO; i++)
        push(s, i);
    for (int i = 1; i < SESSION_MAX_UNDO; i++)
        session_undo_step(s);
    ck_assert_int_eq(session_dirty(s), 0);
    for (int i = 1; i < SESSION_MAX_UNDO; i++)
        session_redo_step(s);
    push(s, SESSION_MAX_UNDO); /* the log was full: edit 0 goes; saved is now edits[0] */
    ck_assert_int_eq(session_undo_dropped(s), 1);
    for (int i = 0; i < SESSION_MAX_UNDO; i++)
        session_undo_step(s);
    ck_assert_int_eq(session_dirty(s), 0);
    push(s, -1); /* from the saved state: it is the log's start, still reachable */
    session_undo_step(s);
    ck_assert_int_eq(session_dirty(s), 0);
    session_free(s);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("session");
    TCase *tc = tcase_create("undo log");
    tcase_add_test(tc, undo_redo);
    tcase_add_test(tc, full_log);
    tcase_add_test(tc, saved_state_dropped_from_the_front);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
