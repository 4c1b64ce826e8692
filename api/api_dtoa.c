/* api_dtoa.c - doubles to the shortest-or-near decimal that reads back as the same double (Grisu2).
 */
#include "api.h"
#include "api_pow10.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

/*
 * Grisu2 (Loitsch, "Printing floating-point numbers quickly and accurately with integers",
 * PLDI 2010): the digits always lie strictly inside the rounding interval of the double, so
 * strtod gives the double back exactly; they are the shortest in all but rare cases.
 */

typedef struct {
    uint64_t f;
    int e;
} diyfp;

#define DP_HIDDEN   (UINT64_C(1) << 52)
#define DP_SIG_MASK (DP_HIDDEN - 1)

static diyfp diy_mul(diyfp x, diyfp y) {
#if defined(__SIZEOF_INT128__)
    __extension__ typedef unsigned __int128 u128;
    u128 p = (u128)x.f * y.f;
    uint64_t hi = (uint64_t)(p >> 64), lo = (uint64_t)p;
    hi += lo >> 63; /* round */
    return (diyfp){hi, x.e + y.e + 64};
#else
    const uint64_t m32 = UINT64_C(0xffffffff);
    uint64_t a = x.f >> 32, b = x.f & m32, c = y.f >> 32, d = y.f & m32;
    uint64_t ac = a * c, bc = b * c, ad = a * d, bd = b * d;
    uint64_t tmp = (bd >> 32) + (ad & m32) + (bc & m32);
    tmp += UINT64_C(1) << 31; /* round */
    return (diyfp){ac + (ad >> 32) + (bc >> 32) + (tmp >> 32), x.e + y.e + 64};
#endif
}

static diyfp diy_normalize(diyfp x) {
    int s = __builtin_clzll(x.f);
    return (diyfp){x.f << s, x.e - s};
}

static diyfp diy_from_double(double v) {
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    int biased = (int)((u >> 52) & 0x7ff);
    uint64_t sig = u & DP_SIG_MASK;
    if (biased != 0) {
        return (diyfp){sig | DP_HIDDEN, biased - 1075};
    }
    return (diyfp){sig, -1074};
}

static void boundaries(diyfp v, diyfp *minus, diyfp *plus) {
    diyfp pl = {(v.f << 1) + 1, v.e - 1};
    while (!(pl.f & (DP_HIDDEN << 1))) {
        pl.f <<= 1;
        pl.e--;
    }
    pl.f <<= 10;
    pl.e -= 10;
    diyfp mi =
        (v.f == DP_HIDDEN) ? (diyfp){(v.f << 2) - 1, v.e - 2} : (diyfp){(v.f << 1) - 1, v.e - 1};
    mi.f <<= mi.e - pl.e;
    mi.e = pl.e;
    *minus = mi;
    *plus = pl;
}

static diyfp cached_power(int e, int *k10) {
    double dk = (-61 - e) * 0.30102999566398114 + 347;
    int k = (int)dk;
    if (dk - k > 0.0) {
        k++;
    }
    unsigned index = (unsigned)((k >> 3) + 1);
    *k10 = -(-348 + (int)(index << 3));
    return (diyfp){api_pow10_f[index], api_pow10_e[index]};
}

static const uint64_t pow10_u64[20] = {UINT64_C(1),
                                       UINT64_C(10),
                                       UINT64_C(100),
                                       UINT64_C(1000),
                                       UINT64_C(10000),
                                       UINT64_C(100000),
                                       UINT64_C(1000000),
                                       UINT64_C(10000000),
                                       UINT64_C(100000000),
                                       UINT64_C(1000000000),
                                       UINT64_C(10000000000),
                                       UINT64_C(100000000000),
                                       UINT64_C(1000000000000),
                                       UINT64_C(10000000000000),
                                       UINT64_C(100000000000000),
                                       UINT64_C(1000000000000000),
                                       UINT64_C(10000000000000000),
                                       UINT64_C(100000000000000000),
                                       UINT64_C(1000000000000000000),
                                       UINT64_C(10000000000000000000)};

static void grisu_round(char *buf, int len, uint64_t delta, uint64_t rest, uint64_t ten_kappa,
                        uint64_t wp_w) {
    while (rest < wp_w && delta - rest >= ten_kappa &&
           (rest + ten_kappa < wp_w || wp_w - rest > rest + ten_kappa - wp_w)) {
        buf[len - 1]--;
        rest += ten_kappa;
    }
}

static int count_digits32(uint32_t n) {
    return n < 10u           ? 1
           : n < 100u        ? 2
           : n < 1000u       ? 3
           : n < 10000u      ? 4
           : n < 100000u     ? 5
           : n < 1000000u    ? 6
           : n < 10000000u   ? 7
           : n < 100000000u  ? 8
           : n < 1000000000u ? 9
                             : 10;
}

static void digit_gen(diyfp w, diyfp mp, uint64_t delta, char *buf, int *len, int *k10) {
    diyfp one = {UINT64_C(1) << -mp.e, mp.e};
    uint64_t wp_w = mp.f - w.f;
    uint32_t p1 = (uint32_t)(mp.f >> -one.e);
    uint64_t p2 = mp.f & (one.f - 1);
    int kappa = count_digits32(p1);
    *len = 0;
    while (kappa > 0) {
        uint32_t d;
        switch (kappa) { /* constant divisors: the compiler turns them into multiplications */
            case 10:
                d = p1 / 1000000000u;
                p1 %= 1000000000u;
                break;
            case 9:
                d = p1 / 100000000u;
                p1 %= 100000000u;
                break;
            case 8:
                d = p1 / 10000000u;
                p1 %= 10000000u;
                break;
            case 7:
                d = p1 / 1000000u;
                p1 %= 1000000u;
                break;
            case 6:
                d = p1 / 100000u;
                p1 %= 100000u;
                break;
            case 5:
                d = p1 / 10000u;
                p1 %= 10000u;
                break;
            case 4:
                d = p1 / 1000u;
                p1 %= 1000u;
                break;
            case 3:
                d = p1 / 100u;
                p1 %= 100u;
                break;
            case 2:
                d = p1 / 10u;
                p1 %= 10u;
                break;
            default:
                d = p1;
                p1 = 0;
                break;
        }
        if (d != 0 || *len != 0) {
            buf[(*len)++] = (char)('0' + d);
        }
        kappa--;
        uint64_t tmp = ((uint64_t)p1 << -one.e) + p2;
        if (tmp <= delta) {
            *k10 += kappa;
            grisu_round(buf, *len, delta, tmp, pow10_u64[kappa] << -one.e, wp_w);
            return;
        }
    }
    for (;;) {
        p2 *= 10;
        delta *= 10;
        char d = (char)(p2 >> -one.e);
        if (d != 0 || *len != 0) {
            buf[(*len)++] = (char)('0' + d);
        }
        p2 &= one.f - 1;
        kappa--;
        if (p2 < delta) {
            *k10 += kappa;
            int index = -kappa;
            grisu_round(buf, *len, delta, p2, one.f, wp_w * (index < 20 ? pow10_u64[index] : 0));
            return;
        }
    }
}

/* Digits (no leading zeros) and decimal exponent with v = digits * 10^k10, for v > 0. */
static int grisu2(double v, char *buf, int *k10) {
    diyfp w_m, w_p, dv = diy_from_double(v);
    boundaries(dv, &w_m, &w_p);
    diyfp c_mk = cached_power(w_p.e, k10);
    diyfp w = diy_mul(diy_normalize(dv), c_mk);
    diyfp wp = diy_mul(w_p, c_mk), wm = diy_mul(w_m, c_mk);
    wm.f++;
    wp.f--;
    int len;
    digit_gen(w, wp, wp.f - wm.f, buf, &len, k10);
    return len;
}

static size_t write_exponent(char *out, int e) {
    size_t n = 0;
    if (e < 0) {
        out[n++] = '-';
        e = -e;
    }
    if (e >= 100) {
        out[n++] = (char)('0' + e / 100);
        e %= 100;
        out[n++] = (char)('0' + e / 10);
    } else if (e >= 10) {
        out[n++] = (char)('0' + e / 10);
    }
    out[n++] = (char)('0' + e % 10);
    return n;
}

size_t api_format_double(double v, char out[API_DOUBLE_MAX]) {
    size_t n = 0;
    if (!isfinite(v)) {
        memcpy(out, "null", 4);
        return 4;
    }
    if (signbit(v)) {
        out[n++] = '-';
        v = -v;
    }
    if (v == 0.0) {
        out[n++] = '0';
        return n;
    }
    char digits[24];
    int k10;
    int len = grisu2(v, digits, &k10);
    int kk = len + k10; /* v = 0.d1d2... * 10^kk */
    if (len <= kk && kk <= 21) {
        memcpy(out + n, digits, (size_t)len);
        n += (size_t)len;
        for (int i = len; i < kk; i++) {
            out[n++] = '0';
        }
    } else if (0 < kk && kk <= 21) {
        memcpy(out + n, digits, (size_t)kk);
        n += (size_t)kk;
        out[n++] = '.';
        memcpy(out + n, digits + kk, (size_t)(len - kk));
        n += (size_t)(len - kk);
    } else if (-6 < kk && kk <= 0) {
        out[n++] = '0';
        out[n++] = '.';
        for (int i = kk; i < 0; i++) {
            out[n++] = '0';
        }
        memcpy(out + n, digits, (size_t)len);
        n += (size_t)len;
    } else {
        out[n++] = digits[0];
        if (len > 1) {
            out[n++] = '.';
            memcpy(out + n, digits + 1, (size_t)(len - 1));
            n += (size_t)(len - 1);
        }
        out[n++] = 'e';
        n += write_exponent(out + n, kk - 1);
    }
    return n;
}
