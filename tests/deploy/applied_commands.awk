# Judge, from outside the plant, which command the actuator applied in every period of a real-time
# run: the recorded rows (trajectory.csv: F_c in column 14, cmd_step in column 16) against the
# recorder's own log of every ActuatorCommand (commands.csv) and of each row's source timestamp,
# stamped by the middleware when the plant wrote it, right after the period's decision
# (truth_rx.csv). The plant's counters are not used. (The rows' arrival times at the recorder
# would do too on an idle machine, but a slow recorder takes them in bursts.)
# Usage: awk -F, -v bound=N -v dt_ns=D -v tol_ns=T -f applied_commands.awk commands.csv truth_rx.csv trajectory.csv
# Prints "oldest=P wall_ns=W late=L zero=Z rows=R bad=B" and the first bad rows; exits 1 if any is bad.
FILENAME == ARGV[1] && FNR > 1 { if (!($1 in cmd)) cmd[$1] = $2; next }
FILENAME == ARGV[2] && FNR > 1 { rx[$1] = $3; next } # the row's source timestamp: its publication
FILENAME == ARGV[3] && FNR > 1 {
  k = FNR - 2; cs = $16; F = $14; rows++
  if (cs == -1) {
    zero++
    if (F != 0) { bad++; if (bad <= 5) print "row " k ": zero force claimed but F_c = " F }
    next
  }
  age = k - cs
  if (age < 0 || age > bound) { bad++; if (bad <= 5) print "row " k ": applied the command of step " cs ", " age " periods old (bound " bound ")" }
  if (!(cs in cmd)) { bad++; if (bad <= 5) print "row " k ": applied a command of step " cs " that the recorder never saw" }
  else if (cmd[cs] != F) { bad++; if (bad <= 5) print "row " k ": F_c = " F " but the command of step " cs " was " cmd[cs] }
  if ((k in rx) && (cs in rx)) {
    w = rx[k] - rx[cs]
    if (w > wall) wall = w
    if (w > (bound + 1) * dt_ns + tol_ns) { bad++; if (bad <= 5) print "row " k ": the command of step " cs " was " w / 1e6 " ms old" }
  }
  if (age > oldest) oldest = age
  if (age >= 2) late++
}
END {
  printf "oldest=%d wall_ns=%d late=%d zero=%d rows=%d bad=%d\n", oldest, wall, late, zero, rows, bad
  exit (bad > 0 || rows == 0)
}
