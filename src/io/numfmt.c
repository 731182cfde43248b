/* numfmt.c - shortest round-trip decimal digits of a double, without printf: the
 * digit-removal of Ulf Adams's Ryu (Adams 2018, "Ryu: fast float-to-string conversion",
 * PLDI '18, §3, the general case with its exactness flags) run on exact scaled values:
 * x, and the midpoints to its neighbours, times 10^k with k chosen so that they have 19
 * digits, computed as exact integer floors (128-bit products and shifts for the common
 * magnitudes, a small big-integer otherwise) instead of Ryu's tables of rounded powers.
 * Pure: no I/O, no allocation, no locale. */
#include "io/numfmt.h"

#include <math.h>
#include <string.h>

typedef unsigned __int128 u128;

static const uint64_t POW10[20] = {1ULL,
                                   10ULL,
                                   100ULL,
                                   1000ULL,
                                   10000ULL,
                                   100000ULL,
                                   1000000ULL,
                                   10000000ULL,
                                   100000000ULL,
                                   1000000000ULL,
                                   10000000000ULL,
                                   100000000000ULL,
                                   1000000000000ULL,
                                   10000000000000ULL,
                                   100000000000000ULL,
                                   1000000000000000ULL,
                                   10000000000000000ULL,
                                   100000000000000000ULL,
                                   1000000000000000000ULL,
                                   10000000000000000000ULL};

/* ---- a big unsigned integer, for the magnitudes a 128-bit product cannot hold ---------- */

/* 20 limbs of 64 bits: a 55-bit significand times 10^342 (the smallest subnormal's k), or
 * shifted left by 969 bits (the largest double's exponent), fits. */
#define BIG_LIMBS 20
struct big {
    int n;                 /* limbs in use */
    uint64_t d[BIG_LIMBS]; /* little-endian */
};

static void big_trim(struct big *b)
{
    while (b->n > 0 && b->d[b->n - 1] == 0)
        b->n--;
}

/* b *= m. */
static void big_mul(struct big *b, uint64_t m)
{
    u128 carry = 0;
    for (int i = 0; i < b->n; i++) {
        u128 t = (u128)b->d[i] * m + carry;
        b->d[i] = (uint64_t)t;
        carry = t >> 64;
    }
    if (carry)
        b->d[b->n++] = (uint64_t)carry;
}

/* b = floor(b / m) (m > 0); returns 1 when the division left a remainder. */
static int big_div(struct big *b, uint64_t m)
{
    u128 rem = 0;
    for (int i = b->n - 1; i >= 0; i--) {
        u128 cur = rem << 64 | b->d[i];
        b->d[i] = (uint64_t)(cur / m);
        rem = cur % m;
    }
    big_trim(b);
    return rem != 0;
}

/* b <<= s. */
static void big_shl(struct big *b, int s)
{
    int w = s / 64, r = s % 64;
    uint64_t t[BIG_LIMBS] = {0};
    for (int i = 0; i < b->n; i++) {
        t[i + w] |= b->d[i] << r;
        if (r && i + w + 1 < BIG_LIMBS)
            t[i + w + 1] |= b->d[i] >> (64 - r);
    }
    b->n = b->n + w + 1 < BIG_LIMBS ? b->n + w + 1 : BIG_LIMBS;
    memcpy(b->d, t, sizeof t);
    big_trim(b);
}

/* b = floor(b / 2^s); returns 1 when bits that were not 0 were shifted out. */
static int big_shr(struct big *b, int s)
{
    int w = s / 64, r = s % 64, sticky = 0;
    for (int i = 0; i < w && i < b->n; i++)
        sticky |= b->d[i] != 0;
    if (w >= b->n) {
        b->n = 0;
        return sticky;
    }
    if (r)
        sticky |= (b->d[w] & ((1ULL << r) - 1)) != 0;
    int n = b->n - w;
    for (int i = 0; i < n; i++) {
        uint64_t lo = b->d[i + w] >> r;
        uint64_t hi = r && i + w + 1 < b->n ? b->d[i + w + 1] << (64 - r) : 0;
        b->d[i] = lo | hi;
    }
    b->n = n;
    big_trim(b);
    return sticky;
}

/* ---- the digits --------------------------------------------------------------------- */

/* floor(m 2^e2 10^k) (less than 2^128 by the caller's choice of k) and, into *exact,
 * whether that floor is the value itself. */
static u128 scaled(uint64_t m, int e2, int k, int *exact)
{
    if (k >= 0 && k <= 21 && e2 < 0 && e2 > -128) {
        /* m < 2^55, 10^21 < 2^70: the product is exact in 128 bits */
        u128 p = k <= 19 ? POW10[k] : (u128)POW10[19] * POW10[k - 19];
        u128 v = (u128)m * p;
        int s = -e2;
        *exact = (v & (((u128)1 << s) - 1)) == 0;
        return v >> s;
    }
    if (k >= 0 && k <= 19 && e2 >= 0 && e2 < 64) {
        *exact = 1; /* an integer, below 2^70 here */
        return ((u128)m * POW10[k]) << e2;
    }
    struct big b = {1, {m}};
    int inexact = 0;
    for (int kk = k; kk > 0; kk -= 19)
        big_mul(&b, POW10[kk < 19 ? kk : 19]);
    if (e2 > 0)
        big_shl(&b, e2);
    else if (e2 < 0)
        inexact |= big_shr(&b, -e2);
    for (int kk = -k; kk > 0; kk -= 19)
        inexact |= big_div(&b, POW10[kk < 19 ? kk : 19]);
    *exact = !inexact;
    u128 v = b.n > 0 ? b.d[0] : 0;
    if (b.n > 1)
        v |= (u128)b.d[1] << 64;
    return v;
}

int numfmt_digits(double x, uint64_t *digits, int *exp10)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    uint64_t mant = bits & ((1ULL << 52) - 1);
    int bexp = (int)(bits >> 52 & 0x7ff);
    uint64_t m2 = bexp ? mant | 1ULL << 52 : mant;
    int e2 = (bexp ? bexp : 1) - 1075;
    /* x = mv 2^e2; the midpoints to the neighbours mp, mm (the one below is nearer above
     * a power of two, where the spacing halves) */
    int even = (m2 & 1) == 0, mmshift = mant != 0 || bexp <= 1;
    e2 -= 2;
    uint64_t mv = 4 * m2, mp = mv + 2, mm = mv - 1 - (uint64_t)mmshift;
    /* k: x 10^k of 19 digits. floor(log2 x) is exact; floor(log10 x) is E or E + 1 */
    int l2 = 63 - __builtin_clzll(mv) + e2;
    /* floor(l2 log10 2) or 1 off (78913 / 2^18 < log10 2; gcc's >> of a negative floors) */
    int E = (l2 * 78913) >> 18;
    int k = 18 - E, xr, xp, xm;
    u128 r = scaled(mv, e2, k, &xr);
    while (r >= POW10[19])
        r = scaled(mv, e2, --k, &xr);
    while (r < POW10[18])
        r = scaled(mv, e2, ++k, &xr);
    uint64_t vr = (uint64_t)r, vp = (uint64_t)scaled(mp, e2, k, &xp),
             vm = (uint64_t)scaled(mm, e2, k, &xm);
    /* the ends belong to x's interval when its significand is even (round-half-even reads
     * a midpoint back as the even neighbour) */
    int vm_tz = xm && even, vr_tz = xr, last = 0, removed = 0;
    if (!even && xp)
        vp--;
    for (;;) {
        uint64_t pd = vp / 10, md = vm / 10;
        if (pd <= md)
            break;
        uint64_t rd = vr / 10;
        vm_tz &= vm - 10 * md == 0;
        vr_tz &= last == 0;
        last = (int)(vr - 10 * rd);
        vr = rd;
        vp = pd;
        vm = md;
        removed++;
    }
    if (vm_tz)
        for (;;) {
            uint64_t md = vm / 10;
            if (vm - 10 * md != 0)
                break;
            uint64_t rd = vr / 10;
            vr_tz &= last == 0;
            last = (int)(vr - 10 * rd);
            vr = rd;
            vp /= 10;
            vm = md;
            removed++;
        }
    if (vr_tz && last == 5 && vr % 2 == 0)
        last = 4; /* exactly half way: to the even digit */
    uint64_t out = vr + ((vr == vm && !vm_tz) || last >= 5);
    int nd = 19 - removed; /* vr had 19 digits */
    if (out == POW10[nd])
        nd++; /* 99..9 rounded up */
    while (out % 10 == 0) {
        out /= 10;
        removed++;
        nd--;
    }
    *digits = out;
    *exp10 = removed - k;
    return nd;
}

/* ---- the text ------------------------------------------------------------------------ */

static const char DIGITS2[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                              "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                              "8081828384858687888990919293949596979899";

int numfmt_shortest(char *buf, double x)
{
    int n = 0;
    if (isnan(x)) {
        memcpy(buf, "nan", 4);
        return 3;
    }
    if (signbit(x))
        buf[n++] = '-';
    if (isinf(x)) {
        memcpy(buf + n, "inf", 4);
        return n + 3;
    }
    if (x == 0) {
        buf[n++] = '0';
        buf[n] = 0;
        return n;
    }
    double ax = fabs(x);
    if (ax < 1e15 && ax == (double)(uint64_t)ax) {
        /* a whole number below 10^15: its digits are the shortest, in fixed notation */
        uint64_t w = (uint64_t)ax;
        char t[20];
        int nt = 0;
        while (w) {
            t[nt++] = (char)('0' + w % 10);
            w /= 10;
        }
        while (nt)
            buf[n++] = t[--nt];
        buf[n] = 0;
        return n;
    }
    uint64_t d;
    int e10;
    int nd = numfmt_digits(x, &d, &e10);
    char dig[20];
    int left = nd;
    while (left >= 2) { /* two digits a division */
        int q = (int)(d % 100);
        d /= 100;
        dig[--left] = DIGITS2[2 * q + 1];
        dig[--left] = DIGITS2[2 * q];
    }
    if (left)
        dig[0] = (char)('0' + d);
    int E = e10 + nd - 1; /* |x| = d.ddd 10^E */
    if (E >= -5 && E < 16) {
        if (E >= 0) {
            for (int i = 0; i <= E; i++)
                buf[n++] = i < nd ? dig[i] : '0';
            if (nd > E + 1) {
                buf[n++] = '.';
                for (int i = E + 1; i < nd; i++)
                    buf[n++] = dig[i];
            }
        } else {
            buf[n++] = '0';
            buf[n++] = '.';
            for (int i = 0; i < -E - 1; i++)
                buf[n++] = '0';
            for (int i = 0; i < nd; i++)
                buf[n++] = dig[i];
        }
    } else {
        buf[n++] = dig[0];
        if (nd > 1) {
            buf[n++] = '.';
            for (int i = 1; i < nd; i++)
                buf[n++] = dig[i];
        }
        buf[n++] = 'e';
        buf[n++] = E < 0 ? '-' : '+';
        int a = E < 0 ? -E : E;
        if (a >= 100)
            buf[n++] = (char)('0' + a / 100);
        buf[n++] = (char)('0' + a / 10 % 10);
        buf[n++] = (char)('0' + a % 10);
    }
    buf[n] = 0;
    return n;
}
