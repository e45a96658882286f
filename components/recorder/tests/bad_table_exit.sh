#!/bin/sh
# A reader of recording.h5 (dock-console, dock-replay) given a file whose one table is not what
# dock-recorder writes (bad_table.py KIND): exit 2 with one line of stderr matching REGEX, within
# 20 s (the console, had it read the file, would serve it until stopped).
# Usage: bad_table_exit.sh EXPECT_EXIT_SH WORK TABLE KIND REGEX COMMAND [ARG]... (WORK: the run's folder)
set -u
expect=$1 work=$2 table=$3 kind=$4 regex=$5
shift 5
rm -rf "$work" && mkdir -p "$work" || exit 1
/usr/bin/python3 "$(dirname "$0")/bad_table.py" "$work/recording.h5" "$table" "$kind" || { echo "FAIL: h5py"; exit 1; }
exec sh "$expect" --stderr-lines 1 2 "$regex" timeout 20 "$@"
