# The access-control matrix of the secured stack against the policy (security_test.sh matrix).
# Input: deploy/security/grants.txt, then one `dock-sec-probe --mode matrix` output per
# participant, named IDENTITY.out (IDENTITY a component of grants.txt; any other name is the
# intruder with a forged, permissive grant). For every identity and every topic the probe tried:
#   - a genuine identity: topic, writer and reader are "ok" exactly where grants.txt allows
#     (the topic where it may publish or subscribe), "refused" everywhere else, and each endpoint
#     matched as many remote endpoints as the other genuine identities allowed the other side
#   - the intruder: every endpoint created (its forged grant allows all), none matched by anyone
# Prints one line per mismatch (FAIL: ...) and a summary; exit 1 on any mismatch.
function glob_re(p) { gsub(/[.+^$(){}|\[\]\\]/, "\\\\&", p); gsub(/\*/, ".*", p); gsub(/\?/, ".", p); return "^" p "$" }
function allowed(c, d, t,   i, n, pats) {
  n = split(rules[c, d], pats, " ")
  for (i = 1; i <= n; i++) if (t ~ glob_re(pats[i])) return 1
  return 0
}
function fail(msg) { print "FAIL: " msg; bad++ }
FNR == 1 { f = FILENAME; sub(/.*\//, "", f); sub(/\.out$/, "", f); who = f; if (FILENAME !~ /grants\.txt$/) nfiles++ }
FILENAME ~ /grants\.txt$/ {
  sub(/#.*/, "")
  if (NF >= 2 && ($2 == "publish" || $2 == "subscribe")) {
    for (i = 3; i <= NF; i++) rules[$1, $2] = rules[$1, $2] " " $i
    genuine[$1] = 1
  }
  next
}
$1 == "matrix:" {
  t = $2
  if (!(t in topic_seen)) { topic_seen[t] = 1; topics[++nt] = t }
  for (i = 3; i <= NF; i++) { split($i, kv, "="); res[who, t, kv[1]] = kv[2] }
  tried[who, t] = 1
  next
}
$1 == "matched:" {
  for (i = 3; i <= NF; i++) { split($i, kv, "="); match_n[who, $2, kv[1]] = kv[2] }
  next
}
END {
  # every participant that ran, genuine or not
  for (k in tried) { split(k, p, SUBSEP); ran[p[1]] = 1 }
  for (c in genuine) if (!(c in ran)) fail(c ": no matrix output")
  if (nt == 0) fail("no topic tried")
  for (c in ran) for (j = 1; j <= nt; j++) {
    t = topics[j]
    if (!((c, t) in tried)) { fail(c ": " t " not tried"); continue }
    if (c in genuine) {
      pub = allowed(c, "publish", t); sub_ = allowed(c, "subscribe", t)
      want["topic"] = pub || sub_ ? "ok" : "refused"; want["writer"] = pub ? "ok" : "refused"; want["reader"] = sub_ ? "ok" : "refused"
    } else {
      want["topic"] = want["writer"] = want["reader"] = "ok"
    }
    for (e = 1; e <= 3; e++) {
      kind = e == 1 ? "topic" : e == 2 ? "writer" : "reader"
      got = res[c, t, kind]
      if (got != want[kind]) fail(c " " kind " of " t ": " got ", grants.txt says " want[kind])
      else if (kind != "topic" && (c in genuine)) n_checked[got]++
    }
    # matches: remote endpoints of the other side, from the genuine identities only
    for (e = 1; e <= 2; e++) {
      kind = e == 1 ? "writer" : "reader"
      got = match_n[c, t, kind]
      if (res[c, t, kind] != "ok") { if (got != "-") fail(c " " kind " of " t ": refused but matched " got); continue }
      n = 0
      if (c in genuine)
        for (o in genuine) if (o != c && (o in ran) && allowed(o, kind == "writer" ? "subscribe" : "publish", t)) n++
      if (got != n "") fail(c " " kind " of " t ": matched " got " remote " (kind == "writer" ? "readers" : "writers") ", expected " n)
      else if (!(c in genuine)) intruder_checked++
      else matched_total += n
    }
  }
  if (bad) { print bad " mismatches"; exit 1 }
  printf "matrix: %d participants x %d topics: %d endpoints created where granted, %d refused where not; " \
         "%d remote matches as granted; the intruder's %d endpoints matched by nobody\n",
         nfiles, nt, n_checked["ok"], n_checked["refused"], matched_total, intruder_checked
}
