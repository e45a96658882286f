"""What the study checks (check_prob_u.py, check_prob_map.py, check_sensitivity.py, check_delay.py,
check_robust_kf.py, check_compare.py) share: one list of failures, a program run that records an
unexpected exit status in it, Wilson's interval, and dock-design --refine's bracket."""
import json
import math
import subprocess

bad = []  # every failure found, one line each; the script exits 1 if any


def run(*args, status=0):
    """Run a program; an exit status other than STATUS is a failure."""
    r = subprocess.run(args, capture_output=True, text=True, timeout=300)
    if r.returncode != status:
        bad.append(f"{' '.join(args[:4])}... exited {r.returncode}, expected {status}: {r.stderr.strip()[:300]}")
    return r


def wilson(k, n, z):
    """Wilson's interval of K successes in N at the normal quantile Z (exact ends at 0 and N)."""
    p, z2 = k / n, z * z
    c = (p + z2 / (2 * n)) / (1 + z2 / n)
    h = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return (0.0 if k == 0 else max(0.0, c - h)), (1.0 if k == n else min(1.0, c + h))


def refine(design, *sets):
    """dock-design --refine's first-impact latch velocity and the one below it [m/s]."""
    j = json.loads(run(design, "--refine", "--json", *sets).stdout)["refined"]
    return j["U_first_latch"], j["U_below"]
