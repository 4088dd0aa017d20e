#!/usr/bin/env python3
"""Generates the references for tests/simulate_reference.rs, once, by a method unrelated to
hopfcert's Taylor integrator.

Method: classical RK4 on a grid aligned with the delay (tau = p h), delayed values at stage
points from the cubic Hermite interpolant of the stored (x, x') pairs (order 4, like the
solvers of the Shampine-Thompson family), run at steps h0/2^j, j = 0..L-1, and Richardson-
extrapolated at the output times (error expansion c4 h^4 + c5 h^5 + ...; the breaking points
are grid points, so the expansion holds on each interval). The printed `err` column is the
difference between the last two extrapolants, an estimate of the reference's error.

Run:  python3 gen_reference.py   (writes wright.csv and mackey_glass_a1.csv; about a minute)
"""
import math
import sys


def rk4_dde(f, hist, tau, p, t_end, out_times):
    h = tau / p
    nsteps = int(round(t_end / h))
    # stored grid values x_m, x'_m for m = -p .. nsteps
    xs = [hist] * (p + 1)
    ds = [0.0] * (p + 1)  # derivative of the constant history
    off = p

    def past(m, theta):
        # cubic Hermite on [t_m, t_m + h] at t_m + theta h
        if m < 0:
            return hist
        x0, x1 = xs[m + off], xs[m + 1 + off]
        d0, d1 = ds[m + off], ds[m + 1 + off]
        t2 = theta * theta
        t3 = t2 * theta
        return ((2 * t3 - 3 * t2 + 1) * x0 + (t3 - 2 * t2 + theta) * h * d0
                + (-2 * t3 + 3 * t2) * x1 + (t3 - t2) * h * d1)

    x = hist
    # derivative at 0+: f(x(0), x(-tau)); the history's own slope at 0- is 0
    ds[off] = f(x, hist)
    for n in range(nsteps):
        m = n - p
        xd0 = past(m, 0.0)
        xdh = past(m, 0.5)
        xd1 = past(m, 1.0) if m + 1 < 0 or m + 1 + off < len(xs) else None
        if xd1 is None:
            xd1 = xs[m + 1 + off]
        k1 = f(x, xd0)
        if n > 0:
            ds[n + off] = k1
        k2 = f(x + 0.5 * h * k1, xdh)
        k3 = f(x + 0.5 * h * k2, xdh)
        k4 = f(x + h * k3, xd1)
        x = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        xs.append(x)
        ds.append(0.0)
        ds[n + 1 + off] = f(x, past(m + 1, 0.0))
    res = []
    for t in out_times:
        j = int(round(t / h))
        assert abs(j * h - t) < 1e-9, "output times must be grid points"
        res.append(xs[j + off])
    return res


def extrapolate(f, hist, tau, p0, levels, t_end, out_times):
    rows = []
    for j in range(levels):
        rows.append(rk4_dde(f, hist, tau, p0 * 2 ** j, t_end, out_times))
        print("level", j, "done", file=sys.stderr)
    T = [rows[0]]
    best, prev = rows[0], rows[0]
    tab = [[r] for r in rows]
    for j in range(1, levels):
        for m in range(1, j + 1):
            pw = 3 + m
            a = tab[j][m - 1]
            b = tab[j - 1][m - 1]
            tab[j].append([ai + (ai - bi) / (2 ** pw - 1) for ai, bi in zip(a, b)])
    best = tab[levels - 1][levels - 1]
    prev = tab[levels - 1][levels - 2]
    return best, [abs(x - y) for x, y in zip(best, prev)]


def write(name, header, times, vals, errs):
    with open(name, "w") as fh:
        fh.write(header)
        fh.write("t,x,err\n")
        for t, v, e in zip(times, vals, errs):
            fh.write("%r,%r,%.2e\n" % (t, v, e))


def main():
    which = sys.argv[1:] or ["wright", "mg"]
    if "wright" in which:
        alpha = 1.5
        times = [j * 0.5 for j in range(0, 61)]
        v, e = extrapolate(lambda x, xd: -alpha * xd * (1 + x), 0.5, 1.0, 32, 7, 30.0, times)
        write("wright.csv",
              "# Wright's equation x' = -1.5 x(t-1)(1 + x), x = 0.5 on [-1, 0]; RK4 + Hermite, "
              "Richardson over h = 1/32 .. 1/2048 (gen_reference.py)\n", times, v, e)
    if "mg" in which:
        times = [j * 10.0 for j in range(0, 51)]
        f = lambda x, xd: 0.2 * xd / (1 + xd ** 10) - 0.1 * x
        v, e = extrapolate(f, 0.5, 14.0, 56, 7, 500.0, times)
        write("mackey_glass_a1.csv",
              "# DDETST A1 Mackey-Glass x' = 0.2 x(t-14)/(1 + x(t-14)^10) - 0.1 x, x = 0.5 on "
              "[-14, 0]; RK4 + Hermite, Richardson over h = 1/4 .. 1/256 (gen_reference.py)\n",
              times, v, e)


if __name__ == "__main__":
    main()
