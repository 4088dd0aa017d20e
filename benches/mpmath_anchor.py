"""mpmath anchor for benches/critical.rs (non-rigorous, hand-derived starting guesses).

100 critical points of the UAV V2 component, P(alpha, lambda) = lambda + a_j + alpha*b*(1 - e^{-lambda})/lambda
with a_j = 1/2, b = 1, tau = 1, at 30 digits: findroot (Newton) on the real 2x2 system
(Re P, Im P)(alpha, i*beta) = 0 from beta0 = (2n - 1)*pi - 2*a_j/((2n - 1)*pi), alpha0 = (a_j^2 + beta0^2)/(2b).
Prints the elapsed seconds on the last line.
"""
import time
import mpmath as mp

mp.mp.dps = 30
A, B = mp.mpf(1) / 2, mp.mpf(1)


def system(alpha, beta):
    lam = mp.mpc(0, beta)
    p = lam + A + alpha * B * (1 - mp.exp(-lam)) / lam
    return [p.real, p.imag]


t0 = time.perf_counter()
roots = []
for n in range(1, 101):
    b0 = (2 * n - 1) * mp.pi - 2 * A / ((2 * n - 1) * mp.pi)
    a0 = (A * A + b0 * b0) / (2 * B)
    roots.append(mp.findroot(system, (a0, b0)))
elapsed = time.perf_counter() - t0
print("first", roots[0][0], roots[0][1])
print(elapsed)
