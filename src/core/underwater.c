/* underwater.c - state spaces of an underwater vehicle from SNAME prime coefficients,
 * NCSL Report 287-76 (1976) Tables 2 (longitudinal) and 4 (lateral). Pure computation. */
#include "config.h"

#include "core/builders.h"
#include "base/err.h"
#include "num/linalg.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char SRC_NCSL[] = "NCSL Report 287-76 (1976), Tables 2 and 4";

/* x' = M^-1 K x + M^-1 F d in the prime system (F: n rows of m inputs), then dimensional
 * with D = diag(scales): x = D x', t = t' l/U0, so A = (U0/l) D A' D^-1 and B = (U0/l) D B'. */
static int finish(struct model *nd, struct model *dim, const double *M, const double *K,
                  const double *F, int n, int m, const double *scale, double rate, char **err)
{
    int w = n + m;
    double MK[MODEL_MAX_N * (MODEL_MAX_N + 2)], X[MODEL_MAX_N * (MODEL_MAX_N + 2)];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            MK[i * w + j] = K[i * n + j];
        for (int k = 0; k < m; k++)
            MK[i * w + n + k] = F[i * m + k];
    }
    if (num_solve(M, n, MK, w, X, err))
        return -1;
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            MODEL_A(nd, i, j) = X[i * w + j];
            MODEL_A(dim, i, j) = rate * scale[i] * X[i * w + j] / scale[j];
        }
        for (int k = 0; k < m; k++) {
            MODEL_B(nd, i, k) = X[i * w + n + k];
            MODEL_B(dim, i, k) = rate * scale[i] * X[i * w + n + k];
        }
    }
    return 0;
}

/* Gravity and buoyancy as hydrodynamic coefficients (prime system), NCSL 287-76 eqs.
 * (14)-(16): about a trim pitch attitude theta0 with wings level,
 *   X'theta = -(W'-B') cos theta0    Z'theta = -(W'-B') sin theta0
 *   Y'phi   =  (W'-B') cos theta0    Y'psi   =  (W'-B') sin theta0
 *   M'theta = B'z'B cos theta0 - B'x'B sin theta0
 *   K'phi   = B'z'B cos theta0       K'psi   = B'z'B sin theta0
 *   N'phi   = -B'x'B cos theta0      N'psi   = -B'x'B sin theta0
 * (the psi terms vanish in level trim, the report's tables drop them). Without B' in the
 * file the coefficients are the file's (psi terms zero). With B', W' defaults to the
 * weight of the mass, W' = m' g l/U0^2 (W = m g; m' = m/(rho l^3/2), W' = W/(rho l^2
 * U0^2/2)), and a theta or phi coefficient the file gives as well must agree with its
 * value from W', B', x'B, z'B to UW_GB_TOL (relative, or half a unit of the report's sixth
 * decimal), or it is an error naming both. */
#define UW_GB_TOL 0.005
struct gb {
    double xth, zth, mth;             /* X'theta, Z'theta, M'theta */
    double yphi, kphi, nphi;          /* Y'phi, K'phi, N'phi */
    double ypsi, kpsi, npsi;          /* Y'psi, K'psi, N'psi */
};

static int gravity_buoyancy(const struct vehicle *v, struct gb *g, char **err)
{
#define H(x) vehicle_get(v, P_H_##x)
    *g = (struct gb){.xth = H(XTHETA), .zth = H(ZTHETA), .mth = H(MTHETA), .yphi = H(YPHI),
                     .kphi = H(KPHI), .nphi = H(NPHI)};
    if (!v->isset[P_H_B]) {
        static const enum param_id need_b[] = {P_H_W, P_H_XB, P_H_ZB};
        for (size_t i = 0; i < sizeof need_b / sizeof need_b[0]; i++)
            if (v->isset[need_b[i]])
                return err_set(err, "%s in [hydrodynamic] needs B, the buoyancy (NCSL 287-76 "
                                    "eq. 16 takes W, B, xB and zB together)",
                               param_table[need_b[i]].name);
        return 0;
    }
    double U0 = vehicle_get(v, P_V), l = H(L);
    double W = v->isset[P_H_W] ? H(W) : H(M) * vehicle_get(v, P_G) * l / (U0 * U0);
    double B = H(B), xB = v->isset[P_H_XB] ? H(XB) : 0, zB = v->isset[P_H_ZB] ? H(ZB) : 0, th = vehicle_get(v, P_THETA0) * M_PI / 180;
    double c = cos(th), s = sin(th);
    struct gb f = {.xth = -(W - B) * c, .zth = -(W - B) * s, .mth = B * zB * c - B * xB * s,
                   .yphi = (W - B) * c, .kphi = B * zB * c, .nphi = -B * xB * c,
                   .ypsi = (W - B) * s, .kpsi = B * zB * s, .npsi = -B * xB * s};
    static const struct {
        enum param_id id;
        size_t off;
        const char *formula;
    } chk[] = {
        {P_H_XTHETA, offsetof(struct gb, xth), "-(W-B) cos theta0"},
        {P_H_ZTHETA, offsetof(struct gb, zth), "-(W-B) sin theta0"},
        {P_H_MTHETA, offsetof(struct gb, mth), "B zB cos theta0 - B xB sin theta0"},
        {P_H_YPHI, offsetof(struct gb, yphi), "(W-B) cos theta0"},
        {P_H_KPHI, offsetof(struct gb, kphi), "B zB cos theta0"},
        {P_H_NPHI, offsetof(struct gb, nphi), "-B xB cos theta0"},
    };
    for (size_t i = 0; i < sizeof chk / sizeof chk[0]; i++) {
        if (!v->isset[chk[i].id])
            continue;
        double given = v->val[chk[i].id], want = *(const double *)((const char *)&f + chk[i].off);
        if (fabs(given - want) > UW_GB_TOL * fabs(want) + 5e-7)
            return err_set(err,
                           "%s = %g in [hydrodynamic] disagrees with %s = %.6g from W' = %.6g, "
                           "B' = %.6g, xB = %g, zB = %g (NCSL 287-76 eq. 16): give one or the "
                           "other",
                           param_table[chk[i].id].name, given, chk[i].formula, want, W, B, xB,
                           zB);
    }
#undef H
    *g = f;
    return 0;
}

/* The underwater vehicle's models from [hydrodynamic] (NCSL 287-76 Tables 2 and 4):
 * dimensional lon [u, w, q, theta] x [dS] and lat [v, p, r, phi, psi] x [dR], and the same in
 * the prime system (lon_nd, lat_nd; time in l/U0). Returns 0, or -1 with *err. */
static int uw_models(const struct vehicle *v, struct model *lon, struct model *lat,
                     struct model *lon_nd, struct model *lat_nd, char **err)
{
    if (vehicle_hydro_check(v, err))
        return -1;
#define H(x) vehicle_get(v, P_H_##x)
    double U0 = vehicle_get(v, P_V), l = H(L), m = H(M), rate = U0 / l;
    struct gb g;
    if (gravity_buoyancy(v, &g, err))
        return -1;
    /* Table 2, variables u', w', theta with q = theta' (s' theta), input stern plane dS:
     * [(m'-X'udot)s' - X'u]u' - [X'wdot s' + X'w]w' - [X'qdot s'^2 + X'q s' + X'theta]theta
     * = X'dS dS, and likewise for Z and M; as M x' = K x' + F dS with x' = [u', w', q', theta] */
    static const char *const lst[] = {"u", "w", "q", "theta"};
    /* bow planes dB beside the stern planes when the file gives any of their coefficients
     * (the right-hand side of Table 2 gains a column: X'dB dB, Z'dB dB, M'dB dB) */
    int bow = v->isset[P_H_XDB] || v->isset[P_H_ZDB] || v->isset[P_H_MDB], nu = bow ? 2 : 1;
    model_init(lon, "lon", 4, nu, HINT_UW_LON, "underwater longitudinal (dimensional)", SRC_NCSL);
    model_init(lon_nd, "lon_nd", 4, nu, HINT_UW_LON,
               "underwater longitudinal, prime system (time in l/U0)", SRC_NCSL);
    static const char *const ds[] = {"dS", "dB"}, *const dr[] = {"dR"};
    model_set_names(lon, lst, ds);
    model_set_names(lon_nd, lst, ds);
    double Ml[16] = {m - H(XUDOT), -H(XWDOT), -H(XQDOT),        0,
                     -H(ZUDOT),    m - H(ZWDOT), -H(ZQDOT),     0,
                     -H(MUDOT),    -H(MWDOT),    H(IY) - H(MQDOT), 0,
                     0,            0,            0,             1};
    double Kl[16] = {H(XU), H(XW), H(XQ), g.xth, H(ZU), H(ZW), H(ZQ) + m, g.zth,
                     H(MU), H(MW), H(MQ), g.mth, 0,     0,     1,         0};
    double b0 = v->isset[P_H_XDB] ? H(XDB) : 0, b1 = v->isset[P_H_ZDB] ? H(ZDB) : 0,
           b2 = v->isset[P_H_MDB] ? H(MDB) : 0;
    double Fl1[4] = {H(XDS), H(ZDS), H(MDS), 0}, Fl2[8] = {H(XDS), b0, H(ZDS), b1, H(MDS), b2, 0, 0};
    double sl[4] = {U0, U0, rate, 1}; /* u = U0 u', w = U0 w', q = (U0/l) q' */
    if (finish(lon_nd, lon, Ml, Kl, bow ? Fl2 : Fl1, 4, nu, sl, rate, err))
        return -1;
    lon_nd->time_unit_s = l / U0; /* prime time s' = t U0/l (NCSL 287-76) */
    /* Table 4, variables v', phi, psi with p = phi', r = psi', input rudder dR:
     * [(m'-Y'vdot)s' - Y'v]v' + [-Y'pdot s'^2 - Y'p s' - Y'phi]phi
     *   + [-Y'rdot s'^2 + (m' - Y'r)s']psi = Y'dR dR, and likewise for K and N;
     * x' = [v', p', r', phi, psi] */
    static const char *const ast[] = {"v", "p", "r", "phi", "psi"};
    model_init(lat, "lat", 5, 1, HINT_UW_LAT, "underwater lateral (dimensional)", SRC_NCSL);
    model_init(lat_nd, "lat_nd", 5, 1, HINT_UW_LAT,
               "underwater lateral, prime system (time in l/U0)", SRC_NCSL);
    model_set_names(lat, ast, dr);
    model_set_names(lat_nd, ast, dr);
    double Ma[25] = {m - H(YVDOT), -H(YPDOT),           -H(YRDOT),           0, 0,
                     -H(KVDOT),    H(IX) - H(KPDOT),    -H(IXZ) - H(KRDOT),  0, 0,
                     -H(NVDOT),    -H(IXZ) - H(NPDOT),  H(IZ) - H(NRDOT),    0, 0,
                     0,            0,                   0,                   1, 0,
                     0,            0,                   0,                   0, 1};
    /* the psi column: the gravity-buoyancy terms of a climbing or diving trim (eq. 16) */
    double Ka[25] = {H(YV), H(YP), H(YR) - m, g.yphi, g.ypsi, H(KV), H(KP), H(KR), g.kphi, g.kpsi,
                     H(NV), H(NP), H(NR),     g.nphi, g.npsi, 0,     1,     0,     0,       0,
                     0,     0,     1,         0,       0};
    double Fa[5] = {H(YDR), H(KDR), H(NDR), 0, 0};
    double sa[5] = {U0, rate, rate, 1, 1};
#undef H
    lat_nd->time_unit_s = l / U0;
    return finish(lat_nd, lat, Ma, Ka, Fa, 5, 1, sa, rate, err);
}

/* Builder uw (core/builders.h): the four models of a vehicle with [hydrodynamic]
 * coefficients, the prime-system twins marked as such. */
int analysis_build_uw(struct analysis *an, struct analysis_ctx *cx, char **err)
{
    if (vehicle_lat_source(cx->v) != AXIS_HYDRO)
        return 0;
    _Static_assert(ANALYSIS_N_UW_FULL == 4, "uw_models fills lon, lat, lon_nd and lat_nd");
    struct model *m[ANALYSIS_N_UW_FULL];
    for (int i = 0; i < ANALYSIS_N_UW_FULL; i++)
        if (!(m[i] = analysis_slot(an, "")))
            return 0;
    if (uw_models(cx->v, m[0], m[1], m[2], m[3], err))
        return -1;
    an->prime[an->n - 2] = an->prime[an->n - 1] = 1; /* lon_nd, lat_nd */
    return 0;
}
