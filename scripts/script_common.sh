# Sourced by scripts/figure1, figure3, figure6, figure7, figure9-11,
# make_doc_figures and benchmarks/simulation_scaling.sh (not a command):
# the --help text, the command line, the program.

# print_help SCRIPT: the comment block at the top of SCRIPT (after the
# "#!" line), without the leading "# ".
print_help() {
  awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$1"
}

# use_huge_pages: puts malloc's large blocks on transparent huge pages
# (glibc 2.35 and later; older ones ignore the tunable), added to a
# GLIBC_TUNABLES already set. Where the system's THP mode is madvise, as on
# this project's machines, the page faults of first touching the matrices
# and the AMG hierarchy were a third of the 10^6-DoF box's predictor; with
# it the step takes 26 s instead of 34 s on 2 ranks, the same results
# (doc/benchmarks.md). mpirun passes the environment on to its local ranks.
use_huge_pages() {
  case ":${GLIBC_TUNABLES:-}:" in
    *:glibc.malloc.hugetlb=*) ;;
    *) export GLIBC_TUNABLES="${GLIBC_TUNABLES:+$GLIBC_TUNABLES:}glibc.malloc.hugetlb=1" ;;
  esac
}

# resolve_program NAME: sets exe to the absolute path of
# invertible-elasticity in BUILD_DIR (default: build/ of this repository;
# a relative BUILD_DIR is taken relative to the current folder, before any
# cd) and exports BUILD_DIR as that absolute folder, for the scripts this
# one calls; use_huge_pages (above).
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
  use_huge_pages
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

# check_scene_environment NAME PRM [FOLDER]: SCENE_MESHES (tet, hex),
# SCENE_RANKS (positive integers), SCENE_CHECKPOINT, SCENE_RESUME and
# SCENE_RESOLUTION of run_scene (fine where parameter_files/FOLDER, by
# default experiments, has PRM's _fine variant), refused with one line
# and exit status 2 before anything is created.
check_scene_environment() {
  local name="$1" prm="$2" source="${3:-experiments}" word
  for word in ${SCENE_MESHES:-tet hex}; do
    case "$word" in
      tet | hex) ;;
      *) echo "$name: SCENE_MESHES: '$word' is neither tet nor hex" >&2
         exit 2 ;;
    esac
  done
  for word in ${SCENE_RANKS:-1 2}; do
    case "$word" in
      '' | *[!0-9]* | 0*) echo "$name: SCENE_RANKS: '$word' is not a positive number of MPI ranks" >&2
         exit 2 ;;
    esac
  done
  case "${SCENE_CHECKPOINT:-0}" in
    *[!0-9]* | 0?*) echo "$name: SCENE_CHECKPOINT: '$SCENE_CHECKPOINT' is not a number of steps (0: no checkpoints)" >&2
       exit 2 ;;
  esac
  case "${SCENE_RESUME:-0}" in
    0 | 1) ;;
    *) echo "$name: SCENE_RESUME: '$SCENE_RESUME' is neither 0 nor 1" >&2
       exit 2 ;;
  esac
  case "${SCENE_RESOLUTION:-quick}" in
    quick | fine) ;;
    *) echo "$name: SCENE_RESOLUTION: '$SCENE_RESOLUTION' is neither quick nor fine" >&2
       exit 2 ;;
  esac
  if [ "${SCENE_RESOLUTION:-quick}" = fine ] &&
     [ ! -f "$top/parameter_files/$source/${prm%.prm}_fine.prm" ]; then
    echo "$name: SCENE_RESOLUTION: this scene has no fine variant (no parameter_files/$source/${prm%.prm}_fine.prm)" >&2
    exit 2
  fi
}

# run_scene NAME PRM GEO CAMERA [FOLDER [FILE...]]: a contact scene
# (scripts/figure9, figure10, figure11, scene_balls, scene_pile,
# scene_coil) in $out:
# the parameter file PRM (of parameter_files/FOLDER, by default
# experiments) with its Gmsh script GEO (- for a generated mesh) and the
# surface obstacles' FILEs (its Surface file entries pointed at the
# copies) copied next to it, run on tetrahedra and on hexahedra
# (Geometry/Script cell type and Geometry/Cell type), serial
# and on 2 MPI ranks (SCENE_RANKS="1" runs serial only, SCENE_MESHES="tet"
# tetrahedra only, "hex" hexahedra only; SCENE_CHECKPOINT=N writes a
# checkpoint every N steps, SCENE_RESUME=1 continues a run whose
# VARIANT.partial/checkpoint exists with --restart instead of starting it
# afresh, its wall time the sum over the attempts; SCENE_RESOLUTION=fine
# runs PRM's variant at about ten times the cells, PRM with _fine before
# .prm, as NAME_fine); a table of the
# runs (NAME_runs.md); with ParaView's pvbatch (and xvfb-run where there
# is no display) the frames of the serial runs (scripts/render_scene.py,
# CAMERA as there), a picture of 4 of them per mesh (NAME.png) and an
# animation of the tetrahedral run (NAME.gif).
run_scene() {
  local name="$1" prm="$2" geo="$3" camera="$4" source="${5:-experiments}"
  local files=("${@:6}") file
  if [ "${SCENE_RESOLUTION:-quick}" = fine ]; then
    prm="${prm%.prm}_fine.prm"
    name="${name}_fine"
  fi
  cd "$out"
  if [ "$geo" != - ]; then
    cp "$top/parameter_files/$source/$geo" "$geo"
  fi
  for file in "${files[@]}"; do
    cp "$top/parameter_files/$source/$file" "$file"
  done
  if [ "$(id -u)" -eq 0 ]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  fi
  local ranks cells variant status
  : > runs.txt
  local meshes=() mesh
  for mesh in ${SCENE_MESHES:-tet hex}; do
    case "$mesh" in
      tet) meshes+=(simplex) ;;
      hex) meshes+=("tensor product") ;;
    esac
  done
  for cells in "${meshes[@]}"; do
    for ranks in ${SCENE_RANKS:-1 2}; do
      variant="${name}_$([ "$cells" = simplex ] && echo tet || echo hex)_np$ranks"
      sed -e "s|^\( *set Mesh file *=\).*|\1 $geo|" \
          -e "s|^\( *set Script cell type *=\).*|\1 $cells|" \
          -e "s|^\( *set Cell type *=\).*|\1 $cells|" \
          -e "s|^\( *set Output folder *=\).*|\1 $variant|" \
          -e "s|^\( *set Output interval *=.*\)|\1\n  set Checkpoint interval = ${SCENE_CHECKPOINT:-0}|" \
          -e "s|^\( *set Surface file *=\).*/\([^/]*\)$|\1 \2|" \
          "$top/parameter_files/$source/$prm" > "$variant.prm"
      local restart=()
      if [ "${SCENE_RESUME:-0}" = 1 ] && [ -f "$variant.partial/checkpoint/header.txt" ]; then
        restart=(--restart "$variant.partial")
        echo "$variant: resuming from $(grep '^step' "$variant.partial/checkpoint/header.txt")"
      else
        rm -rf "$variant" "$variant.partial" "$variant.time" "$variant.log"
      fi
      status=0
      if [ "$ranks" = 1 ]; then
        /usr/bin/time -a -f "%e" -o "$variant.time" "$exe" "${restart[@]}" "$variant.prm" >> "$variant.log" 2>&1 || status=$?
      else
        /usr/bin/time -a -f "%e" -o "$variant.time" \
          mpirun -np "$ranks" "$exe" "${restart[@]}" "$variant.prm" >> "$variant.log" 2>&1 || status=$?
      fi
      local wall
      wall=$(awk '{ s += $1 } END { printf "%.2f", s }' "$variant.time")
      echo "$variant $status $wall" >> runs.txt
      echo "$variant: exit $status, $wall s"
    done
  done
  /usr/bin/python3 - "$name" <<'PY'
import csv, os, sys
name = sys.argv[1]
# Obstacles' contacts and gaps, or (self-contact alone) the surface's.
lines = ["| run | exit | steps | Newton iterations | wall (s) | cells | inverted (max) | min J | active contacts or pairs (max) | min gap or distance (m) | clipped line searches |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
for entry in open("runs.txt"):
    variant, status, wall = entry.split()
    folder = variant if os.path.isdir(variant) else variant + ".partial"
    try:
        rows = list(csv.DictReader(open(os.path.join(folder, "statistics.csv"))))
    except OSError:
        rows = []
    if not rows:
        lines.append("| %s | %s | | | %s | | | | | | |" % (variant, status, wall))
        continue
    cells = "?"
    for line in open(variant + ".log"):
        if line.startswith("mesh:"):
            cells = line.split()[1]
            break
    lines.append("| %s | %s | %d | %d | %s | %s | %d | %.3g | %d | %.3g | %d |" % (
        variant, status, int(rows[-1]["step"]),
        sum(int(r["newton_iterations"]) for r in rows), wall, cells,
        max(int(r["inverted_cells"]) for r in rows),
        min(float(r["min_J"]) for r in rows),
        max(int(r.get("active_contacts", r.get("active_self_pairs", 0))) for r in rows),
        min(float(r.get("min_gap", r.get("min_self_distance", "nan"))) for r in rows),
        sum(int(r["clipped_line_searches"]) for r in rows)))
open(name + "_runs.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
  if ! command -v pvbatch > /dev/null; then
    echo "$name: no pvbatch (apt-get install paraview): no pictures"
    return 0
  fi
  local render=(pvbatch)
  if [ -z "${DISPLAY:-}" ] && command -v xvfb-run > /dev/null; then
    render=(xvfb-run -a -s "-screen 0 1024x768x24" pvbatch)
  fi
  for cells in tet hex; do
    variant="${name}_${cells}_np1"
    local folder="$variant"
    [ -d "$folder" ] || folder="$variant.partial"
    [ -d "$folder" ] || continue
    # Three tries: an X server that xvfb-run starts may refuse the first
    # connection ("bad X server connection").
    local try
    for try in 1 2 3; do
      if "${render[@]}" "$top/scripts/render_scene.py" "$folder" "frames_$cells" "$camera" > "render_$cells.log" 2>&1; then
        break
      fi
      [ "$try" = 3 ] && echo "$name: rendering $variant failed (render_$cells.log)"
      sleep 2
    done
  done
  /usr/bin/python3 - "$name" <<'PY'
import os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from PIL import Image
name = sys.argv[1]
rows = []
for cells in ["tet", "hex"]:
    listing = os.path.join("frames_" + cells, "times.txt")
    if os.path.exists(listing):
        rows.append((cells, [line.split() for line in open(listing)]))
if not rows:
    sys.exit(0)
fig, ax = plt.subplots(len(rows), 4, figsize=(16, 3.2 * len(rows)), squeeze=False)
for r, (cells, frames) in enumerate(rows):
    picks = [frames[round(k * (len(frames) - 1) / 3)] for k in range(4)]
    for c, (file, t) in enumerate(picks):
        image = Image.open(os.path.join("frames_" + cells, file)).convert("RGB")
        w, h = image.size
        ax[r][c].imshow(image.crop((w // 10, 0, w - w // 10, h)))
        ax[r][c].set_axis_off()
        ax[r][c].set_title("%s, t = %.3g s" % ("tetrahedra" if cells == "tet" else "hexahedra", float(t)), fontsize=10)
fig.tight_layout()
fig.savefig(name + ".png", dpi=60)
cells, frames = rows[0]
images = [Image.open(os.path.join("frames_" + cells, f)).convert("RGB").resize((400, 300)) for f, t in frames]
images = [im.quantize(colors=64) for im in images]
images[0].save(name + ".gif", save_all=True, append_images=images[1:], duration=100, loop=0)
print(name + ".png", name + ".gif")
PY
}
