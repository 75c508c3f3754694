# Sourced by scripts/figure1, figure3, figure6, figure7 and
# make_doc_figures (not a command): the --help text, the command line, the
# program.

# print_help SCRIPT: the comment block at the top of SCRIPT (after the
# "#!" line), without the leading "# ".
print_help() {
  awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$1"
}

# resolve_program NAME: sets exe to the absolute path of
# invertible-elasticity in BUILD_DIR (default: build/ of this repository;
# a relative BUILD_DIR is taken relative to the current folder, before any
# cd) and exports BUILD_DIR as that absolute folder, for the scripts this
# one calls.
resolve_program() {
  local build_dir="${BUILD_DIR:-$top/build}"
  case "$build_dir" in
    /*) ;;
    *) build_dir="$PWD/$build_dir" ;;
  esac
  export BUILD_DIR="$build_dir"
  exe="$build_dir/invertible-elasticity"
  [ -x "$exe" ] || {
    echo "$1: no program at $exe (build it first: scripts/setup, or set BUILD_DIR)" >&2
    exit 1
  }
}

# parse_output_folder NAME [ARGUMENTS]: handles --help and the optional
# OUTPUT_FOLDER (default NAME); sets out (absolute, created) and out_shown
# (as given), and exe (resolve_program). "--" ends the options, so that a
# folder may start with "-".
parse_output_folder() {
  local name="$1"
  shift
  case "${1:-}" in
    -h | --help)
      print_help "$0"
      exit 0
      ;;
    --) shift ;;
    -*)
      echo "$name: unknown option '$1' ('$name --help' shows the usage)" >&2
      exit 2
      ;;
  esac
  if [ "$#" -gt 1 ]; then
    echo "$name: one OUTPUT_FOLDER at most, got $# arguments ('$name --help' shows the usage)" >&2
    exit 2
  fi
  out_shown="${1-$name}"
  if [ -z "$out_shown" ]; then
    echo "$name: OUTPUT_FOLDER is empty" >&2
    exit 2
  fi
  resolve_program "$name"
  case "$out_shown" in
    /*) out="$out_shown" ;;
    *) out="$PWD/$out_shown" ;;
  esac
  mkdir -p -- "$out" || {
    echo "$name: cannot create the output folder '$out_shown'" >&2
    exit 1
  }
}
