#!/usr/bin/env python3
"""Linear stability of rockfrac's SPH solid scheme on an infinite, uniformly stressed lattice.

Why: the square lattice at h = 1.3 dx (the default of 2026-12-24/25) grows a zig-zag
(checkerboard) mode in the slowly compressed block that h = dx does not (docs/discretisation.md,
"Why the zig-zag mode grows: the stress term of the momentum equation"). This script computes,
for a lattice, a smoothing length ratio and a uniform Cauchy stress, the smallest eigenvalue of
the scheme's stiffness for every plane-wave displacement u e^{i k.x}. A negative eigenvalue is a
mode that grows.

The scheme (engine/stages.cpp, docs/engine.md §3.2-3.4), linearised about a lattice at rest
under a uniform stress sigma with density rho, particle volume V = dx^2 and mass m = rho V:

    dv_i/dt = sum_j m (sigma_i + sigma_j) / rho^2 . grad_i W(x_i - x_j)
    dsigma_i/dt = C : sym(L_i),   L_i = sum_j V (v_j - v_i) (x) grad_i W(x_i - x_j)

gives  d2u/dt2 = -K(k) u  with  K(k) = (1/rho) A(g) - (2 V / rho) sigma . H(k), where
    g(k)  = -V sum_j grad W(r_j) sin(k . r_j)         (the scheme's gradient symbol; -> M k as k -> 0)
    H(k)  = sum_j grad grad W(r_j) (1 - cos(k . r_j))  (the stress term: the Swegle et al. 1995
                                                        criterion W'' sigma > 0, in two dimensions)
    A(g)  = the plane-stress acoustic tensor with g in place of k (C11 = E/(1-nu^2), C12 = nu C11,
            C66 = E / (2 (1 + nu))).
Where g(k) = 0 (k = (pi, pi)/dx, (pi, 0)/dx and (0, pi)/dx on the square lattice: the zero-energy
modes, whose strains the kernel sums do not see) only the stress term is left, and a stress with
sigma . H > 0 makes the mode grow. Artificial viscosity and conservative smoothing only damp; they
slow an unstable mode (to a rate ~ |K| / damping when overdamped) and do not stop it.

Not in the model: the faces and platens of a finite specimen (they allow only wavelengths that
fit, which is why a narrow unstable band around a zero-energy point can be harmless), the rotation
terms of the Jaumann rate, the density's change in sigma / rho^2 (of order sigma g^2 / E, zero
where g = 0), damage, and the kernel-gradient correction. M, the lattice sum's first moment, is
in the last column.

Usage:
    scripts/lattice_modes.py [--lattice square|hexagonal] [--ratios 1,1.2,1.3] [--stress=-3e-3]
                             [--stress-xx 0] [--angle 0] [--poisson 0.25] [--samples 100]
--stress is sigma_yy / E (negative: compression; write a negative value as --stress=-3e-3),
--stress-xx sigma_xx / E, --angle turns the
stress against the lattice by that many degrees. Output: one markdown table row per ratio.
"""
import argparse
import math

NORM_2D = 10.0 / (7.0 * math.pi)  # the 2-D cubic B-spline's normalisation, sigma / h^2 (h = 1)


def dw_dq(q):
    """dW/dq of the cubic B-spline (Monaghan and Lattanzio 1985) without its normalisation."""
    if q < 1.0:
        return -3.0 * q + 2.25 * q * q
    if q < 2.0:
        return -0.75 * (2.0 - q) ** 2
    return 0.0


def d2w_dq2(q):
    """d2W/dq2 of the cubic B-spline without its normalisation."""
    if q < 1.0:
        return -3.0 + 4.5 * q
    if q < 2.0:
        return 1.5 * (2.0 - q)
    return 0.0


def lattice(kind, dx):
    """Lattice vectors with one particle of volume dx^2 per cell, and the reciprocal vectors."""
    if kind == "square":
        a1, a2 = (dx, 0.0), (0.0, dx)
    else:  # hexagonal, rows along x, spacing a with a^2 sqrt(3)/2 = dx^2 (engine/specimen/lattice.h)
        a = dx * math.sqrt(2.0 / math.sqrt(3.0))
        a1, a2 = (a, 0.0), (0.5 * a, 0.5 * math.sqrt(3.0) * a)
    det = a1[0] * a2[1] - a1[1] * a2[0]
    b1 = (2.0 * math.pi * a2[1] / det, -2.0 * math.pi * a2[0] / det)
    b2 = (-2.0 * math.pi * a1[1] / det, 2.0 * math.pi * a1[0] / det)
    return a1, a2, b1, b2


def neighbours(a1, a2, support):
    """Offsets r_j of every lattice site inside the kernel's support (h = 1: |r| < 2)."""
    n = int(support / min(math.hypot(*a1), math.hypot(*a2))) + 3
    out = []
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            x, y = i * a1[0] + j * a2[0], i * a1[1] + j * a2[1]
            r = math.hypot(x, y)
            if 0.0 < r < support:
                out.append((x, y, r))
    return out


def stiffness(k, pts, volume, stress, poisson):
    """The 2 x 2 matrix K(k) in units of E / (rho h^2) (h = 1, E = 1, rho = 1)."""
    kx, ky = k
    gx = gy = hxx = hyy = hxy = 0.0
    for x, y, r in pts:
        phase = kx * x + ky * y
        s, c = math.sin(phase), 1.0 - math.cos(phase)
        w1 = dw_dq(r) / r  # grad W = w1 * (x, y)
        w2 = d2w_dq2(r)
        gx -= w1 * x * s
        gy -= w1 * y * s
        hxx += c * (w2 * x * x + w1 * y * y) / (r * r)
        hyy += c * (w2 * y * y + w1 * x * x) / (r * r)
        hxy += c * (w2 - w1) * x * y / (r * r)
    gx, gy = NORM_2D * volume * gx, NORM_2D * volume * gy
    hxx, hyy, hxy = NORM_2D * hxx, NORM_2D * hyy, NORM_2D * hxy
    c11 = 1.0 / (1.0 - poisson * poisson)
    c12, c66 = poisson * c11, 0.5 / (1.0 + poisson)
    sxx, syy, sxy = stress
    # sigma . H, row a: sigma_ab H_bc
    sh = ((sxx * hxx + sxy * hxy, sxx * hxy + sxy * hyy),
          (sxy * hxx + syy * hxy, sxy * hxy + syy * hyy))
    return ((c11 * gx * gx + c66 * gy * gy - 2.0 * volume * sh[0][0],
             (c12 + c66) * gx * gy - 2.0 * volume * sh[0][1]),
            ((c12 + c66) * gx * gy - 2.0 * volume * sh[1][0],
             c11 * gy * gy + c66 * gx * gx - 2.0 * volume * sh[1][1]))


def smallest_eigenvalue(m):
    """Smallest real part of the eigenvalues of a 2 x 2 matrix."""
    tr = m[0][0] + m[1][1]
    det = m[0][0] * m[1][1] - m[0][1] * m[1][0]
    disc = 0.25 * tr * tr - det
    return 0.5 * tr - math.sqrt(disc) if disc >= 0.0 else 0.5 * tr


def scan(kind, ratio, stress, poisson, samples):
    """Over one reciprocal cell: the smallest eigenvalue and where it lies, the share of wave
    vectors that grow, and how far the growing ones reach from the nearest zero-energy mode
    (|g(k)| = 0), in units of pi/dx: a specimen must be longer than about 1/reach spacings, in the
    direction of the reach, to hold a growing wave."""
    dx = 1.0 / ratio
    a1, a2, b1, b2 = lattice(kind, dx)
    pts = neighbours(a1, a2, 2.0)
    worst, where, grid, margin = math.inf, None, [], math.inf
    for s in range(samples + 1):
        for t in range(samples + 1):
            k = (s / samples * b1[0] + t / samples * b2[0], s / samples * b1[1] + t / samples * b2[1])
            m = stiffness(k, pts, dx * dx, stress, poisson)
            unstressed = stiffness(k, pts, dx * dx, (0.0, 0.0, 0.0), poisson)
            lam = smallest_eigenvalue(m) if (s, t) != (0, 0) else 0.0
            kk = (k[0] * dx / math.pi, k[1] * dx / math.pi)
            zero = abs(unstressed[0][0]) + abs(unstressed[1][1]) < 1e-14
            grid.append((kk, lam, zero))
            if zero and (s, t) not in ((0, 0), (samples, 0), (0, samples), (samples, samples)):
                # K = -sigma . (2 V H) there: under a unit all-round compression, 2 V H itself
                margin = min(margin, smallest_eigenvalue(stiffness(k, pts, dx * dx, (-1.0, -1.0, 0.0),
                                                                   poisson)))
            if lam < worst:
                worst, where = lam, kk
    zeros = [kk for kk, _, zero in grid if zero]
    growing = [kk for kk, lam, _ in grid if lam < -1e-12]
    reach = max((min(math.hypot(g[0] - z[0], g[1] - z[1]) for z in zeros) for g in growing),
                default=0.0)
    return (worst, where, len(growing) / len(grid), reach, len(pts), first_moment(pts, dx * dx),
            margin)


def first_moment(pts, volume):
    """M = -V sum_j x_j dW/dx(r_j), the slope of g(k) at k = 0: 1 in the continuum; on a lattice
    the interior's long waves run at M times their speed and its stiffness reads M^2 E."""
    return -NORM_2D * volume * sum(dw_dq(r) / r * x * x for x, _, r in pts)
def turned(syy, sxx, degrees):
    """The stress diag(sxx, syy) turned by `degrees` against the lattice."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return (c * c * sxx + s * s * syy, s * s * sxx + c * c * syy, c * s * (syy - sxx))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lattice", choices=("square", "hexagonal"), default="square")
    parser.add_argument("--ratios", default="1,1.1,1.2,1.25,1.3,1.4,1.5")
    parser.add_argument("--stress", type=float, default=-3e-3, help="sigma_yy / E")
    parser.add_argument("--stress-xx", type=float, default=0.0, help="sigma_xx / E")
    parser.add_argument("--angle", type=float, default=0.0, help="degrees between load and lattice")
    parser.add_argument("--poisson", type=float, default=0.25)
    parser.add_argument("--samples", type=int, default=100, help="k samples per reciprocal vector")
    args = parser.parse_args()
    stress = turned(args.stress, args.stress_xx, args.angle)
    print(f"lattice {args.lattice}, sigma_yy/E = {args.stress:g}, sigma_xx/E = {args.stress_xx:g}, "
          f"turned {args.angle:g} deg, nu = {args.poisson:g}, {args.samples}^2 wave vectors")
    print("| h/dx | neighbours | smallest eigenvalue [E/(rho h^2)] | at k [pi/dx] | growing share of k "
          "| reach from a zero-energy mode [pi/dx] | zero-energy modes' least stiffness per unit compression "
          "[E/(rho h^2)] | first moment M |")
    print("|---|---|---|---|---|---|---|---|")
    for ratio in (float(r) for r in args.ratios.split(",")):
        lam, where, share, reach, count, moment, margin = scan(args.lattice, ratio, stress,
                                                               args.poisson, args.samples)
        at = f"({where[0]:.3f}, {where[1]:.3f})" if lam < -1e-12 else "-"
        print(f"| {ratio:g} | {count} | {lam if lam < -1e-12 else 0.0:+.3e} | {at} | {share:.4f} | {reach:.3f} | {margin:+.4f} | {moment:.4f} |")


if __name__ == "__main__":
    main()
