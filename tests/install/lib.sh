# Shared by install_test.sh and package_test.sh (sourced).
# run_hidden SRC BUILD TMP ROOT DOMAIN: run relocated_run.sh on the install at ROOT (a prefix:
# ROOT/bin, ROOT/share/impact_docking) with the source and build trees hidden under empty tmpfs
# mounts in a mount namespace of its own (root and unshare -m; else visible, said so). TMP holds
# tree/ (the in-tree dock-sim's files), consumer-src/ and relocated_run.sh.
run_hidden() {
  _src=$1 _build=$2 _tmp=$3 _root=$4 _domain=$5
  if [ "$(id -u)" = 0 ] && command -v unshare >/dev/null 2>&1 && unshare -m true 2>/dev/null; then
    _hide="mount -t tmpfs none '$_src'"
    case "$_build" in "$_src"/*) ;; *) _hide="$_hide && mount -t tmpfs none '$_build'" ;; esac
    # util-linux unshare makes the new namespace's mounts private: the host's trees are untouched
    unshare -m sh -c "$_hide && [ ! -e '$_src/CMakeLists.txt' ] && sh '$_tmp/relocated_run.sh' '$_tmp' '$_root' '$_domain'" \
      && echo "ok: used with the source and build trees hidden"
  else
    echo "note: not root or no unshare -m: the trees stay visible (no installed file names them: checked)"
    sh "$_tmp/relocated_run.sh" "$_tmp" "$_root" "$_domain"
  fi
}

# prepare_tmp SRC BUILD TMP: the reference files of case F from the in-tree dock-sim, and copies
# of what the hidden run needs.
prepare_tmp() {
  "$2/bin/dock-sim" --scenario "$1/scenarios/case_F.ini" --out "$3/tree" >"$3/tree.txt" 2>&1 || { cat "$3/tree.txt"; return 1; }
  cp -r "$1/tests/install/consumer" "$3/consumer-src" && cp "$1/tests/install/relocated_run.sh" "$3/"
}

# no_tree_paths SRC BUILD DIR: no file under DIR names the source or build tree. The static
# archives are left out: built with -g (RelWithDebInfo) their debug info names the sources, as it
# should; the programs are installed stripped.
no_tree_paths() {
  _hits=$(grep -rlF --exclude='*.a' -e "$1" -e "$2" "$3" 2>/dev/null)
  [ -z "$_hits" ] || { echo "FAIL: installed files name the source or build tree: $_hits"; return 1; }
}
