#!/usr/bin/env python3
"""Issue 10 acceptance 3: compare the crack orientations of two runs (summary.json), e.g. a
polycrystal block as it is and with grains, sample and platens rotated by 30 degrees against the
particle arrangement (`--set lattice.rotation_degrees=-30`; docs/discretisation.md).

    python3 scripts/crack_orientation_ks.py [--header] RUN_A RUN_B [LABEL]

RUN_A and RUN_B are run folders (or their summary.json). Prints one Markdown table row (after the
header row with --header) with, for both measures of summary.json:
  - crack_orientation: the principal axes of the cracked clusters (D >= 0.99), angle to the load
    axis, weighted by cluster size: the size-weighted means and the two-sample Kolmogorov-Smirnov
    distance of the two weighted distributions (the largest gap between their weighted empirical
    CDFs); beside it each distribution's effective sample size n_eff = (sum w)^2 / sum w^2 (Kish
    1965: a size-weighted distribution of n clusters carries the information of n_eff equal ones;
    1 when one cluster holds everything) and the two-sample KS distance that two samples of those
    sizes drawn from one distribution exceed with probability 5 %, 1.358 sqrt((n_a + n_b) /
    (n_a n_b)) (the asymptotic Smirnov bound, a lower bound on the small-sample one);
  - crack_planes: the tensile channel's own crack normals, angle to the load axis in 5-degree bins
    (each cracked particle ~dx of crack): the means and the KS distance of the binned distributions
    (the largest gap between the two cumulative histograms).
"""
import json
import math
import pathlib
import sys


def summary(path):
    p = pathlib.Path(path)
    return json.loads((p / "summary.json" if p.is_dir() else p).read_text())


def weighted_cdf_gap(a, wa, b, wb):
    """Largest |F_a(x) - F_b(x)| over x for two weighted samples."""
    if not a or not b:
        return float("nan")
    ta, tb = float(sum(wa)), float(sum(wb))
    points = sorted(set(a) | set(b))
    gap = 0.0
    for x in points:
        fa = sum(w for v, w in zip(a, wa) if v <= x) / ta
        fb = sum(w for v, w in zip(b, wb) if v <= x) / tb
        gap = max(gap, abs(fa - fb))
    return gap


def effective_size(weights):
    """Kish's effective sample size of a weighted sample."""
    return sum(weights) ** 2 / sum(w * w for w in weights) if weights else 0.0


def ks_critical_5_percent(na, nb):
    """Two-sample KS distance exceeded with probability 0.05 under one distribution (asymptotic)."""
    return 1.358 * math.sqrt((na + nb) / (na * nb)) if na > 0 and nb > 0 else float("nan")


HEADER = ("| runs | clusters | n_eff | cluster mean angle to load [deg] | difference | cluster KS "
          "| KS at 5 % for n_eff | largest cluster | crack-plane particles | crack-plane mean [deg] "
          "| crack-plane KS | strength [MPa] |\n" + "|---" * 12 + "|")


def histogram_gap(ha, hb):
    ta, tb = float(sum(ha)), float(sum(hb))
    if ta == 0 or tb == 0:
        return float("nan")
    gap, ca, cb = 0.0, 0.0, 0.0
    for x, y in zip(ha, hb):
        ca += x / ta
        cb += y / tb
        gap = max(gap, abs(ca - cb))
    return gap


def main(argv):
    if len(argv) > 1 and argv[1] == "--header":
        print(HEADER)
        argv = argv[:1] + argv[2:]
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    a, b = summary(argv[1]), summary(argv[2])
    label = argv[3] if len(argv) > 3 else f"{argv[1]} / {argv[2]}"
    oa, ob = a["crack_orientation"], b["crack_orientation"]
    pa, pb = a["crack_planes"], b["crack_planes"]
    cluster_ks = weighted_cdf_gap(oa["angles_to_load_axis_deg"], oa["cluster_sizes"],
                                  ob["angles_to_load_axis_deg"], ob["cluster_sizes"])
    plane_ks = histogram_gap(pa["histogram_5_deg"], pb["histogram_5_deg"])
    na, nb = effective_size(oa["cluster_sizes"]), effective_size(ob["cluster_sizes"])
    ma, mb = oa["mean_angle_to_load_axis_deg"], ob["mean_angle_to_load_axis_deg"]
    print(f"| {label} | {len(oa['cluster_sizes'])} / {len(ob['cluster_sizes'])} "
          f"| {na:.1f} / {nb:.1f} "
          f"| {ma:.1f} / {mb:.1f} | {abs(ma - mb):.1f} | {cluster_ks:.3f} "
          f"| {ks_critical_5_percent(na, nb):.2f} "
          f"| {max(oa['cluster_sizes'], default=0)} / {max(ob['cluster_sizes'], default=0)} "
          f"| {pa['particles']} / {pb['particles']} "
          f"| {pa['mean_angle_to_load_axis_deg']:.1f} / {pb['mean_angle_to_load_axis_deg']:.1f} "
          f"| {plane_ks:.3f} "
          f"| {a['strength_Pa'] / 1e6:.1f} / {b['strength_Pa'] / 1e6:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
