#!/usr/bin/env python3
"""The probe-latch gap x2 - x3 and the contact force F_ix of a run's recording.h5 (docs/recording.md).
usage: plot_recording.py RUN_DIR  ->  RUN_DIR/gap_force.png (matplotlib if installed, else gnuplot)"""
import subprocess, sys
import h5py
run = sys.argv[1]
with h5py.File(run + "/recording.h5", "r") as f:
    truth = f["PlantTruth"][:]                      # one row per control period, the IDL's fields
t, gap, force = truth["t"], truth["x"][:, 2] - truth["x"][:, 4], truth["F_ix"]   # x: x1 v1 x2 v2 x3 ...
try:
    import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(2, 1, sharex=True); a.plot(t, gap); a.set_ylabel("x2 - x3 [m]")
    b.plot(t, force); b.set_ylabel("F_ix [N]"); b.set_xlabel("t [s]"); fig.savefig(run + "/gap_force.png")
except ImportError:
    with open(run + "/gap_force.csv", "w") as out:
        out.writelines("%.17g,%.17g,%.17g\n" % row for row in zip(t, gap, force))
    subprocess.run(["gnuplot", "-e", "set term png size 900,700 noenhanced; set out '{0}/gap_force.png'; set datafile separator ',';"
                    "set multiplot layout 2,1; set ylabel 'x2 - x3 [m]'; plot '{0}/gap_force.csv' u 1:2 w l t 'probe-latch gap';"
                    "set xlabel 't [s]'; set ylabel 'F_ix [N]'; plot '{0}/gap_force.csv' u 1:3 w l t 'contact force'".format(run)],
                   check=True, stdin=subprocess.DEVNULL)
