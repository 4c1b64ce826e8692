#!/usr/bin/env python3
"""gen_flash_kernel.py - fits the sum of exponentials behind the cone's surface temperature.

Duhamel's integral of a semi-infinite body has the kernel K(u) = 1/sqrt(u). syncplan replaces it
by K_n(u) = sum_j w_j exp(-lambda_j u), each term one ODE state of the coupled model. The fit is
made on the step response S(t) = integral_0^t K = 2 sqrt(t): with S_n(t) = sum_j (w_j/lambda_j)
(1 - exp(-lambda_j t)) within a relative eps of 2 sqrt(t) on [T_MIN, 1], integration by parts
bounds the surface temperature's error for any flux (see core/sync_coupled.h). The rates are
log-spaced over the span and beyond it (one decade each side); the weights minimise the largest
relative error of S_n on a log grid (a linear programme, HiGHS), and are kept >= 0 (a positive
kernel: a positive flux never cools the surface). For a span s the kernel scales exactly:
1/sqrt(u) ~ sum (w_j/sqrt(s)) exp(-(lambda_j/s) u) on [T_MIN s, s].

Run once; its output is core/sync_flash_kernel.h (committed). The unit tests check the stated
error on a grid ten times finer, independently of this script (tests/unit/test_coupled.c).
Usage: /usr/bin/python3 core/gen_flash_kernel.py > core/sync_flash_kernel.h &&
       clang-format -i core/sync_flash_kernel.h
"""
import numpy as np
from scipy.optimize import linprog

DECADES = 7  # [1e-7, 1] of the span
TERMS = 26


def fit():
    t = np.logspace(-DECADES, 0, 3000)
    lam = np.logspace(-1.0, DECADES + 1.0, TERMS)
    cols = (1 - np.exp(-np.outer(t, lam))) / np.sqrt(lam) / (2 * np.sqrt(t))[:, None]
    m = len(lam)
    c = np.zeros(m + 1)
    c[-1] = 1
    a_ub = np.vstack([np.hstack([cols, -np.ones((len(t), 1))]),
                      np.hstack([-cols, -np.ones((len(t), 1))])])
    b_ub = np.concatenate([np.ones(len(t)), -np.ones(len(t))])
    res = linprog(c, A_ub=a_ub, b_ub=b_ub, bounds=[(0, None)] * (m + 1), method="highs")
    w = res.x[:m] * np.sqrt(lam)
    keep = w > 0
    lam, w = lam[keep], w[keep]
    tt = np.logspace(-DECADES, 0, 40000)
    s = ((1 - np.exp(-np.outer(tt, lam))) / lam) @ w
    err = np.max(np.abs(s / (2 * np.sqrt(tt)) - 1))
    return lam, w, err


def main():
    lam, w, err = fit()
    print("/* sync_flash_kernel.h - the flash kernel's exponentials (written by gen_flash_kernel.py). */")
    print("#ifndef SYNC_FLASH_KERNEL_H\n#define SYNC_FLASH_KERNEL_H\n")
    print("/* Written by core/gen_flash_kernel.py: %d terms, step response within %.3g relative of"
          % (len(lam), err))
    print(" * 2 sqrt(t) on [1e-%d, 1] (unit span). Rates 1/s and weights 1/sqrt(s) of the unit span. */"
          % DECADES)
    print("#define SYNC_FLASH_KERNEL_TERMS %d" % len(lam))
    print("#define SYNC_FLASH_KERNEL_T_MIN 1e-%d" % DECADES)
    print("static const double sync_flash_rate[SYNC_FLASH_KERNEL_TERMS] = {")
    for x in lam:
        print("    %r," % float(x))
    print("};")
    print("static const double sync_flash_weight[SYNC_FLASH_KERNEL_TERMS] = {")
    for x in w:
        print("    %r," % float(x))
    print("};\n\n#endif")


if __name__ == "__main__":
    main()
