"""What recording.json and the recorder's end line say about gaps (tests/dds/recorder_gaps.sh).

Usage: check_gaps.py MODE RECORDING_JSON END_LINE ROWS_BEFORE_STOP
  MODE none: a complete run with no gap (0 missing and no range on both topics, no "with gaps")
  MODE gap:  a complete run whose LatchStatus has a gap that starts after the first
             ROWS_BEFORE_STOP - 128 steps (the two 64-deep histories may hold statuses older
             than the newest row on disk), PlantTruth none, and the end line says "with gaps"
Exits 1 with the reason when the file does not say that.
"""
import json
import sys


def main():
    mode, path, end, before = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    rec = json.load(open(path))
    m = rec["missing_samples"]
    truth, status = m["PlantTruth"], m["LatchStatus"]
    assert rec["run_end"] == "complete", "run_end %r" % rec["run_end"]
    assert "run end complete" in end, "end line: %r" % end
    assert truth["missing"] == 0 and truth["ranges"] == [], "PlantTruth rows missing: %r" % truth
    assert truth["received"] == rec["rows"] == rec["last_step"] + 1 > 1000, "rows %r" % rec
    print("PlantTruth: %d received, 0 missing; LatchStatus: %d received, %d missing, ranges %s" %
          (truth["received"], status["received"], status["missing"], status["ranges"]))
    if mode == "none":
        assert status["missing"] == 0 and status["ranges"] == [], "LatchStatus gap on a fault-free run: %r" % status
        assert "with gaps" not in end, "the end line reports gaps: %r" % end
        assert status["received"] == rec["rows"], "LatchStatus: %d received, %d rows" % (status["received"], rec["rows"])
        return
    assert mode == "gap", mode
    assert status["missing"] > 0, "no LatchStatus missing: the stopped recorder lost nothing, or did not say so"
    assert status["ranges"], "missing %d but no range listed" % status["missing"]
    assert "with gaps" in end, "the end line does not say 'with gaps': %r" % end
    listed = sum(b - a + 1 for a, b in status["ranges"])
    assert listed == status["missing"] or status["ranges_truncated"], "ranges add up to %d, missing %d" % (listed, status["missing"])
    first = status["ranges"][0][0]
    assert first >= before - 128, "the first gap starts at step %d, before the stop (row %d)" % (first, before)
    assert status["ranges"][-1][1] < rec["last_step"], "a gap at or past the last step"
    # one status per step (0..last_step): what came and what is missing add up
    assert status["received"] + status["missing"] == rec["last_step"] + 1, \
        "received %d + missing %d != %d steps" % (status["received"], status["missing"], rec["last_step"] + 1)


if __name__ == "__main__":
    try:
        main()
    except AssertionError as e:
        print("check_gaps.py: %s" % e)
        sys.exit(1)
