/* test_hq.c - src/core/hq: the table of MIL-F-8785C limits (one row per class, category,
 * level and criterion, bands nested, every row sourced), the business jet and the Boeing
 * 747 graded against hand calculations from doc/theory.md §4, values exactly at the
 * boundaries, and the criteria that cannot be graded saying why. */
#include "core/hq.h"
#include "io/vehfile.h"
#include "testutil.h"

#include <string.h>

/* The analysis of a vehicle file of the source tree. */
static void load(const char *rel, struct analysis *an)
{
    struct vehicle *v;
    struct vehfile_error e;
    ck_assert_int_eq(vehfile_load_ident(srcpath(rel), &v, NULL, NULL, &e), 0);
    char *err = NULL;
    ck_assert_msg(analysis_build(v, an, &err) == 0, "%s", err ? err : "");
    vehicle_free(v);
}

/* The report of model name among n reports. */
static const struct hq_report *report_of(const struct hq_report *rep, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (!strcmp(rep[i].model, name))
            return &rep[i];
    ck_abort_msg("no report for %s", name);
    return NULL;
}

/* An input with only mode k, of the given metrics fields. */
static struct hq_input one_mode(enum hq_mode k, double re, double zeta, double wn)
{
    struct hq_input in;
    memset(&in, 0, sizeof in);
    in.n_alpha = NAN;
    in.has[k] = 1;
    in.m[k].re = re;
    in.m[k].zeta = zeta;
    in.m[k].wn = wn;
    return in;
}

/* Every (criterion, class, category, level) has at most one row; every row cites
 * MIL-F-8785C and MIL-STD-1797A or says where it comes from; the bands are nested (a
 * value inside a level's row is inside the rows of the worse levels; a level without a row
 * takes the requirement of the next worse level that has one). */
START_TEST(table_is_unambiguous_sourced_and_nested)
{
    for (int c = 0; c < HQ_NCRIT; c++)
        for (int k = 0; k < HQ_NCLASS; k++)
            for (int a = 0; a < HQ_NCAT; a++) {
                double lo[3], hi[3];
                int present[3];
                for (int L = 1; L <= 3; L++) {
                    int rows = 0;
                    lo[L - 1] = -INFINITY;
                    hi[L - 1] = INFINITY;
                    for (const struct hq_limit *l = hq_limits; l->crit != HQ_NCRIT; l++) {
                        if ((int)l->crit != c || l->level != L || !(l->classes & (1u << k)) ||
                            !(l->cats & (1u << a)))
                            continue;
                        rows++;
                        ck_assert_ptr_nonnull(strstr(l->source, "MIL-F-8785C"));
                        if (!isnan(l->lo))
                            lo[L - 1] = l->lo;
                        if (!isnan(l->hi))
                            hi[L - 1] = l->hi;
                    }
                    present[L - 1] = rows > 0;
                    ck_assert_msg(rows <= 1, "%s class %s cat %s level %d: %d rows",
                                  hq_criteria[c].name, hq_class_name(k), hq_category_name(a),
                                  L, rows);
                }
                for (int L = 1; L <= 3; L++)
                    for (int W = L + 1; W <= 3; W++)
                        ck_assert_msg(!present[L - 1] || !present[W - 1] ||
                                          (lo[L - 1] >= lo[W - 1] && hi[L - 1] <= hi[W - 1]),
                                      "%s class %s cat %s: level %d not inside level %d",
                                      hq_criteria[c].name, hq_class_name(k),
                                      hq_category_name(a), L, W);
            }
    /* the cited-everywhere rows: Dutch roll, roll, spiral, short-period zeta */
    for (const struct hq_limit *l = hq_limits; l->crit != HQ_NCRIT; l++)
        if (l->crit == HQ_DR_ZETA || l->crit == HQ_ROLL_TAU || l->crit == HQ_SPIRAL_T2)
            ck_assert_ptr_nonnull(strstr(l->source, "MIL-STD-1797A"));
}
END_TEST

/* The business jet (vehicles/bizjet.veh; Stengel, doc/theory.md §6): Dutch roll
 * -0.116 +- 1.39j, zeta 0.0832, wn 1.39, zeta wn = 0.116; roll -1.20 (tau_R = 1/1.20 =
 * 0.831 s); spiral +0.00883 (T2 = ln2/0.00883 = 78.5 s). By hand, doc/theory.md §4:
 *  Cat B (any class): zeta 0.0832 >= 0.08 -> L1 (margin 0.0032); zeta wn 0.116 < 0.15 but
 *    >= 0.05 -> L2 (margin 0.066, short of L1 by 0.034); wn 1.39 >= 0.4 -> L1 (0.99);
 *    tau_R 0.831 <= 1.4 -> L1 (0.569); T2 78.5 >= 20 -> L1 (58.5). Overall Level 2, not 1:
 *    zeta alone passes Level 1 but the Dutch roll's zeta wn does not.
 *  Cat C Class II-L: zeta wn 0.116 >= 0.10 -> L1, everything Level 1.
 *  Cat C Class I: zeta wn < 0.15 -> L2; wn 1.39 >= 1.0 -> L1.
 *  Cat A Class II-L: zeta 0.0832 < 0.19 -> L2; zeta wn < 0.35 -> L2; tau_R <= 1.4 -> L1;
 *    T2 >= 20 -> L1 (Table VIII: 20 s in every category of Classes II and III).
 * The Dutch-roll approximation dr (-0.132 +- 1.38j) grades beside it: zeta wn 0.132, L2 in
 * Cat B too (short of 0.15 by 0.018). */
START_TEST(bizjet_levels_by_hand)
{
    static struct analysis an;
    load("vehicles/bizjet.veh", &an);
    static struct hq_report rep[ANALYSIS_MAX_MODELS];
    int n = hq_grade_analysis(&an, HQ_CLASS_IIL, HQ_CAT_B, NAN, rep, ANALYSIS_MAX_MODELS);
    ck_assert_int_ge(n, 2);
    const struct hq_report *lat = report_of(rep, n, "lat"), *dr = report_of(rep, n, "dr");
    ck_assert_str_eq(lat->parent, "");
    ck_assert_str_eq(dr->parent, "lat");
    const struct hq_result *r = lat->r;
    assert_sig(r[HQ_DR_ZETA].value, 0.0832, 3);
    ck_assert_int_eq(r[HQ_DR_ZETA].level, 1);
    assert_near(r[HQ_DR_ZETA].margin, r[HQ_DR_ZETA].value - 0.08, 1e-15);
    assert_sig(r[HQ_DR_ZETA_WN].value, 0.116, 3);
    ck_assert_int_eq(r[HQ_DR_ZETA_WN].level, 2);
    assert_near(r[HQ_DR_ZETA_WN].margin, 0.066, 0.0005);
    assert_near(r[HQ_DR_ZETA_WN].to_better, -0.034, 0.0005);
    ck_assert_int_eq(r[HQ_DR_WN].level, 1);
    assert_near(r[HQ_DR_WN].margin, 1.39 - 0.4, 0.005);
    assert_near(r[HQ_ROLL_TAU].value, 1 / 1.20, 0.003);
    ck_assert_int_eq(r[HQ_ROLL_TAU].level, 1);
    assert_near(r[HQ_ROLL_TAU].margin, 1.4 - 1 / 1.20, 0.003);
    assert_near(r[HQ_SPIRAL_T2].value, log(2) / 0.00883, 0.01);
    ck_assert_int_eq(r[HQ_SPIRAL_T2].level, 1);
    assert_near(r[HQ_SPIRAL_T2].margin, log(2) / 0.00883 - 20, 0.01);
    ck_assert_int_eq(hq_mode_level(lat, HQ_M_DUTCH_ROLL), 2);
    ck_assert_int_eq(hq_mode_level(lat, HQ_M_ROLL), 1);
    ck_assert_int_eq(lat->level, 2);
    /* a lateral-only vehicle: no short period, no phugoid, no guess */
    ck_assert_int_eq(r[HQ_SP_ZETA].graded, 0);
    ck_assert_ptr_nonnull(strstr(r[HQ_SP_ZETA].why, "short_period"));
    ck_assert_int_eq(r[HQ_PH_ZETA].graded, 0);
    ck_assert_int_eq(r[HQ_RS_ZETA_WN].graded, 0);
    ck_assert_int_eq(hq_mode_level(lat, HQ_M_SHORT_PERIOD), 0);
    /* the approximation side by side */
    assert_sig(dr->r[HQ_DR_ZETA_WN].value, 0.132, 3);
    ck_assert_int_eq(dr->r[HQ_DR_ZETA_WN].level, 2);
    assert_near(dr->r[HQ_DR_ZETA_WN].to_better, -0.018, 0.0005);
    ck_assert_int_eq(dr->r[HQ_ROLL_TAU].graded, 0);
    /* Cat C II-L: Level 1 */
    n = hq_grade_analysis(&an, HQ_CLASS_IIL, HQ_CAT_C, NAN, rep, ANALYSIS_MAX_MODELS);
    lat = report_of(rep, n, "lat");
    ck_assert_int_eq(lat->r[HQ_DR_ZETA_WN].level, 1);
    assert_near(lat->r[HQ_DR_ZETA_WN].margin, 0.116 - 0.10, 0.0005);
    ck_assert_int_eq(lat->level, 1);
    /* Cat C Class I: zeta wn Level 2, wn Level 1 against 1.0 */
    n = hq_grade_analysis(&an, HQ_CLASS_I, HQ_CAT_C, NAN, rep, ANALYSIS_MAX_MODELS);
    lat = report_of(rep, n, "lat");
    ck_assert_int_eq(lat->r[HQ_DR_ZETA_WN].level, 2);
    ck_assert_int_eq(lat->r[HQ_DR_WN].level, 1);
    assert_near(lat->r[HQ_DR_WN].lo[0], 1.0, 0);
    assert_near(lat->r[HQ_DR_WN].margin, 0.39, 0.005);
    /* Cat A Class II-L */
    n = hq_grade_analysis(&an, HQ_CLASS_IIL, HQ_CAT_A, NAN, rep, ANALYSIS_MAX_MODELS);
    lat = report_of(rep, n, "lat");
    ck_assert_int_eq(lat->r[HQ_DR_ZETA].level, 2);
    assert_near(lat->r[HQ_DR_ZETA].to_better, 0.0832 - 0.19, 0.00005);
    ck_assert_int_eq(lat->r[HQ_DR_ZETA_WN].level, 2);
    ck_assert_int_eq(lat->r[HQ_ROLL_TAU].level, 1);
    ck_assert_int_eq(lat->r[HQ_SPIRAL_T2].level, 1);
    assert_near(lat->r[HQ_SPIRAL_T2].margin, log(2) / 0.00883 - 20, 0.01);
    ck_assert_int_eq(lat->level, 2);
}
END_TEST

/* The Boeing 747 at 40,000 ft, M 0.8 (vehicles/b747.veh; Etkin & Reid ch. 6), Class III,
 * Cat B (cruise). Roots of its matrices: short period -0.3719 +- 0.8875j (zeta 0.3865, wn
 * 0.9623), phugoid -0.00329 +- 0.0672j (zeta 0.0489), Dutch roll -0.0330 +- 0.9465j (zeta
 * 0.0349, wn 0.947), roll -0.5625 (tau_R 1.778 s), spiral -0.0073 (stable).
 * n/alpha = -Zalpha/g = -u0 Zw/g = 774 * 0.3151 / 32.2 = 7.574 g/rad, so
 * CAP = 0.9623^2 / 7.574 = 0.1223. By hand:
 *  short period zeta 0.3865 in [0.30, 2.00] -> L1 (margin 0.0865); CAP 0.1223 in
 *  [0.085, 3.6] -> L1 (margin 0.0373); wn: Cat B has no minimum -> L1; phugoid zeta
 *  0.0489 >= 0.04 -> L1 (margin 0.0089), stable: T2 passes.
 *  Dutch roll zeta 0.0349: < 0.08, >= 0.02 -> L2; zeta wn 0.0330 < 0.05 -> L3 (Level 3 has
 *  no zeta wn minimum: margin infinite; short of Level 2 by 0.0170); wn 0.947 -> L1; roll
 *  tau_R 1.778 in (1.4, 3.0] -> L2 (margin 1.222, short of L1 by 0.378). Overall: Level 3. */
START_TEST(b747_levels_by_hand)
{
    static struct analysis an;
    load("vehicles/b747.veh", &an);
    int lon = analysis_find(&an, "lon");
    ck_assert_int_ge(lon, 0);
    double n_alpha = -774 * MODEL_A(&an.model[lon], 1, 1) / 32.2;
    assert_near(n_alpha, 7.574, 0.0005);
    struct lon_derivs d = {.V = 774, .Zw = -0.3151, .g = 32.2};
    assert_near(hq_n_alpha(&d), n_alpha, 1e-12);
    assert_near(hq_n_alpha_model(&an.model[lon], 774, 32.2), n_alpha, 1e-12);
    ck_assert(isnan(hq_n_alpha_model(&an.model[lon], 0, 32.2)));
    ck_assert(isnan(hq_n_alpha_model(&an.model[analysis_find(&an, "lat")], 774, 32.2)));
    /* from derivatives: the model's A(w,w) = Zw/(1 - Zwdot) gives -Zalpha/g exactly when
     * Zwdot = 0, and 1/(1 - Zwdot) of it otherwise */
    struct lon_derivs d2 = {.V = 100, .g = 9.80665, .Zw = -0.8, .Mq = -1, .Xu = -0.02};
    struct model m2;
    analysis_lon_model(&d2, &m2);
    assert_near(hq_n_alpha(&d2), 100 * 0.8 / 9.80665, 1e-12);
    assert_near(hq_n_alpha_model(&m2, 100, 9.80665), hq_n_alpha(&d2), 1e-12);
    d2.Zwd = -0.05;
    analysis_lon_model(&d2, &m2);
    assert_near(hq_n_alpha_model(&m2, 100, 9.80665), hq_n_alpha(&d2) / 1.05, 1e-12);
    static struct hq_report rep[ANALYSIS_MAX_MODELS];
    int n = hq_grade_analysis(&an, HQ_CLASS_III, HQ_CAT_B, n_alpha, rep, ANALYSIS_MAX_MODELS);
    const struct hq_report *lo = report_of(rep, n, "lon"), *la = report_of(rep, n, "lat");
    ck_assert_int_eq(lo->r[HQ_SP_ZETA].level, 1);
    assert_near(lo->r[HQ_SP_ZETA].margin, 0.3865 - 0.30, 0.0002);
    assert_near(lo->r[HQ_SP_CAP].value, 0.9623 * 0.9623 / 7.574, 0.0002);
    ck_assert_int_eq(lo->r[HQ_SP_CAP].level, 1);
    assert_near(lo->r[HQ_SP_CAP].margin, 0.1223 - 0.085, 0.0002);
    ck_assert_int_eq(lo->r[HQ_SP_WN].level, 1);
    ck_assert_int_eq(lo->r[HQ_PH_ZETA].level, 1);
    assert_near(lo->r[HQ_PH_ZETA].margin, 0.0489 - 0.04, 0.0001);
    ck_assert_int_eq(lo->r[HQ_PH_T2].level, 1);
    ck_assert_msg(isinf(lo->r[HQ_PH_T2].value), "stable phugoid T2 infinite");
    ck_assert_int_eq(lo->level, 1);
    ck_assert_int_eq(la->r[HQ_DR_ZETA].level, 2);
    ck_assert_int_eq(la->r[HQ_DR_ZETA_WN].level, 3);
    ck_assert_msg(isinf(la->r[HQ_DR_ZETA_WN].margin), "no Level 3 zeta wn minimum");
    assert_near(la->r[HQ_DR_ZETA_WN].to_better, 0.0330 - 0.05, 0.0001);
    ck_assert_int_eq(la->r[HQ_DR_WN].level, 1);
    ck_assert_int_eq(la->r[HQ_ROLL_TAU].level, 2);
    assert_near(la->r[HQ_ROLL_TAU].margin, 3.0 - 1.778, 0.001);
    assert_near(la->r[HQ_ROLL_TAU].to_better, 1.4 - 1.778, 0.001);
    ck_assert_int_eq(la->r[HQ_SPIRAL_T2].level, 1);
    ck_assert_int_eq(la->level, 3);
    /* the short-period approximation beside the full model, and without n/alpha: no CAP */
    const struct hq_report *sp = report_of(rep, n, "sp");
    ck_assert_str_eq(sp->parent, "lon");
    ck_assert_int_eq(sp->r[HQ_SP_CAP].level, 1);
    n = hq_grade_analysis(&an, HQ_CLASS_III, HQ_CAT_B, NAN, rep, ANALYSIS_MAX_MODELS);
    lo = report_of(rep, n, "lon");
    ck_assert_int_eq(lo->r[HQ_SP_CAP].graded, 0);
    ck_assert_ptr_nonnull(strstr(lo->r[HQ_SP_CAP].why, "Zalpha"));
}
END_TEST

/* Values exactly at a boundary meet it (>= and <=, margin 0); the next double outside
 * drops a level with a tiny negative distance to the better band. */
START_TEST(exactly_at_the_limits)
{
    struct hq_report rep;
    /* Dutch roll Cat B: zeta 0.08, zeta wn 0.15, wn 0.4, all Level 1 with margin 0 */
    struct hq_input in = one_mode(HQ_M_DUTCH_ROLL, -0.15, 0.08, 0.4);
    hq_grade(&in, HQ_CLASS_III, HQ_CAT_B, &rep);
    for (int c = HQ_DR_ZETA; c <= HQ_DR_WN; c++) {
        ck_assert_int_eq(rep.r[c].level, 1);
        assert_near(rep.r[c].margin, 0, 0);
    }
    in = one_mode(HQ_M_DUTCH_ROLL, -nextafter(0.15, 0), nextafter(0.08, 0), nextafter(0.4, 0));
    hq_grade(&in, HQ_CLASS_III, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_DR_ZETA].level, 2);
    ck_assert_int_eq(rep.r[HQ_DR_ZETA_WN].level, 2);
    ck_assert(rep.r[HQ_DR_ZETA].to_better < 0 && rep.r[HQ_DR_ZETA].to_better > -1e-15);
    ck_assert_int_eq(rep.r[HQ_DR_WN].level, 4); /* wn 0.4 is the minimum at every level */
    ck_assert(rep.r[HQ_DR_WN].margin < 0 && rep.r[HQ_DR_WN].margin > -1e-15);
    ck_assert_int_eq(rep.level, 4);
    /* zeta 0 is Level 3 (margin 0); a negative zeta is worse than Level 3 */
    in = one_mode(HQ_M_DUTCH_ROLL, 0, 0, 1);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.r[HQ_DR_ZETA].level, 3);
    assert_near(rep.r[HQ_DR_ZETA].margin, 0, 0);
    assert_near(rep.r[HQ_DR_ZETA].to_better, -0.02, 0);
    in = one_mode(HQ_M_DUTCH_ROLL, 0.01, -0.01, 1);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.r[HQ_DR_ZETA].level, 4);
    assert_near(rep.r[HQ_DR_ZETA].margin, -0.01, 1e-17);
    /* roll: tau_R = 1/1 = 1.0 s is Level 1 for Cat A Class I (max 1.0); 2.0 s is Level 2
     * for Cat B (1.4 < 2.0 <= 3.0: margin 1.0, short of Level 1 by 0.6) */
    in = one_mode(HQ_M_ROLL, -1, 1, 1);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.r[HQ_ROLL_TAU].level, 1);
    assert_near(rep.r[HQ_ROLL_TAU].margin, 0, 0);
    in = one_mode(HQ_M_ROLL, -0.5, 1, 0.5);
    hq_grade(&in, HQ_CLASS_III, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_ROLL_TAU].level, 2);
    assert_near(rep.r[HQ_ROLL_TAU].margin, 1.0, 1e-15);
    assert_near(rep.r[HQ_ROLL_TAU].to_better, -0.6, 1e-15);
    /* a divergent roll mode never reaches any tau_R: worse than Level 3 */
    in = one_mode(HQ_M_ROLL, 0.1, -1, 0.1);
    hq_grade(&in, HQ_CLASS_III, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_ROLL_TAU].level, 4);
    ck_assert_ptr_nonnull(strstr(rep.r[HQ_ROLL_TAU].why, "does not converge"));
    /* spiral T2 = ln2/sigma: 10 s is Level 2 in Cat A (8 <= 10 < 12), margin 2, short of
     * Level 1 by 2; 5 s Level 3; 3 s worse (minimum 4 s) */
    static const double t2[] = {10, 5, 3};
    static const int want[] = {2, 3, 4};
    for (int i = 0; i < 3; i++) {
        in = one_mode(HQ_M_SPIRAL, log(2) / t2[i], -1, log(2) / t2[i]);
        hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
        ck_assert_int_eq(rep.r[HQ_SPIRAL_T2].level, want[i]);
        assert_near(rep.r[HQ_SPIRAL_T2].value, t2[i], 1e-12);
    }
    assert_near(rep.r[HQ_SPIRAL_T2].margin, 3 - 4, 1e-12);
    in = one_mode(HQ_M_SPIRAL, log(2) / 10, -1, log(2) / 10);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    assert_near(rep.r[HQ_SPIRAL_T2].margin, 2, 1e-12);
    assert_near(rep.r[HQ_SPIRAL_T2].to_better, -2, 1e-12);
    /* short period Cat A: zeta 1.30 Level 1, 1.5 Level 2 (above 1.30, short by 0.2; margin
     * to 2.00 is 0.5), 2.5 Level 3 (no maximum at Level 3), 0.1 worse than 0.15 */
    static const double zs[] = {1.30, 1.5, 2.5, 0.1};
    static const int wz[] = {1, 2, 3, 4};
    for (int i = 0; i < 4; i++) {
        in = one_mode(HQ_M_SHORT_PERIOD, -zs[i] * 2, zs[i], 2);
        hq_grade(&in, HQ_CLASS_IV, HQ_CAT_A, &rep);
        ck_assert_int_eq(rep.r[HQ_SP_ZETA].level, wz[i]);
        if (i == 1) {
            assert_near(rep.r[HQ_SP_ZETA].margin, 0.5, 1e-15);
            assert_near(rep.r[HQ_SP_ZETA].to_better, -0.2, 1e-15);
        }
    }
    /* CAP = wn^2/(n/alpha) Cat A: wn 2, n/alpha 10 -> 0.4 in [0.28, 3.6] L1; n/alpha 20 ->
     * 0.2 in [0.16, 0.28) L2 (margin 0.04, short by 0.08); n/alpha 40 -> 0.1 Level 3 (no
     * tabulated Level 3 band). wn 0.8: CAP L1 at n/alpha 1 but wsp 0.8 < 1.0 -> L2. */
    in = one_mode(HQ_M_SHORT_PERIOD, -1, 0.5, 2);
    static const double na[] = {10, 20, 40};
    static const int wc[] = {1, 2, 3};
    for (int i = 0; i < 3; i++) {
        in.n_alpha = na[i];
        hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
        assert_near(rep.r[HQ_SP_CAP].value, 4 / na[i], 1e-15);
        ck_assert_int_eq(rep.r[HQ_SP_CAP].level, wc[i]);
    }
    in.n_alpha = 20;
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    assert_near(rep.r[HQ_SP_CAP].margin, 0.04, 1e-15);
    assert_near(rep.r[HQ_SP_CAP].to_better, -0.08, 1e-15);
    in = one_mode(HQ_M_SHORT_PERIOD, -0.4, 0.5, 0.8);
    in.n_alpha = 1;
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.r[HQ_SP_CAP].level, 1);
    ck_assert_int_eq(rep.r[HQ_SP_WN].level, 2);
    assert_near(rep.r[HQ_SP_WN].to_better, 0.8 - 1.0, 1e-15);
    ck_assert_int_eq(hq_mode_level(&rep, HQ_M_SHORT_PERIOD), 2);
    /* phugoid: zeta 0 Level 2 (margin 0); unstable with T2 = 100 s Level 3; T2 = 30 s worse */
    in = one_mode(HQ_M_PHUGOID, 0, 0, 0.1);
    hq_grade(&in, HQ_CLASS_IIL, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_PH_ZETA].level, 2);
    assert_near(rep.r[HQ_PH_ZETA].margin, 0, 0);
    assert_near(rep.r[HQ_PH_ZETA].to_better, -0.04, 0);
    in = one_mode(HQ_M_PHUGOID, log(2) / 100, -0.05, 0.1);
    hq_grade(&in, HQ_CLASS_IIL, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_PH_ZETA].level, 3);
    /* T2 is tabulated at Level 3 only: met, it puts no limit on the level (1); the
     * phugoid's level is the worst of its criteria */
    ck_assert_int_eq(rep.r[HQ_PH_T2].level, 1);
    assert_near(rep.r[HQ_PH_T2].margin, 100 - 55, 1e-9);
    ck_assert_int_eq(hq_mode_level(&rep, HQ_M_PHUGOID), 3);
    ck_assert_int_eq(rep.level, 3);
    in = one_mode(HQ_M_PHUGOID, log(2) / 30, -0.05, 0.1);
    hq_grade(&in, HQ_CLASS_IIL, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_PH_T2].level, 4);
    assert_near(rep.r[HQ_PH_T2].margin, 30 - 55, 1e-9);
}
END_TEST

/* A coupled roll-spiral stands for roll and spiral (graded as roll_spiral.zeta_wn, Table
 * IX: 0.5/0.3/0.15 in Cat B and C) and is not permitted in Cat A; a Dutch roll split into
 * two real roots is not graded and says what the model has instead. */
START_TEST(roll_spiral_and_split_dutch_roll)
{
    struct hq_report rep;
    struct hq_input in = one_mode(HQ_M_ROLL_SPIRAL, -0.4, 0.5, 0.8);
    in.has[HQ_M_ROLL] = in.has[HQ_M_SPIRAL] = 1; /* even so: the pair governs */
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_RS_ZETA_WN].level, 2);
    assert_near(rep.r[HQ_RS_ZETA_WN].margin, 0.1, 1e-15);
    assert_near(rep.r[HQ_RS_ZETA_WN].to_better, -0.1, 1e-15);
    ck_assert_int_eq(rep.r[HQ_ROLL_TAU].graded, 0);
    ck_assert_ptr_nonnull(strstr(rep.r[HQ_ROLL_TAU].why, "roll_spiral"));
    ck_assert_int_eq(rep.r[HQ_SPIRAL_T2].graded, 0);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.r[HQ_RS_ZETA_WN].level, 4);
    ck_assert_ptr_nonnull(strstr(rep.r[HQ_RS_ZETA_WN].why, "Category A"));

    struct modes ms;
    memset(&ms, 0, sizeof ms);
    ms.n = 3;
    snprintf(ms.mode[0].name, MODE_NAME_MAX, "dutch_roll_fast");
    snprintf(ms.mode[1].name, MODE_NAME_MAX, "dutch_roll_slow");
    snprintf(ms.mode[2].name, MODE_NAME_MAX, "roll");
    ms.mode[2].m.re = -2;
    hq_input_from_modes(&ms, NAN, &in);
    ck_assert_int_eq(in.has[HQ_M_DUTCH_ROLL], 0);
    ck_assert_int_eq(in.has[HQ_M_ROLL], 1);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_DR_ZETA].graded, 0);
    ck_assert_ptr_nonnull(strstr(rep.r[HQ_DR_ZETA].why, "dutch_roll_fast and dutch_roll_slow"));
    ck_assert_int_eq(rep.r[HQ_ROLL_TAU].level, 1);
    assert_near(rep.r[HQ_ROLL_TAU].value, 0.5, 0);
    ck_assert_int_eq(rep.level, 1);
}
END_TEST

/* Class and category names read back; anything else is refused. */
START_TEST(class_and_category_names)
{
    enum hq_class c = HQ_CLASS_I;
    enum hq_category k = HQ_CAT_A;
    for (int i = 0; i < HQ_NCLASS; i++) {
        ck_assert_int_eq(hq_class_parse(hq_class_name((enum hq_class)i), &c), 0);
        ck_assert_int_eq(c, i);
    }
    ck_assert_int_eq(hq_class_parse("ii-l", &c), 0);
    ck_assert_int_eq(c, HQ_CLASS_IIL);
    ck_assert_int_eq(hq_class_parse("II", &c), -1);
    ck_assert_int_eq(hq_class_parse("V", &c), -1);
    ck_assert_int_eq(hq_category_parse("c", &k), 0);
    ck_assert_int_eq(k, HQ_CAT_C);
    ck_assert_int_eq(hq_category_parse("D", &k), -1);
    ck_assert_int_eq(hq_mode_parse("phugoid"), HQ_M_PHUGOID);
    ck_assert_int_eq(hq_mode_parse("heading"), -1);
    for (int q = 0; q < HQ_NCRIT; q++) {
        ck_assert_int_eq(hq_criterion_parse(hq_criteria[q].name), q);
        /* each criterion's name starts with its mode's */
        const char *dot = strchr(hq_criteria[q].name, '.');
        ck_assert_ptr_nonnull(dot);
        char mode[MODE_NAME_MAX];
        snprintf(mode, sizeof mode, "%.*s", (int)(dot - hq_criteria[q].name),
                 hq_criteria[q].name);
        ck_assert_int_eq(hq_mode_parse(mode), (int)hq_criteria[q].mode);
    }
    ck_assert_int_eq(hq_criterion_parse("dutch_roll.tau"), -1);
}
END_TEST

/* ---- [vehicle] class and category (src/core/params.h) ------------------------------- */

/* MIL-F-8785C Table VIII, every class and category at each limit: Level 1's minimum time
 * to double is 12 s for Classes I and IV in Category A and 20 s everywhere else (Classes I
 * and IV in B and C, Classes II and III in every category); Level 2's 8 s and Level 3's
 * 4 s everywhere. At a limit the level is met; a hair below, the level drops. */
START_TEST(spiral_table_viii_at_every_limit)
{
    for (int k = 0; k < HQ_NCLASS; k++)
        for (int a = 0; a < HQ_NCAT; a++) {
            int small = (k == HQ_CLASS_I || k == HQ_CLASS_IV) && a == HQ_CAT_A;
            const double lim[3] = {small ? 12 : 20, 8, 4};
            for (int L = 1; L <= 3; L++) {
                struct hq_report rep;
                double t2 = lim[L - 1];
                struct hq_input in = one_mode(HQ_M_SPIRAL, log(2) / t2, -1, log(2) / t2);
                /* exactly the limit (T2 recomputed from sigma: within 1 ulp of it) */
                in.m[HQ_M_SPIRAL].re = log(2) / nextafter(t2, INFINITY);
                hq_grade(&in, (enum hq_class)k, (enum hq_category)a, &rep);
                ck_assert_msg(rep.r[HQ_SPIRAL_T2].level == L, "class %s cat %s T2 %g: %d",
                              hq_class_name(k), hq_category_name(a), t2,
                              rep.r[HQ_SPIRAL_T2].level);
                assert_near(rep.r[HQ_SPIRAL_T2].lo[L - 1], t2, 0);
                in.m[HQ_M_SPIRAL].re = log(2) / (t2 * (1 - 1e-9));
                hq_grade(&in, (enum hq_class)k, (enum hq_category)a, &rep);
                ck_assert_msg(rep.r[HQ_SPIRAL_T2].level == L + 1, "class %s cat %s T2 < %g: %d",
                              hq_class_name(k), hq_category_name(a), t2,
                              rep.r[HQ_SPIRAL_T2].level);
            }
        }
}
END_TEST

/* An input whose criterion c measures value v (n/alpha 1 g/rad for the CAP). */
static struct hq_input measuring(enum hq_criterion c, double v)
{
    enum hq_mode k = hq_criteria[c].mode;
    struct hq_input in = one_mode(k, -1, 0.5, 1);
    struct mode_metrics *m = &in.m[k];
    in.n_alpha = 1;
    switch (c) {
    case HQ_DR_ZETA: case HQ_SP_ZETA: case HQ_PH_ZETA: m->zeta = v; break;
    case HQ_DR_ZETA_WN: case HQ_RS_ZETA_WN: m->re = -v; break;
    case HQ_DR_WN: case HQ_SP_WN: m->wn = v; break;
    case HQ_ROLL_TAU: m->re = -1 / v; break;
    case HQ_SPIRAL_T2: case HQ_PH_T2: m->re = log(2) / v; break;
    case HQ_SP_CAP: m->wn = sqrt(v); break;
    case HQ_SPEED_DIV_T2: case HQ_PITCH_DIV_T2:
        memset(&in, 0, sizeof in);
        in.n_alpha = NAN;
        in.lon = 1;
        in.nroot = 1;
        snprintf(in.root[0].name, sizeof in.root[0].name, "real");
        in.root[0].m.re = log(2) / v;
        in.root[0].m.wn = in.root[0].m.re;
        in.root[0].m.zeta = -1;
        in.root[0].speed = c == HQ_SPEED_DIV_T2;
        in.root[0].lon = 1;
        break;
    default: ck_abort_msg("criterion %d", c);
    }
    return in;
}

/* Every row of the table at its bounds, for every class and category it names: a value
 * on the bound (the exactly representable ones exactly, the computed ones - T2 = ln2/sigma,
 * tau = -1/sigma, CAP = wsp^2/(n/alpha) - within 1e-12 inside) meets the row's level, one
 * 1e-9 beyond misses it; a bound of infinity (no level admits it) is missed by any value. */
START_TEST(every_row_at_its_bounds)
{
    int checked = 0;
    for (const struct hq_limit *l = hq_limits; l->crit != HQ_NCRIT; l++)
        for (int k = 0; k < HQ_NCLASS; k++)
            for (int a = 0; a < HQ_NCAT; a++) {
                if (!(l->classes & (1u << k)) || !(l->cats & (1u << a)))
                    continue;
                for (int side = 0; side < 2; side++) {
                    double b = side ? l->hi : l->lo;
                    if (isnan(b))
                        continue;
                    struct hq_report rep;
                    const char *nm = hq_criteria[l->crit].name;
                    if (isinf(b)) {
                        struct hq_input in = measuring(l->crit, 1e6);
                        hq_grade(&in, (enum hq_class)k, (enum hq_category)a, &rep);
                        ck_assert_msg(rep.r[l->crit].level > l->level, "%s %s %s: never",
                                      nm, hq_class_name(k), hq_category_name(a));
                        checked++;
                        continue;
                    }
                    double in_v = side ? b * (1 - 1e-12) : b * (1 + 1e-12);
                    double out_v = side ? b * (1 + 1e-9) : b * (1 - 1e-9);
                    if (b == 0) /* the Level 3 zeta minimum of the Dutch roll */
                        in_v = 0, out_v = -1e-9;
                    struct hq_input in = measuring(l->crit, in_v);
                    hq_grade(&in, (enum hq_class)k, (enum hq_category)a, &rep);
                    ck_assert_msg(rep.r[l->crit].graded && rep.r[l->crit].level <= l->level,
                                  "%s %s %s at %g: level %d, row %d", nm, hq_class_name(k),
                                  hq_category_name(a), b, rep.r[l->crit].level, l->level);
                    in = measuring(l->crit, out_v);
                    hq_grade(&in, (enum hq_class)k, (enum hq_category)a, &rep);
                    ck_assert_msg(rep.r[l->crit].level > l->level,
                                  "%s %s %s beyond %g: level %d, row %d", nm, hq_class_name(k),
                                  hq_category_name(a), b, rep.r[l->crit].level, l->level);
                    checked++;
                }
            }
    ck_assert_int_gt(checked, 300);
}
END_TEST

/* A longitudinal input of one root (no named mode), speed- or pitch-dominated. */
static struct hq_input one_root(const char *name, double re, double im, int speed, int lon)
{
    struct hq_input in;
    memset(&in, 0, sizeof in);
    in.n_alpha = NAN;
    in.lon = lon;
    in.nroot = 1;
    snprintf(in.root[0].name, sizeof in.root[0].name, "%s", name);
    in.root[0].m.re = re;
    in.root[0].m.im = im;
    in.root[0].m.wn = sqrt(re * re + im * im);
    in.root[0].m.zeta = in.root[0].m.wn > 0 ? -re / in.root[0].m.wn : NAN;
    in.root[0].oscillatory = im > 0;
    in.root[0].speed = speed;
    in.root[0].lon = lon;
    return in;
}

/* Aperiodic divergences (MIL-F-8785C 3.2.1.1, 3.2.2.2): a speed divergence is Level 3 from
 * a time to double of 6 s, never 1 or 2, worse below 6 s; a pitch divergence is worse
 * than Level 3 however slow; a root no criterion reads leaves the level alone when
 * stable or neutral and makes it 4 when unstable, in a lateral model too. */
START_TEST(divergences_and_ungraded_roots)
{
    struct hq_report rep;
    struct hq_input in = one_root("real", log(2) / nextafter(6, INFINITY), 0, 1, 1);
    hq_grade(&in, HQ_CLASS_IV, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_SPEED_DIV_T2].level, 3);
    ck_assert_int_eq(rep.root[0].crit, HQ_SPEED_DIV_T2);
    ck_assert_int_eq(rep.root[0].level, 3);
    ck_assert_int_eq(rep.level, 3);
    ck_assert_int_eq(rep.r[HQ_PITCH_DIV_T2].level, 1); /* none of its kind */
    in = one_root("real", log(2) / (6 * (1 - 1e-9)), 0, 1, 1);
    hq_grade(&in, HQ_CLASS_IV, HQ_CAT_B, &rep);
    ck_assert_int_eq(rep.r[HQ_SPEED_DIV_T2].level, 4);
    ck_assert_int_eq(rep.level, 4);
    in = one_root("real", 1e-6, 0, 1, 1); /* T2 693,000 s: still never Level 1 or 2 */
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.level, 3);
    in = one_root("short_period_slow", 1e-6, 0, 0, 1);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.r[HQ_PITCH_DIV_T2].level, 4);
    ck_assert_int_eq(rep.root[0].crit, HQ_PITCH_DIV_T2);
    ck_assert_int_eq(rep.level, 4);
    ck_assert_ptr_nonnull(strstr(rep.r[HQ_PITCH_DIV_T2].why, "3.2.2.2"));
    /* stable and neutral roots no criterion reads: listed, no effect */
    in = one_root("real", -0.5, 0, 0, 1);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.root[0].crit, -1);
    ck_assert_int_eq(rep.root[0].level, 0);
    ck_assert_ptr_nonnull(strstr(rep.root[0].note, "ungraded: stable"));
    ck_assert_int_eq(rep.level, 1);
    in = one_root("heading", 0, 0, 0, 0);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_ptr_nonnull(strstr(rep.root[0].note, "ungraded: neutral"));
    ck_assert_int_eq(rep.level, 0);
    /* unstable, no criterion: a lateral real root, an unnamed pair */
    in = one_root("dutch_roll_slow", 0.01, 0, 0, 0);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.root[0].crit, -1);
    ck_assert_int_eq(rep.root[0].level, 4);
    ck_assert_ptr_nonnull(strstr(rep.root[0].note, "ungraded: unstable, no criterion"));
    ck_assert_int_eq(rep.level, 4);
    in = one_root("oscillatory", 0.01, 1, 0, 1);
    hq_grade(&in, HQ_CLASS_I, HQ_CAT_A, &rep);
    ck_assert_int_eq(rep.root[0].level, 4);
    ck_assert_int_eq(rep.level, 4);
    /* the F-16's default trim (xcg 0.35): lon's real root +0.0976 1/s, speed and attitude
     * dominated, T2 7.1 s: Level 3 */
    static struct analysis an;
    load("vehicles/f16.veh", &an);
    static struct hq_report r[ANALYSIS_MAX_MODELS];
    int n = hq_grade_analysis(&an, HQ_CLASS_IV, HQ_CAT_B, NAN, r, ANALYSIS_MAX_MODELS);
    const struct hq_report *lon = report_of(r, n, "lon");
    assert_sig(lon->r[HQ_SPEED_DIV_T2].value, 7.1, 2);
    ck_assert_int_eq(lon->r[HQ_SPEED_DIV_T2].level, 3);
    ck_assert_int_eq(lon->level, 3);
    ck_assert_int_eq(lon->nroot, an.modes[analysis_find(&an, "lon")].n);
}
END_TEST

/* The keys read as the indices of enum hq_class and enum hq_category (the choices of the
 * parameter table are in the enums' order), case-insensitively; unset they are NAN (no
 * default: the command must be told); a wrong word is an error naming the choices. */
START_TEST(vehicle_class_and_category_keys)
{
    static const char *const cls[] = {"I", "II-C", "ii-l", "III", "IV"};
    for (int i = 0; i < HQ_NCLASS; i++) {
        char text[200];
        snprintf(text, sizeof text,
                 "[vehicle]\nclass = %s\ncategory = %c\n[flight]\nV = 100\n"
                 "[lateral]\nNbeta = 1\nLp = -1\nNr = -0.1\n",
                 cls[i], "abcAB"[i]);
        struct vehicle *v = NULL;
        struct vehfile_error e = {0};
        ck_assert_msg(vehfile_parse(text, "t.veh", &v, &e) == 0, "%s", e.msg ? e.msg : "");
        enum hq_class c;
        enum hq_category k;
        ck_assert_int_eq(hq_class_parse(cls[i], &c), 0);
        ck_assert_int_eq(hq_category_parse((char[]){"abcAB"[i], 0}, &k), 0);
        assert_near(vehicle_get(v, P_CLASS), c, 0);
        assert_near(vehicle_get(v, P_CATEGORY), k, 0);
        vehicle_free(v);
    }
    struct vehicle *v = NULL;
    struct vehfile_error e = {0};
    ck_assert_int_eq(vehfile_parse("[vehicle]\nname = u\n[flight]\nV = 100\n[lateral]\n"
                                   "Nbeta = 1\n",
                                   "u.veh", &v, &e),
                     0);
    ck_assert_msg(isnan(vehicle_get(v, P_CLASS)) && isnan(vehicle_get(v, P_CATEGORY)),
                  "unset class and category have no default");
    vehicle_free(v);
    v = NULL;
    ck_assert_int_eq(vehfile_parse("[vehicle]\nclass = V\n", "w.veh", &v, &e), -1);
    ck_assert_ptr_nonnull(strstr(e.msg, "I II-C II-L III IV"));
    ck_assert_str_eq(e.where, "w.veh:2");
    vehfile_error_clear(&e);
}
END_TEST

int main(void)
{
    Suite *s = suite_create("hq");
    TCase *tc = tcase_create("hq");
    tcase_add_test(tc, table_is_unambiguous_sourced_and_nested);
    tcase_add_test(tc, bizjet_levels_by_hand);
    tcase_add_test(tc, b747_levels_by_hand);
    tcase_add_test(tc, exactly_at_the_limits);
    tcase_add_test(tc, spiral_table_viii_at_every_limit);
    tcase_add_test(tc, divergences_and_ungraded_roots);
    tcase_add_test(tc, every_row_at_its_bounds);
    tcase_add_test(tc, roll_spiral_and_split_dutch_roll);
    tcase_add_test(tc, class_and_category_names);
    tcase_add_test(tc, vehicle_class_and_category_keys);
    suite_add_tcase(s, tc);
    return run_suite(s);
}
