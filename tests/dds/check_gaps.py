"""What recording.json and the recorder's end line say about gaps (tests/dds/recorder_gaps.sh),
judged against recording.h5: the ranges a topic reports missing are exactly the steps its table
lacks, not the recorder's own count.

Usage: check_gaps.py MODE RUN_DIR END_LINE ROWS_BEFORE_STOP LOST_STEP
  MODE none: a complete run with no gap (0 missing and no range on both topics, no "with gaps")
  MODE gap:  a complete run whose LatchStatus has a gap that starts after the first
             ROWS_BEFORE_STOP - 128 steps (the two 64-deep histories may hold statuses older
             than the newest row on disk) and holds LOST_STEP, the step the test made sure no path
             could bring (-1: none), PlantTruth none, and the end line says "with gaps"
  Both: every topic with one sample per step (recording.json's "ranges") that has rows: each step
  of 0..last recorded once, or in a reported range, never both.
Exits 1 with the reason when the file does not say that.
"""
import json
import sys

import h5py  # python3-h5py (scripts/packages/recording.txt): missing is a failure, not a skip


def expand(ranges):
    return [k for a, b in ranges for k in range(a, b + 1)]


def check_complements(run, rec):
    """Per stepwise topic: recording.h5's steps and the reported ranges split 0..last exactly."""
    steps = rec["last_step"] + 1
    checked = []
    with h5py.File(run + "/recording.h5", "r") as h5:
        for name, entry in sorted(rec["recording_h5"]["topics"].items()):
            if "ranges" not in entry or entry["rows"] == 0:
                continue  # no sequence of steps, or a topic this run has none of (ThrustCommand, coasting)
            assert not entry["ranges_truncated"], "%s: ranges truncated" % name
            got = sorted(int(k) for k in h5[name]["step"])
            assert len(got) == len(set(got)), "%s: a step recorded twice" % name
            gap = expand(entry["ranges"])
            assert len(gap) == entry["missing"], "%s: ranges hold %d steps, missing %d" % (name, len(gap), entry["missing"])
            both = set(got) & set(gap)
            assert not both, "%s: steps both recorded and reported missing, first %d" % (name, min(both))
            assert sorted(got + gap) == list(range(steps)), \
                "%s: recorded steps and reported ranges %s are not 0..%d: %d steps unaccounted for" % (
                    name, entry["ranges"], steps - 1, len(set(range(steps)) - set(got) - set(gap)))
            checked.append("%s %d+%d" % (name, len(got), len(gap)))
    print("recording.h5 steps + reported ranges = 0..%d: %s" % (steps - 1, ", ".join(checked)))
    return checked


def main():
    mode, run, end, before, lost = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
    rec = json.load(open(run + "/recording.json"))
    m = rec["missing_samples"]
    truth, status = m["PlantTruth"], m["LatchStatus"]
    assert rec["run_end"] == "complete", "run_end %r" % rec["run_end"]
    assert "run end complete" in end, "end line: %r" % end
    assert truth["missing"] == 0 and truth["ranges"] == [], "PlantTruth rows missing: %r" % truth
    assert truth["received"] == rec["rows"] == rec["last_step"] + 1 > 1000, "rows %r" % rec
    print("PlantTruth: %d received, 0 missing; LatchStatus: %d received, %d missing, ranges %s" %
          (truth["received"], status["received"], status["missing"], status["ranges"]))
    h5_status = rec["recording_h5"]["topics"]["LatchStatus"]
    assert (h5_status["missing"], h5_status["ranges"]) == (status["missing"], status["ranges"]), \
        "recording.json's two LatchStatus accounts differ: %r, %r" % (status, h5_status)
    checked = check_complements(run, rec)
    assert any(c.startswith("LatchStatus ") for c in checked) and any(c.startswith("PlantTruth ") for c in checked), \
        "LatchStatus or PlantTruth not judged: %s" % checked
    if mode == "none":
        assert status["missing"] == 0 and status["ranges"] == [], "LatchStatus gap on a fault-free run: %r" % status
        assert "with gaps" not in end, "the end line reports gaps: %r" % end
        assert status["received"] == rec["rows"], "LatchStatus: %d received, %d rows" % (status["received"], rec["rows"])
        return
    assert mode == "gap", mode
    assert status["missing"] > 0, "no LatchStatus missing: the stopped recorder lost nothing, or did not say so"
    assert status["ranges"], "missing %d but no range listed" % status["missing"]
    assert "with gaps" in end, "the end line does not say 'with gaps': %r" % end
    first = status["ranges"][0][0]
    assert first >= before - 128, "the first gap starts at step %d, before the stop (row %d)" % (first, before)
    assert status["ranges"][-1][1] < rec["last_step"], "a gap at or past the last step"
    assert lost < 0 or any(a <= lost <= b for a, b in status["ranges"]), \
        "LatchStatus step %d, lost for certain, is in no reported range %s" % (lost, status["ranges"])
    # one status per step (0..last_step): what came and what is missing add up
    assert status["received"] + status["missing"] == rec["last_step"] + 1, \
        "received %d + missing %d != %d steps" % (status["received"], status["missing"], rec["last_step"] + 1)


if __name__ == "__main__":
    try:
        main()
    except AssertionError as e:
        print("check_gaps.py: %s" % e)
        sys.exit(1)
