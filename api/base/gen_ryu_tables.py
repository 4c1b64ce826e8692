#!/usr/bin/env python3
"""gen_ryu_tables.py - writes api_ryu_tables.h: the 125-bit multipliers of Ryu (Adams, PLDI 2018),
floor(2^k / 5^q) + 1 for q < 342 and 5^i scaled to 125 bits for i < 326, with exact integers."""
import sys

BITS = 125


def pow5_inv(q):
    p = 5**q
    return (1 << (p.bit_length() - 1 + BITS)) // p + 1


def pow5(i):
    p = 5**i
    shift = p.bit_length() - BITS
    return p >> shift if shift >= 0 else p << -shift


def rows(values):
    """Two {low, high} pairs a line (hex literals with a u suffix are unsigned and fit 64 bits)."""
    mask = (1 << 64) - 1
    pairs = ["{0x%016xu, 0x%016xu}," % (v & mask, v >> 64) for v in values]
    return ["    " + " ".join(pairs[i:i + 2]) for i in range(0, len(pairs), 2)]


def main():
    out = ["/* api_ryu_tables.h - Ryu's multipliers, {low, high} halves (from gen_ryu_tables.py). */",
           "#ifndef API_RYU_TABLES_H", "#define API_RYU_TABLES_H", "", "#include <stdint.h>", "",
           "#define API_RYU_POW5_BITS      %d" % BITS,
           "#define API_RYU_POW5_INV_COUNT 342", "#define API_RYU_POW5_COUNT     326", "",
           "/* clang-format off */",
           "static const uint64_t api_ryu_pow5_inv[API_RYU_POW5_INV_COUNT][2] = {"]
    out += rows(pow5_inv(q) for q in range(342))
    out += ["};", "", "static const uint64_t api_ryu_pow5[API_RYU_POW5_COUNT][2] = {"]
    out += rows(pow5(i) for i in range(326))
    out += ["};", "/* clang-format on */", "", "#endif", ""]
    sys.stdout.write("\n".join(out))


if __name__ == "__main__":
    main()
