#!/bin/sh
# An HDF5 recording.h5 that lacks the role's tables (a --record subset, another program's file):
# exit 2, one line naming the file and the table.
# Usage: replay_bad_file.sh DOCK_REPLAY WORK
set -u
rm -rf "$2" && mkdir -p "$2" || exit 1
/usr/bin/python3 -c 'import h5py,sys; f=h5py.File(sys.argv[1],"w"); f.create_dataset("PlantTruth", data=[1]); f.close()' "$2/recording.h5" ||
  { echo "FAIL: h5py cannot write $2/recording.h5"; exit 1; }
exec sh "$(dirname "$0")/../../../tests/expect_exit.sh" --stderr-lines 1 2 "dock-replay: .*/recording.h5: no table LatchSensor$" \
  "$1" "$2" --role dock-latch-monitor
