#!/usr/bin/env python3
"""montecarlo flies dock-sim's velocity: with plan = refine and no U, the nominal U of the study
(montecarlo.json's scenario) is the refined one dock-sim flies (its summary.json's U), not
eq. 28's U_cmd. Also with the default plan (eq28), for contrast.
usage: check_mc_flown_u.py BIN WORK"""
import json
import os
import shutil
import subprocess
import sys

bin_dir, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
bad = []
for plan in ("refine", "eq28"):
    sim = os.path.join(work, "sim_" + plan)
    mc = os.path.join(work, "mc_" + plan)
    subprocess.run([os.path.join(bin_dir, "dock-sim"), "--set", "plan=" + plan, "--out", sim],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run([os.path.join(bin_dir, "dock-explore"), "montecarlo", "--quiet", "--out", mc, "--set", "plan=" + plan,
                    "--runs", "2", "--disperse", "k_t=1%"], check=True, stdout=subprocess.DEVNULL)
    u_sim = json.load(open(os.path.join(sim, "summary.json")))["U"]
    u_mc = json.load(open(os.path.join(mc, "montecarlo.json")))["scenario"]["U"]
    print("plan = %s: dock-sim flies U = %.17g m/s, montecarlo's nominal U = %.17g m/s" % (plan, u_sim, u_mc))
    if u_sim != u_mc:
        bad.append(plan)
if bad:
    sys.exit("FAIL: montecarlo's nominal U is not dock-sim's for plan = %s" % ", ".join(bad))
print("ok: montecarlo flies dock-sim's velocity")
