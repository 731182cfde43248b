/* atmos.c - U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, Table 4 and eqs. 18, 33a,
 * 33b, 42, 50): layers of linear temperature in geopotential altitude H = r0 z/(r0 + z);
 * pressure by the hydrostatic equation in each layer; rho = p M0/(R* T); a = sqrt(gamma R T). */
#include "config.h"

#include "core/atmos.h"
#include "base/err.h"

#include <math.h>

#define R0 6356766.0      /* effective earth radius for geopotential, m (1976 eq. 18) */
#define G0 9.80665        /* m/s^2 */
#define RAIR 287.05287    /* R* / M0 = 8314.32/28.9644, J/(kg K) */
#define GAMMA 1.4         /* ratio of specific heats of air */
#define FT 0.3048         /* m per ft (exact) */
#define SLUG_FT3 515.378818 /* kg/m^3 per slug/ft^3 */
#define PSF 47.880259     /* Pa per lbf/ft^2 */

/* Layer bases: geopotential altitude (m), temperature (K), lapse rate (K/m), pressure (Pa)
 * (1976 Table 4; base pressures from eqs. 33a/33b as tabulated). */
static const double LAYER[5][4] = {
    {0.0, 288.15, -0.0065, 101325.0},
    {11000.0, 216.65, 0.0, 22632.06},
    {20000.0, 216.65, 0.0010, 5474.889},
    {32000.0, 228.65, 0.0028, 868.0187},
    {47000.0, 270.65, 0.0, 110.9063},
};

int atmos_1976(double h, int us, struct atmos *out, char **err)
{
    double z = us ? h * FT : h;
    if (!isfinite(z))
        return err_set(err, "altitude must be a finite number");
    double H = R0 * z / (R0 + z);
    if (H < -5000.0 || H > 47000.0)
        return err_set(err, "altitude %g %s lies outside the 1976 standard atmosphere's "
                            "layers used here (-5 km to 47 km)", h, us ? "ft" : "m");
    int k = 0;
    while (k < 3 && H >= LAYER[k + 1][0])
        k++;
    double Hb = LAYER[k][0], Tb = LAYER[k][1], L = LAYER[k][2], pb = LAYER[k][3];
    double T = Tb + L * (H - Hb), p;
    if (L != 0) /* eq. 33a: p = pb [Tb/(Tb + L (H - Hb))]^(g0 M0/(R* L)) */
        p = pb * pow(Tb / T, G0 / (RAIR * L));
    else /* eq. 33b: p = pb exp[-g0 M0 (H - Hb)/(R* Tb)] */
        p = pb * exp(-G0 * (H - Hb) / (RAIR * Tb));
    double rho = p / (RAIR * T), a = sqrt(GAMMA * RAIR * T); /* eqs. 42, 50 */
    out->T = T;
    out->p = us ? p / PSF : p;
    out->rho = us ? rho / SLUG_FT3 : rho;
    out->a = us ? a / FT : a;
    return 0;
}

int atmos_adc(double h, int us, struct atmos *out, char **err)
{
    double hf = us ? h : h / FT;
    if (!isfinite(hf) || hf < -5000.0 / FT || hf > 30000.0 / FT)
        return err_set(err, "altitude %g %s lies outside the range of Stevens & Lewis's "
                            "air-data computer used here (-5 km to 30 km)", h, us ? "ft" : "m");
    /* Stevens & Lewis, 2nd ed., §3.6, subroutine ADC */
    double tfac = 1.0 - 0.703e-5 * hf;
    double TR = hf >= 35000.0 ? 390.0 : 519.0 * tfac;
    double rho = 2.377e-3 * pow(tfac, 4.14), a = sqrt(1.4 * 1716.3 * TR), p = 1715.0 * rho * TR;
    out->T = TR * 5.0 / 9.0;
    out->p = us ? p : p * PSF;
    out->rho = us ? rho : rho * SLUG_FT3;
    out->a = us ? a : a * FT;
    return 0;
}
