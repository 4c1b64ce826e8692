/* api_dtoa.c - doubles to the shortest decimal that reads back as the same double (Ryu). */
#include "api_base.h"
#include "api_ryu_tables.h"

#include <stdbool.h>
#include <stdint.h>
#include <string.h>

/*
 * Ryu (Ulf Adams, "Ryū: fast float-to-string conversion", PLDI 2018), written here from the
 * paper's algorithm: the decimal interval of the values that round to the double is scaled by a
 * 125-bit power of 5 (api_ryu_tables.h, generated with exact integers), and digits are removed
 * while the interval's ends still differ. The result is the shortest digit string inside the
 * interval and, among those, the one closest to the double (ties to even): the same digits as
 * Python's repr and as David Gay's dtoa in mode 0 (tests/unit/shortest.py checks that).
 */

#define MANTISSA_BITS 52
#define EXPONENT_BIAS 1023

__extension__ typedef unsigned __int128 u128;

static uint32_t pow5_bits(int32_t e) { /* ceil(log2(5^e)), 1 for e = 0; valid for e <= 3528 */
    return (((uint32_t)e * 1217359u) >> 19) + 1u;
}

static uint32_t log10_pow2(int32_t e) { /* floor(log10(2^e)), 0 <= e <= 1650 */
    return ((uint32_t)e * 78913u) >> 18;
}

static uint32_t log10_pow5(int32_t e) { /* floor(log10(5^e)), 0 <= e <= 2620 */
    return ((uint32_t)e * 732923u) >> 20;
}

static uint32_t pow5_factor(uint64_t v) {
    uint32_t count = 0;
    while (v % 5 == 0) {
        v /= 5;
        count++;
    }
    return count;
}

static bool multiple_of_pow5(uint64_t v, uint32_t p) {
    return pow5_factor(v) >= p;
}

static bool multiple_of_pow2(uint64_t v, uint32_t p) {
    return (v & ((UINT64_C(1) << p) - 1)) == 0;
}

/* (m * mul) >> j for a 125-bit mul given as {low, high} halves; j >= 64. */
static uint64_t mul_shift(uint64_t m, const uint64_t mul[2], int32_t j) {
    u128 low = (u128)m * mul[0], high = (u128)m * mul[1];
    return (uint64_t)(((low >> 64) + high) >> (j - 64));
}

typedef struct {
    uint64_t digits;  /* no trailing zeros unless it is the whole number */
    int32_t exponent; /* value = digits * 10^exponent */
} decimal;

/* The shortest decimal of a positive finite double given by its raw fields. */
static decimal shortest(uint64_t ieee_mantissa, uint32_t ieee_exponent) {
    int32_t e2;
    uint64_t m2;
    if (ieee_exponent == 0) {
        e2 = 1 - EXPONENT_BIAS - MANTISSA_BITS - 2;
        m2 = ieee_mantissa;
    } else {
        e2 = (int32_t)ieee_exponent - EXPONENT_BIAS - MANTISSA_BITS - 2;
        m2 = (UINT64_C(1) << MANTISSA_BITS) | ieee_mantissa;
    }
    bool accept_bounds = (m2 & 1) == 0; /* round-half-even reading includes the interval's ends */
    uint64_t mv = 4 * m2;
    uint32_t mm_shift = ieee_mantissa != 0 || ieee_exponent <= 1;
    uint64_t vr, vp, vm;
    int32_t e10;
    bool vm_trailing_zeros = false, vr_trailing_zeros = false;
    if (e2 >= 0) {
        uint32_t q = log10_pow2(e2) - (e2 > 3);
        e10 = (int32_t)q;
        int32_t k = API_RYU_POW5_BITS + (int32_t)pow5_bits((int32_t)q) - 1;
        int32_t i = -e2 + (int32_t)q + k;
        vr = mul_shift(mv, api_ryu_pow5_inv[q], i);
        vp = mul_shift(mv + 2, api_ryu_pow5_inv[q], i);
        vm = mul_shift(mv - 1 - mm_shift, api_ryu_pow5_inv[q], i);
        if (q <= 21) {
            if (mv % 5 == 0) {
                vr_trailing_zeros = multiple_of_pow5(mv, q);
            } else if (accept_bounds) {
                vm_trailing_zeros = multiple_of_pow5(mv - 1 - mm_shift, q);
            } else {
                vp -= multiple_of_pow5(mv + 2, q);
            }
        }
    } else {
        uint32_t q = log10_pow5(-e2) - (-e2 > 1);
        e10 = (int32_t)q + e2;
        int32_t i = -e2 - (int32_t)q;
        int32_t k = (int32_t)pow5_bits(i) - API_RYU_POW5_BITS;
        int32_t j = (int32_t)q - k;
        vr = mul_shift(mv, api_ryu_pow5[i], j);
        vp = mul_shift(mv + 2, api_ryu_pow5[i], j);
        vm = mul_shift(mv - 1 - mm_shift, api_ryu_pow5[i], j);
        if (q <= 1) {
            vr_trailing_zeros = true;
            if (accept_bounds) {
                vm_trailing_zeros = mm_shift == 1;
            } else {
                --vp;
            }
        } else if (q < 63) {
            vr_trailing_zeros = multiple_of_pow2(mv, q);
        }
    }
    int32_t removed = 0;
    uint64_t output;
    if (vm_trailing_zeros || vr_trailing_zeros) { /* the rare exact cases */
        uint32_t last = 0;
        while (vp / 10 > vm / 10) {
            vm_trailing_zeros &= vm % 10 == 0;
            vr_trailing_zeros &= last == 0;
            last = (uint32_t)(vr % 10);
            vr /= 10;
            vp /= 10;
            vm /= 10;
            removed++;
        }
        if (vm_trailing_zeros) {
            while (vm % 10 == 0) {
                vr_trailing_zeros &= last == 0;
                last = (uint32_t)(vr % 10);
                vr /= 10;
                vp /= 10;
                vm /= 10;
                removed++;
            }
        }
        if (vr_trailing_zeros && last == 5 && vr % 2 == 0) {
            last = 4; /* exactly halfway: round to even */
        }
        output = vr + ((vr == vm && (!accept_bounds || !vm_trailing_zeros)) || last >= 5);
    } else {
        bool round_up = false;
        if (vp / 100 > vm / 100) { /* two digits at a time, the usual case */
            round_up = vr % 100 >= 50;
            vr /= 100;
            vp /= 100;
            vm /= 100;
            removed += 2;
        }
        while (vp / 10 > vm / 10) {
            round_up = vr % 10 >= 5;
            vr /= 10;
            vp /= 10;
            vm /= 10;
            removed++;
        }
        output = vr + (vr == vm || round_up);
    }
    return (decimal){output, e10 + removed};
}

/* Integers below 2^53 are their own shortest form (trailing zeros moved to the exponent). */
static bool small_integer(uint64_t ieee_mantissa, uint32_t ieee_exponent, decimal *out) {
    uint64_t m2 = (UINT64_C(1) << MANTISSA_BITS) | ieee_mantissa;
    int32_t e2 = (int32_t)ieee_exponent - EXPONENT_BIAS - MANTISSA_BITS;
    if (e2 > 0 || e2 < -MANTISSA_BITS) {
        return false;
    }
    uint64_t mask = (UINT64_C(1) << -e2) - 1;
    if ((m2 & mask) != 0) {
        return false;
    }
    out->digits = m2 >> -e2;
    out->exponent = 0;
    while (out->digits % 10 == 0) {
        out->digits /= 10;
        out->exponent++;
    }
    return true;
}

static const char two_digits[200] = {
    '0', '0', '0', '1', '0', '2', '0', '3', '0', '4', '0', '5', '0', '6', '0', '7', '0', '8', '0',
    '9', '1', '0', '1', '1', '1', '2', '1', '3', '1', '4', '1', '5', '1', '6', '1', '7', '1', '8',
    '1', '9', '2', '0', '2', '1', '2', '2', '2', '3', '2', '4', '2', '5', '2', '6', '2', '7', '2',
    '8', '2', '9', '3', '0', '3', '1', '3', '2', '3', '3', '3', '4', '3', '5', '3', '6', '3', '7',
    '3', '8', '3', '9', '4', '0', '4', '1', '4', '2', '4', '3', '4', '4', '4', '5', '4', '6', '4',
    '7', '4', '8', '4', '9', '5', '0', '5', '1', '5', '2', '5', '3', '5', '4', '5', '5', '5', '6',
    '5', '7', '5', '8', '5', '9', '6', '0', '6', '1', '6', '2', '6', '3', '6', '4', '6', '5', '6',
    '6', '6', '7', '6', '8', '6', '9', '7', '0', '7', '1', '7', '2', '7', '3', '7', '4', '7', '5',
    '7', '6', '7', '7', '7', '8', '7', '9', '8', '0', '8', '1', '8', '2', '8', '3', '8', '4', '8',
    '5', '8', '6', '8', '7', '8', '8', '8', '9', '9', '0', '9', '1', '9', '2', '9', '3', '9', '4',
    '9', '5', '9', '6', '9', '7', '9', '8', '9', '9'};

static const uint64_t pow10_table[18] = {UINT64_C(1),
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
                                         UINT64_C(100000000000000000)};

static int decimal_length(uint64_t v) { /* 0 < v < 10^17: log10 from the bit length, corrected */
    int len = ((64 - __builtin_clzll(v)) * 1233) >> 12; /* 1233 / 4096 ~ log10(2) */
    return len + (v >= pow10_table[len]);
}

static void write_pair(char *out, uint32_t v) { /* v < 100 */
    memcpy(out, two_digits + 2 * v, 2);
}

static void write_eight(char *out, uint32_t v) { /* exactly eight digits, two independent halves */
    uint32_t hi = v / 10000, lo = v % 10000;
    write_pair(out, hi / 100);
    write_pair(out + 2, hi % 100);
    write_pair(out + 4, lo / 100);
    write_pair(out + 6, lo % 100);
}

/* The len decimal digits of v into out[0..len). */
static void write_digits(char *out, uint64_t v, int len) {
    int i = len;
    while (i > 8) {
        uint64_t q = v / 100000000u;
        write_eight(out + i - 8, (uint32_t)(v - q * 100000000u));
        v = q;
        i -= 8;
    }
    uint32_t w = (uint32_t)v;
    while (i >= 2) {
        i -= 2;
        write_pair(out + i, w % 100);
        w /= 100;
    }
    if (i == 1) {
        out[0] = (char)('0' + w);
    }
}

static size_t write_exponent(char *out, int e) {
    size_t n = 0;
    out[n++] = 'e';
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
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    uint64_t ieee_mantissa = bits & ((UINT64_C(1) << MANTISSA_BITS) - 1);
    uint32_t ieee_exponent = (uint32_t)((bits >> MANTISSA_BITS) & 0x7ffu);
    size_t n = 0;
    if (ieee_exponent == 0x7ffu) {
        memcpy(out, "null", 4);
        return 4;
    }
    if (bits >> 63) {
        out[n++] = '-';
    }
    if (ieee_exponent == 0 && ieee_mantissa == 0) {
        out[n++] = '0';
        return n;
    }
    decimal d;
    if (!small_integer(ieee_mantissa, ieee_exponent, &d)) {
        d = shortest(ieee_mantissa, ieee_exponent);
    }
    int len = decimal_length(d.digits);
    int kk = len + d.exponent; /* v = 0.d1d2... * 10^kk, as ECMAScript's Number::toString */
    /* the shortest digits of a double: at most 17, and its decimal exponent within a double's;
     * then the longest layout, -0.00000ddd...d or -d.ddd...de-308, fits API_DOUBLE_MAX */
    SYNC_ASSERT(len >= 1 && len <= 17 && kk >= -323 && kk <= 309);
    char *o = out + n;
    if (len <= kk && kk <= 21) { /* an integer: digits then zeros */
        write_digits(o, d.digits, len);
        memset(o + len, '0', (size_t)(kk - len));
        return n + (size_t)kk;
    }
    if (0 < kk && kk <= 21) { /* a point inside the digits */
        write_digits(o + 1, d.digits, len);
        memmove(o, o + 1, (size_t)kk);
        o[kk] = '.';
        return n + (size_t)len + 1;
    }
    if (-6 < kk && kk <= 0) { /* 0.000ddd */
        size_t zeros = (size_t)(2 - kk);
        memcpy(o, "0.00000", zeros);
        write_digits(o + zeros, d.digits, len);
        return n + zeros + (size_t)len;
    }
    write_digits(o + 1, d.digits, len); /* d.ddde±x */
    o[0] = o[1];
    size_t m = 1;
    if (len > 1) {
        o[1] = '.';
        m = (size_t)len + 1;
    }
    return n + m + write_exponent(o + m, kk - 1);
}
