/* test_plot.c - src/plot: quoting of untrusted text, terminals by extension, and the gnuplot
 * process (needs gnuplot on PATH): a render, an error reported with gnuplot's message, the
 * session surviving it, and a transparent restart after the child is killed. */
#include "plot/gnuplot.h"
#include "plot/plots.h"
#include "base/interrupt.h"
#include "testutil.h"

#include <math.h>
#include <signal.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

START_TEST(quote_untrusted)
{
    struct strbuf sb = {0};
    plot_quote(&sb, "x'; system(\"touch pwned\") `id`\n@m");
    ck_assert_str_eq(sb_str(&sb), "'x''; system(\"touch pwned\") `id` @m'");
    sb_free(&sb);
    ck_assert_int_eq(plot_type_for("a.png"), PT_PNG);
    ck_assert_int_eq(plot_type_for("dir.x/a.svg"), PT_SVG);
    ck_assert_int_eq(plot_type_for("a.pdf"), PT_PDF);
    ck_assert_int_eq(plot_type_for("a.jpg"), -1);
    ck_assert_int_eq(plot_type_for("noext"), -1);
    ck_assert(plot_path_ok("a b/c.png"));
    ck_assert(!plot_path_ok("a\nb.png"));
    double sc;
    ck_assert_str_eq(plot_state_unit("beta", 0, &sc), "deg");
    assert_near(sc, 57.29577951308232, 1e-12);
    ck_assert_str_eq(plot_state_unit("u", 1, &sc), "ft/s");
}
END_TEST

START_TEST(gnuplot_process)
{
    char exe[4096];
    ck_assert_msg(gp_find(exe, sizeof exe) == 0, "gnuplot is not installed");
    struct gp *g = gp_new();
    char *err = NULL;
    char out[64], script[256];
    snprintf(out, sizeof out, "/tmp/splane-test-%ld.txt", (long)getpid());
    snprintf(script, sizeof script,
             "set terminal dumb size 40,12\nset output '%s'\nplot sin(x)\nunset output\n", out);
    ck_assert_msg(gp_run(g, script, 30, &err) == 0, "%s", err);
    struct stat st;
    ck_assert_int_eq(stat(out, &st), 0);
    ck_assert(st.st_size > 100);
    unlink(out);
    pid_t first = gp_pid(g);
    ck_assert(first > 0);
    /* a gnuplot error comes back as a message; the process survives */
    ck_assert_int_eq(gp_run(g, "plot sin(x) with nosuchstyle\n", 30, &err), -1);
    ck_assert_msg(strstr(err, "line") != NULL, "%s", err);
    free(err);
    err = NULL;
    ck_assert_int_eq(gp_pid(g), first);
    ck_assert_msg(gp_run(g, script, 30, &err) == 0, "%s", err);
    unlink(out);
    /* killed between plots: the next plot starts a new gnuplot */
    kill(first, SIGKILL);
    usleep(100000);
    ck_assert_msg(gp_run(g, script, 30, &err) == 0, "%s", err);
    ck_assert(gp_pid(g) != first);
    unlink(out);
    gp_free(g);
}
END_TEST

/* ---- hostile input (paths, non-finite values, list and size limits) -------- */

/* Whether a script holds a C-printed non-finite number ("inf", "-nan", ...) as a word. */
static int has_nonfinite(const char *s)
{
    for (const char *p = s; *p; p++) {
        if (strncmp(p, "inf", 3) != 0 && strncmp(p, "nan", 3) != 0)
            continue;
        int before = p == s || !((p[-1] >= 'a' && p[-1] <= 'z') || (p[-1] >= 'A' && p[-1] <= 'Z'));
        char a = p[3];
        int after = !((a >= 'a' && a <= 'z') || (a >= 'A' && a <= 'Z'));
        if (before && after)
            return 1;
    }
    return 0;
}

START_TEST(quote_paths)
{
    struct strbuf sb = {0};
    plot_quote_path(&sb, "|touch PWNED;.png");
    ck_assert_str_eq(sb_str(&sb), "'./|touch PWNED;.png'");
    sb_free(&sb);
    plot_quote_path(&sb, "~/a.png");
    ck_assert_str_eq(sb_str(&sb), "'./~/a.png'");
    sb_free(&sb);
    plot_quote_path(&sb, "<x");
    ck_assert_str_eq(sb_str(&sb), "'./<x'");
    sb_free(&sb);
    plot_quote_path(&sb, "/d/it's \"\xff\".png");
    ck_assert_str_eq(sb_str(&sb), "'/d/it''s \"\xff\".png'");
    sb_free(&sb);
}
END_TEST

START_TEST(splane_nonfinite)
{
    struct modes ms = {0};
    ms.n = 3;
    snprintf(ms.mode[0].name, MODE_NAME_MAX, "roll");
    ms.mode[0].m = (struct mode_metrics){.re = -9e307, .im = 0, .wn = 9e307};
    snprintf(ms.mode[1].name, MODE_NAME_MAX, "dutch_roll");
    ms.mode[1].m = (struct mode_metrics){.re = -0.1, .im = 1.4, .wn = 1.4036};
    snprintf(ms.mode[2].name, MODE_NAME_MAX, "x");
    ms.mode[2].m = (struct mode_metrics){.re = NAN, .im = INFINITY, .wn = INFINITY};
    struct plot_roots r = {"lat", &ms, 0, 0};
    struct plot_out po = {PT_PNG, "a.png", 800, 600};
    struct strbuf sb = {0};
    long left = -1;
    char *err = NULL;
    ck_assert_int_eq(plot_splane(&sb, &po, "t", &r, 1, &left, &err), 0);
    ck_assert(!has_nonfinite(sb_str(&sb)));
    ck_assert_int_eq(left, 3); /* the roll root and the pair of x */
    ck_assert(strstr(sb_str(&sb), "set output './a.png'") != NULL);
    ck_assert(strstr(sb_str(&sb), "-0.1 1.4") != NULL);
    sb_free(&sb);
    /* models beyond the fixed arrays: an error naming the limit */
    struct plot_roots many[PLOT_MAX_SERIES + 1];
    for (int i = 0; i <= PLOT_MAX_SERIES; i++)
        many[i] = r;
    ck_assert_int_eq(plot_splane(&sb, &po, "t", many, PLOT_MAX_SERIES + 1, &left, &err), -1);
    {
        char want[64];
        snprintf(want, sizeof want, "1 to %d models", PLOT_MAX_SERIES);
        ck_assert_msg(strstr(err, want) != NULL, "%s", err);
    }
    free(err);
    sb_free(&sb);
}
END_TEST

START_TEST(time_nonfinite_and_limits)
{
    struct model mo;
    model_init(&mo, "m", 2, 1, HINT_GENERIC, "", "");
    const char *st[] = {"beta", "p"}, *in[] = {"dR"};
    model_set_names(&mo, st, in);
    double t[3] = {0, 0.1, 0.2}, x[6] = {0.1, 1, NAN, 2, 1e300, -INFINITY};
    struct sim_result res = {.n = 2, .npts = 3, .dt = 0.1, .t = t, .x = x};
    struct plot_series se = {"m", &mo, &res};
    struct plot_out po = {PT_SVG, "/o/t.svg", 800, 600};
    const char *states[] = {"beta", "p"};
    struct strbuf sb = {0};
    long left = -1;
    char *err = NULL;
    ck_assert_int_eq(plot_time(&sb, &po, "t", &se, 1, states, 2, 0, &left, &err), 0);
    ck_assert(!has_nonfinite(sb_str(&sb)));
    /* nan, 1e300 rad (5.7e301 deg) and -inf */
    ck_assert_int_eq(left, 3);
    sb_free(&sb);
    const char *many[MODEL_MAX_N + 1];
    for (int i = 0; i <= MODEL_MAX_N; i++)
        many[i] = "beta";
    ck_assert_int_eq(plot_time(&sb, &po, "t", &se, 1, many, MODEL_MAX_N + 1, 0, &left, &err), -1);
    ck_assert_msg(strstr(err, "1 to 16 states") != NULL, "%s", err);
    free(err);
    err = NULL;
    struct plot_series ms[PLOT_MAX_SERIES + 1];
    for (int i = 0; i <= PLOT_MAX_SERIES; i++)
        ms[i] = se;
    ck_assert_int_eq(plot_time(&sb, &po, "t", ms, PLOT_MAX_SERIES + 1, states, 2, 0, &left, &err),
                     -1);
    {
        char want[64];
        snprintf(want, sizeof want, "1 to %d models", PLOT_MAX_SERIES);
        ck_assert_msg(strstr(err, want) != NULL, "%s", err);
    }
    free(err);
    err = NULL;
    /* the size limit: refused before anything is written */
    struct sim_result big = res;
    big.npts = PLOT_MAX_POINTS; /* never read: refused first */
    struct plot_series bs = {"m", &mo, &big};
    ck_assert_int_eq(plot_time(&sb, &po, "t", &bs, 1, states, 2, 0, &left, &err), -1);
    ck_assert_msg(strstr(err, "at most 2000000 points") != NULL, "%s", err);
    ck_assert_uint_eq(sb.len, 0);
    free(err);
    err = NULL;
    sb_free(&sb);
    /* Ctrl-C: the data loop stops at its next check (every 4096 points, the first too) */
    core_interrupt = 1;
    ck_assert_int_eq(plot_time(&sb, &po, "t", &se, 1, states, 2, 0, &left, &err), -1);
    core_interrupt = 0;
    ck_assert_str_eq(err, "interrupted");
    free(err);
    sb_free(&sb);
    assert_near(plot_time_points(16, 200001, 4), 12800064, 0);
}
END_TEST

/* ---- s-plane zoom, equal scaling, label placement, ticks, input panel ----- */

START_TEST(zoom_decision)
{
    /* b747 lon: short period 0.962 and phugoid 0.0673 rad/s share a plot (ratio 14) */
    double lon[] = {0.9623, 0.06731, 0.9623, 0.0615, 0.0672};
    double zr = 0;
    ck_assert_int_eq(plot_zoom_scale(lon, 5, &zr), 1);
    assert_near(zr, 0.06731, 1e-12);
    /* ncsl lat: 0.18, 0.68, 0.90 and a free heading (0): one scale, no zoom */
    double lat[] = {0.6787, 0.8952, 0.1826, 0};
    ck_assert_int_eq(plot_zoom_scale(lat, 4, &zr), 0);
    /* bizjet lat: the spiral 0.00883 beside roll 1.20 and Dutch roll 1.39 */
    double bj[] = {1.395, 1.203, 0.008829, NAN};
    ck_assert_int_eq(plot_zoom_scale(bj, 4, &zr), 1);
    assert_near(zr, 0.008829, 1e-12);
}
END_TEST

START_TEST(equal_scaling)
{
    double re[] = {-0.3719, -0.003289, -1.2}, im[] = {0.8875, 0.06723, 0};
    double aspects[] = {0.5, 1, 1.7, 3.2};
    for (int i = 0; i < 4; i++) {
        struct plot_view v;
        plot_splane_view(re, im, 3, aspects[i], &v);
        /* one unit is as long on both axes: wn arcs are circles */
        assert_near((v.xr - v.xl) / (v.yr - v.yl), aspects[i], 1e-12);
        assert_near(v.yl, -v.yr, 1e-15);
        ck_assert(v.xr > 0);
        for (int k = 0; k < 3; k++)
            ck_assert(re[k] > v.xl && re[k] < v.xr && im[k] < v.yr && -im[k] > v.yl);
    }
    /* every root at the origin: still a view */
    double z = 0;
    struct plot_view v;
    plot_splane_view(&z, &z, 1, 1.5, &v);
    ck_assert(v.xr > v.xl && v.yr > v.yl);
    assert_near((v.xr - v.xl) / (v.yr - v.yl), 1.5, 1e-12);
}
END_TEST

START_TEST(label_placement)
{
    /* ncsl lat on a 700 x 300 px panel over [-1, 0.2] x [-0.3, 0.3]: sway_yaw_slow at
     * -0.1826 and heading at 0 are 107 px apart, less than the 13 characters of the first */
    double W = 700, H = 300, cw = 6.3, ch = 14, mr = 6;
    double x[] = {-0.8952, -0.1826, 0, -0.05425}, y[] = {0, 0, 0, 0.6765 * 0.4};
    const char *name[] = {"sway_yaw_fast", "sway_yaw_slow", "heading", "roll_oscillation"};
    double pts[4][2];
    for (int i = 0; i < 4; i++) {
        pts[i][0] = (x[i] + 1) / 1.2 * W;
        pts[i][1] = (y[i] + 0.3) / 0.6 * H;
    }
    struct plot_box placed[4];
    for (int i = 0; i < 4; i++) {
        plot_place_label(placed, i, (const double(*)[2])pts, 4, mr, pts[i][0], pts[i][1],
                         (double)strlen(name[i]) * cw, ch, W, H, &placed[i]);
        struct plot_box b = placed[i];
        ck_assert(b.x >= 0 && b.y >= 0 && b.x + b.w <= W && b.y + b.h <= H);
        for (int j = 0; j < i; j++)
            ck_assert_msg(!plot_box_overlap(&b, &placed[j]), "%s over %s", name[i], name[j]);
        for (int j = 0; j < 4; j++) {
            struct plot_box m = {pts[j][0] - mr, pts[j][1] - mr, 2 * mr, 2 * mr};
            ck_assert_msg(!plot_box_overlap(&b, &m), "%s covers a root", name[i]);
        }
    }
    /* a crowded spot: labels stand off the marker (a leader line) rather than overlap */
    struct plot_box many[8];
    double p1[1][2] = {{350, 150}};
    int off = 0;
    for (int i = 0; i < 8; i++) {
        off |= plot_place_label(many, i, (const double(*)[2])p1, 1, mr, 350, 150, 80, ch, W, H,
                                &many[i]);
        for (int j = 0; j < i; j++)
            ck_assert(!plot_box_overlap(&many[i], &many[j]));
    }
    ck_assert(off);
    /* a crowded spot at the right edge (the F-16's ph_res roots): the stacked labels move
     * into the area, so none overlaps (centred on the root they would leave it) */
    struct plot_box edge[6];
    double p2[1][2] = {{W - 10, 150}};
    for (int i = 0; i < 6; i++) {
        plot_place_label(edge, i, (const double(*)[2])p2, 1, mr, W - 10, 150, 130, ch, W, H,
                         &edge[i]);
        ck_assert(edge[i].x >= 0 && edge[i].x + edge[i].w <= W);
        for (int j = 0; j < i; j++)
            ck_assert(!plot_box_overlap(&edge[i], &edge[j]));
    }
}
END_TEST

START_TEST(tick_steps)
{
    double a, b;
    /* a 150 px panel with 14 px text: at most 6 ticks (two lines apart) */
    double st = plot_ticks(-4.2, 5.7, 6, &a, &b);
    ck_assert((b - a) / st + 1 <= 6 + 1e-9);
    ck_assert(a <= -4.2 && b >= 5.7);
    st = plot_ticks(0, 0, 4, &a, &b); /* flat: a range around it */
    ck_assert(b > a && st > 0);
    st = plot_ticks(-0.0021, 0.00078, 3, &a, &b);
    ck_assert((b - a) / st + 1 <= 3 + 1e-9);
}
END_TEST

/* Modes with one pair and reals, for the scripts below. */
static void set_modes(struct modes *ms, int n, const char *const *names, const double *re,
                      const double *im)
{
    memset(ms, 0, sizeof *ms);
    ms->n = n;
    for (int i = 0; i < n; i++) {
        snprintf(ms->mode[i].name, MODE_NAME_MAX, "%s", names[i]);
        ms->mode[i].m = (struct mode_metrics){.re = re[i], .im = im[i], .wn = hypot(re[i], im[i])};
    }
}

START_TEST(splane_rows_zoom_caption)
{
    /* b747-like: lon (short period + phugoid) in row 0, lat in row 1 */
    struct modes lon, lat;
    const char *ln[] = {"short_period", "phugoid"}, *tn[] = {"dutch_roll", "roll", "spiral"};
    double lre[] = {-0.3719, -0.003289}, lim[] = {0.8875, 0.06723};
    double tre[] = {-0.03301, -0.5625, -0.007297}, tim[] = {0.9465, 0, 0};
    set_modes(&lon, 2, ln, lre, lim);
    set_modes(&lat, 3, tn, tre, tim);
    struct plot_roots r[2] = {{"lon", &lon, 0, 0}, {"lat", &lat, 1, 0}};
    struct plot_out po = {PT_PNG, "a.png", 1000, 750};
    struct strbuf sb = {0};
    long left;
    char *err = NULL;
    ck_assert_int_eq(plot_splane(&sb, &po, "b747", r, 2, &left, &err), 0);
    const char *s = sb_str(&sb);
    /* both full models labelled, each row zoomed near the origin, equal scales */
    ck_assert(strstr(s, "set label 'short_period'") && strstr(s, "set label 'phugoid'"));
    ck_assert(strstr(s, "set label 'dutch_roll'") && strstr(s, "set label 'spiral'"));
    ck_assert(strstr(s, "lon: near the origin") && strstr(s, "lat: near the origin"));
    ck_assert(strstr(s, "set size ratio -1"));
    /* the rays explained: the MIL-F-8785C Dutch-roll minimums */
    ck_assert(strstr(s, "ζ = 0.02, 0.08, 0.19, the MIL-F-8785C Dutch-roll minimum damping"));
    sb_free(&sb);
    /* prime system: the axes in s' */
    r[0].prime = 1;
    ck_assert_int_eq(plot_splane(&sb, &po, "nd", r, 1, &left, &err), 0);
    ck_assert(strstr(sb_str(&sb), "set xlabel 'real part (1/s'')'"));
    sb_free(&sb);
    /* text: a key of the letters */
    struct plot_out pd = {PT_DUMB, "a.txt", 79, 23};
    ck_assert_int_eq(plot_splane(&sb, &pd, "b747", r, 2, &left, &err), 0);
    ck_assert(strstr(sb_str(&sb), "'roots:  A lon'") && strstr(sb_str(&sb), "'roots:  B lat'"));
    sb_free(&sb);
}
END_TEST

START_TEST(time_input_legend_units)
{
    struct model mo;
    model_init(&mo, "lon_nd", 2, 1, HINT_GENERIC, "", "");
    const char *st[] = {"u", "q"}, *in[] = {"dS"};
    model_set_names(&mo, st, in);
    mo.time_unit_s = 4.87;
    double t[3] = {0, 1, 2}, x[6] = {0, 0, -0.001, 0.02, 0.0005, -0.01};
    struct sim_result res = {.n = 2, .npts = 3, .dt = 1, .t = t, .x = x};
    struct plot_series se = {"lon_nd", &mo, &res};
    struct plot_out po = {PT_PNG, "t.png", 1000, 750};
    struct plot_input pin = {SIM_DOUBLET, "dS", 2, 1, NULL, NULL};
    struct strbuf sb = {0};
    long left;
    char *err = NULL;
    const char *states[] = {"u", "q"};
    ck_assert_int_eq(plot_time_in(&sb, &po, "t", &se, 1, states, 2, 1, &pin, &left, &err), 0);
    const char *s = sb_str(&sb);
    /* the doublet drawn, the legend above the panels, the prime system's units */
    ck_assert(strstr(s, "$in << EOD\n0 2\n1 2\n1 -2\n2 -2\n2 0\n"));
    ck_assert(strstr(s, "set ylabel 'dS (deg)'"));
    ck_assert(strstr(s, "set key at screen 0.5,"));
    ck_assert(strstr(s, "set ylabel 'u (U0)'") && strstr(s, "set ylabel 'q (deg/s'')'"));
    ck_assert(strstr(s, "set xlabel 'time s'' = t U0/l'"));
    sb_free(&sb);
    /* text: a page per state, its name and unit in the title, the legend below */
    struct plot_out pd = {PT_DUMB, "t.txt", 99, 29};
    ck_assert_int_eq(plot_time_in(&sb, &pd, "t", &se, 1, states, 2, 1, &pin, &left, &err), 0);
    s = sb_str(&sb);
    ck_assert(strstr(s, "set title 'u (U0): t'") && strstr(s, "set title 'q (deg/s''): t'"));
    ck_assert(strstr(s, "set key below") && !strstr(s, "multiplot layout"));
    ck_assert(strstr(s, "set terminal dumb size 99,29"));
    sb_free(&sb);
    ck_assert_str_eq(plot_state_symbol("beta"), "β");
}
END_TEST

int main(void)
{
    Suite *s = suite_create("plot");
    TCase *tc = tcase_create("plot");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, quote_untrusted);
    tcase_add_test(tc, gnuplot_process);
    tcase_add_test(tc, quote_paths);
    tcase_add_test(tc, splane_nonfinite);
    tcase_add_test(tc, time_nonfinite_and_limits);
    tcase_add_test(tc, zoom_decision);
    tcase_add_test(tc, equal_scaling);
    tcase_add_test(tc, label_placement);
    tcase_add_test(tc, tick_steps);
    tcase_add_test(tc, splane_rows_zoom_caption);
    tcase_add_test(tc, time_input_legend_units);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
