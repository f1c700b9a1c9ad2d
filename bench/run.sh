#!/usr/bin/env bash
# bench/run.sh — the side-by-side benchmarks of docs/performance.md, from a clean build:
#   raca against POV-Ray 3.7 (whole process, peak memory, image difference), raca's
#   intersection against Embree 3, softgra against Mesa's llvmpipe, the micro-benchmarks.
# Writes its tables into docs/performance.md (between the <!-- bench:NAME --> markers).
#
#   bench/run.sh [--build DIR] [--work DIR] [--runs N] [--sizes "1k 10k 100k 1m"]
#                [--threads N] [--busy] [--f3d-only] [--no-install] [--no-doc] [--report-only]
#
# --build: the build folder (default build-bench; configured and built here, Release, -j2);
# --work: scenes, images and raw timings (default BUILD/bench-run; emptied first); --runs: timed runs of
# each program (median; default 5), alternated with the peer's run by run; --threads:
# for every program (default 2); --busy: keep one core busy with a spinning process
# throughout (a shared machine, a CI runner) and measure only --threads 1 against 2 (raw
# data in BUILD/bench-run-busy); --f3d-only: measure and write only the table
# of softgra against f3d (sizes 100k and 1m of --sizes); --no-install: skip bench/install-bench-deps.sh;
# --no-doc: leave docs/performance.md alone (the tables stay in WORK/results);
# --report-only: measure nothing, rebuild the tables (and the doc) from WORK's raw data.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-bench
work=""
runs=5
sizes="1k 10k 100k 1m"
threads=2
install=1
write_doc=1
report_only=0
busy=0
f3d_only=0
doc=$root/docs/performance.md
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$(realpath -m "$2"); shift 2 ;;
    --work) work=$(realpath -m "$2"); shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --no-install) install=0; shift ;;
    --busy) busy=1; shift ;;
    --f3d-only) f3d_only=1; shift ;;
    --no-doc) write_doc=0; shift ;;
    --report-only) report_only=1; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "bench/run.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ "$runs" -ge 1 ] 2>/dev/null || { echo "bench/run.sh: --runs must be a positive integer" >&2; exit 2; }
# A --busy run keeps its raw data apart, so that the idle run's stays.
if [ "$busy" = 1 ]; then work=${work:-$build/bench-run-busy}; else work=${work:-$build/bench-run}; fi
started=$(date +%s)
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
say() { echo "[bench $(( $(date +%s) - started ))s] $*" >&2; }

bin=$build/bin
have() { [ -x "$bin/$1" ]; }
# core_probe: whether the two vCPUs slow each other (a virtual machine's vCPUs may share a
# core, or its execution units, with each other or a neighbour): the 1k scene's primary rays
# of embree_rays on the first vCPU alone, then with the same run on the second; prints
# together / alone (about 1 for cores of their own, 0.6 seen when shared), "-" where it
# cannot run. Ours and Embree's code lose differently there (docs/performance.md).
probe_rate() {
  taskset -c "$1" "$bin/embree_rays" "$work/scenes/1k/scene.obj" "$work/scenes/1k/user.txt" --threads 1 --runs 3 \
    2> /dev/null | awk '/^primary.ours_mrays_s:/ { print $2 }'
}
core_probe() {
  if ! have embree_rays || ! command -v taskset > /dev/null || [ "$(nproc)" -lt 2 ] ||
     [ ! -f "$work/scenes/1k/scene.obj" ]; then
    echo -
    return
  fi
  local alone together other
  alone=$(probe_rate 0)
  probe_rate 1 > /dev/null &
  other=$!
  together=$(probe_rate 0)
  wait "$other"  # that run only (a bare wait would also wait on a --busy run's spinner)
  awk -v a="$alone" -v t="$together" 'BEGIN { if (a > 0) printf "%.2f", t / a; else print "-" }'
}
res=$work/results
export LP_NUM_THREADS=$threads

# --- dependencies and build ----------------------------------------------------------
if [ "$report_only" = 0 ]; then
  if [ "$install" = 1 ]; then "$root/bench/install-bench-deps.sh"; fi
  rm -rf "$work"
  mkdir -p "$work/results" "$work/data"
  date -u '+%Y-%m-%d %H:%M UTC' > "$work/date"
  say "configuring and building $build (Release, -j2)"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSR_BUILD_TESTS=OFF > "$work/build.log" 2>&1
  cmake --build "$build" -j2 >> "$work/build.log" 2>&1 || { tail -20 "$work/build.log" >&2; exit 1; }
  echo "$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo -)$(git -C "$root" diff --quiet 2>/dev/null || echo ' with uncommitted changes')" > "$work/git"
  for t in raca softgra scene2pov scene2obj check donut sphere; do
    [ -x "$bin/$t" ] || { echo "bench/run.sh: $bin/$t was not built" >&2; exit 1; }
  done
  for t in embree_rays osmesa_gouraud sr-micro; do have "$t" || say "note: $t not built (its library is missing); its table stays empty"; done
  command -v povray > /dev/null || { echo "bench/run.sh: povray not found" >&2; exit 1; }
  command -v idiff > /dev/null || { echo "bench/run.sh: idiff not found" >&2; exit 1; }

  say "generating scenes: $sizes"
  "$root/bench/make-scenes.sh" "$build" "$work/scenes" > /dev/null
  core_probe > "$work/probe-start"
elif [ ! -d "$work/data" ]; then
  echo "bench/run.sh: --report-only: no measurements in $work" >&2
  exit 2
fi

# --- helpers ----------------------------------------------------------------------------
# timed FILE DIR CMD...: runs CMD in DIR; appends "wall_ns maxrss_kib" to FILE, and CMD's
# stdout to FILE.out (all runs) and its stderr to FILE.err (the last run).
timed() {
  local file=$1 dir=$2; shift 2
  local t0 t1
  t0=$(date +%s%N)
  if ! /usr/bin/time -f %M -o "$file.rss" env -C "$dir" "$@" > "$file.last" 2> "$file.err"; then
    echo "bench/run.sh: failed in $dir: $*" >&2
    tail -5 "$file.err" >&2
    exit 1
  fi
  t1=$(date +%s%N)
  echo "$(( t1 - t0 )) $(tail -1 "$file.rss")" >> "$file"
  cat "$file.last" >> "$file.out"
}
# median FILE COLUMN
median() {
  sort -g -k"$2" "$1" | awk -v k="$2" '{ a[NR] = $k } END { if (NR == 0) print "nan"; else if (NR % 2) print a[(NR + 1) / 2]; else print (a[NR / 2] + a[NR / 2 + 1]) / 2 }'
}
# stat_median FILE.out KEY: the median of a --stats key over all runs
stat_median() {
  grep "^$2: " "$1" | awk '{ print $2 }' > "$1.$2"
  median "$1.$2" 1
}
secs() { awk -v n="$1" 'BEGIN { printf "%.3f", n / 1e9 }'; }
mib() { awk -v k="$1" 'BEGIN { printf "%.0f", k / 1024 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "-" }'; }
polygons_of() { awk '/^polygons: /{ print $2; exit }' "$1"; }
# povray_time FILE.err LABEL: POV-Ray's own "LABEL Time: ... (S seconds)"
povray_time() { awk -v l="$2 Time:" 'index($0, l) { if (match($0, /\(([0-9.]+) seconds\)/)) { print substr($0, RSTART + 1, RLENGTH - 10); exit } }' "$1"; }

declare -A raca_opts=([noaa_sh]="--aa none" [noaa_ns]="--aa none --no-shadows"
                      [aa_sh]="--aa adaptive" [aa_ns]="--aa adaptive --no-shadows")
declare -A pov_opts=([noaa_sh]="-A" [noaa_ns]="-A +Q3"
                     [aa_sh]="+AM2 +A0.3 +R2" [aa_ns]="+AM2 +A0.3 +R2 +Q3")
declare -A cfg_name=([noaa_sh]="no AA, shadows" [noaa_ns]="no AA, no shadows"
                     [aa_sh]="adaptive AA, shadows" [aa_ns]="adaptive AA, no shadows")
configs="noaa_sh noaa_ns aa_sh aa_ns"

# write_doc_tables ONLY: the tables of WORK/results into docs/performance.md, between their
# markers (ONLY: just that table); a table not measured in this run keeps its old text.
write_doc_tables() {
  [ "$write_doc" = 1 ] && [ -f "$doc" ] || return 0
  local tmp
  tmp=$(mktemp "$doc.XXXXXX")
  awk -v dir="$res" -v only="$1" '
    match($0, /^<!-- bench:[a-z0-9_]+ -->$/) {
      name = substr($0, 12, length($0) - 15); print
      if (only != "" && name != only) next
      file = dir "/" name ".md"
      if ((getline line < file) <= 0) next  # not measured in this run: the old table stays
      print line
      while ((getline line < file) > 0) print line
      close(file); skip = 1; next
    }
    /^<!-- \/bench:[a-z0-9_]+ -->$/ { skip = 0 }
    !skip { print }' "$doc" > "$tmp"
  mv "$tmp" "$doc"
  say "tables written into $doc${1:+ ($1 only)}"
}

# --- softgra against f3d (VTK + Mesa llvmpipe under Xvfb) on the scenes as OBJ -----------
# Whole processes on the same triangles: scene2obj writes each scene as one OBJ mesh;
# softgra reads it like any mesh; f3d renders it to a PNG of the same size and camera.
# xvfb-run's own start-up (an X server started and stopped) is timed apart.
f3d_sizes=""
for s in 100k 1m; do case " $sizes " in *" $s "*) f3d_sizes="$f3d_sizes $s" ;; esac; done
if [ "$report_only" = 0 ] && { [ "$busy" = 0 ] || [ "$f3d_only" = 1 ]; }; then
  if command -v f3d > /dev/null && command -v xvfb-run > /dev/null; then
    for s in $f3d_sizes; do
      d=$work/scenes/$s
      data=$work/data/$s
      mkdir -p "$data"
      "$bin/scene2obj" "$d/scene.obj" "$d/user.txt" -o "$d/mesh.obj"
      # The camera of the user file: eye, look point, vertical field of view.
      read -r ex ey ez < <(awk '$1 == "eye" { print $2, $3, $4 }' "$d/user.txt")
      read -r lx ly lz < <(awk '$1 == "look" { print $2, $3, $4 }' "$d/user.txt")
      fov=$(awk '$1 == "fov" { print $2 }' "$d/user.txt")
      read -r w h < <(awk '$1 == "size" { print $2, $3 }' "$d/user.txt")
      say "$s: softgra vs f3d on mesh.obj, $runs alternating runs"
      for ((r = 1; r <= runs; ++r)); do
        timed "$data/xvfb" "$d" xvfb-run -a true
        timed "$data/f3d" "$d" xvfb-run -a f3d --output=f3d.png "--resolution=$w,$h" "--camera-position=$ex,$ey,$ez" \
          "--camera-focal-point=$lx,$ly,$lz" --camera-view-up=0,1,0 "--camera-view-angle=$fov" mesh.obj
        for a in none 3x3; do
          timed "$data/softgra_obj.$a" "$d" "$bin/softgra" mesh.obj user.txt -o "softgra-obj-$a.png" --threads "$threads" --quiet --stats --aa "$a"
        done
      done
    done
  else
    say "note: f3d or xvfb-run missing (bench/install-bench-deps.sh); the f3d table stays as it was"
  fi
fi
{
  echo "| scene | triangles | OBJ MB | xvfb-run start-up s | f3d whole process s | f3d less start-up s | softgra --aa none s (parse s) | f3d less start-up / softgra | softgra 3x3 s | f3d less start-up / softgra 3x3 |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  for s in $f3d_sizes; do
    data=$work/data/$s
    [ -f "$data/f3d" ] || continue
    xt=$(median "$data/xvfb" 1); ft=$(median "$data/f3d" 1)
    nt=$(median "$data/softgra_obj.none" 1); at=$(median "$data/softgra_obj.3x3" 1)
    less=$(awk -v a="$ft" -v b="$xt" 'BEGIN { print a - b }')
    tri=$(stat_median "$data/softgra_obj.none.out" softgra.polygons.in)
    mb=$(awk -v b="$(stat -c %s "$work/scenes/$s/mesh.obj")" 'BEGIN { printf "%.0f", b / 1e6 }')
    echo "| $s | $tri | $mb | $(secs "$xt") | $(secs "$ft") | $(secs "$less") | $(secs "$nt") ($(printf %.3f "$(stat_median "$data/softgra_obj.none.out" time.parse)")) | $(ratio "$less" "$nt") | $(secs "$at") | $(ratio "$less" "$at") |"
  done
} > "$res/f3d.md"
if [ "$f3d_only" = 1 ]; then
  write_doc_tables f3d
  say "done; raw data in $work"
  exit 0
fi

# --- raca against POV-Ray, softgra's whole process --------------------------------------
if [ "$report_only" = 0 ] && [ "$busy" = 1 ]; then
  # Another process keeps one core busy until the measurements end.
  ( trap 'exit 0' TERM; while :; do :; done ) &
  spinner=$!
  trap 'kill $spinner 2>/dev/null || true' EXIT
  echo "one core kept busy by a spinning process" > "$work/busy"
fi
if [ "$report_only" = 0 ] && [ "$busy" = 0 ]; then
  for s in $sizes; do
    d=$work/scenes/$s
    data=$work/data/$s
    mkdir -p "$data"
    "$bin/scene2pov" "$d/scene.obj" "$d/user.txt" > "$d/scene.pov"
    say "$s: raca vs POV-Ray, $runs alternating runs of 4 modes; softgra none/3x3"
    for ((r = 1; r <= runs; ++r)); do
      for c in $configs; do
        # shellcheck disable=SC2086
        timed "$data/raca.$c" "$d" "$bin/raca" scene.obj user.txt -o "raca-$c.png" --threads "$threads" --quiet --stats ${raca_opts[$c]}
        # shellcheck disable=SC2086
        timed "$data/pov.$c" "$d" povray +Iscene.pov "+Opov-$c.png" +W1024 +H768 "+WT$threads" -D +FN File_Gamma=1.0 ${pov_opts[$c]}
      done
      for a in none 3x3; do
        timed "$data/softgra.$a" "$d" "$bin/softgra" scene.obj user.txt -o "softgra-$a.png" --threads "$threads" --quiet --stats --aa "$a"
      done
    done
  done

  # --- the same scenes written out: every polygon in one object, no copies to share ------
  # (scene2obj's mesh, as the f3d comparison reads it); POV-Ray's scene is the same either
  # way, so raca's times are set against POV-Ray's adaptive-AA runs above.
  for s in 100k 1m; do
    case " $sizes " in *" $s "*) ;; *) continue ;; esac
    d=$work/scenes/$s
    [ -f "$d/mesh.obj" ] || "$bin/scene2obj" "$d/scene.obj" "$d/user.txt" -o "$d/mesh.obj"
    say "$s: raca on the scene written out, $runs runs"
    for ((r = 1; r <= runs; ++r)); do
      timed "$work/data/$s/raca_flat.aa_sh" "$d" "$bin/raca" mesh.obj user.txt -o raca-flat.png --threads "$threads" --quiet --stats ${raca_opts[aa_sh]}
    done
  done

fi
if [ "$report_only" = 0 ]; then
  # --- 1 thread against 2: each renderer's phases (all that --busy measures) --------------
  for s in 100k 1m; do
    case " $sizes " in *" $s "*) ;; *) continue ;; esac
    d=$work/scenes/$s
    mkdir -p "$work/data/$s"
    say "$s: --threads 1 against --threads 2, $runs alternating runs"
    for ((r = 1; r <= runs; ++r)); do
      for t in 1 2; do
        timed "$work/data/$s/threads.softgra.$t" "$d" "$bin/softgra" scene.obj user.txt -o "threads-softgra.png" --threads "$t" --quiet --stats
        timed "$work/data/$s/threads.raca.$t" "$d" "$bin/raca" scene.obj user.txt -o "threads-raca.png" --threads "$t" --quiet --stats
      done
    done
  done

fi
if [ "$report_only" = 0 ] && [ "$busy" = 0 ]; then
  # --- 10^9 placed polygons (raca keeps the copies) --------------------------------------
  if [ -d "$work/scenes/giga" ]; then
    mkdir -p "$work/data/giga"
    say "giga: raca, $runs runs (10^9 placed polygons, adaptive AA, shadows)"
    for ((r = 1; r <= runs; ++r)); do
      timed "$work/data/giga/raca" "$work/scenes/giga" "$bin/raca" scene.obj user.txt -o raca.png --threads "$threads" --quiet --stats
    done
  fi

  # --- raca's intersection against Embree ----------------------------------------------
  echo "| scene | polygons | BVH build ms ours / Embree | primary Mrays/s ours | Embree | ours / Embree | ids agree % | shadow Mrays/s ours | Embree | ours / Embree | agree % |" > "$res/embree.md"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|" >> "$res/embree.md"
  if have embree_rays; then
    for s in $sizes; do
      say "$s: raca Tracer vs Embree"
      d=$work/scenes/$s
      "$bin/embree_rays" "$d/scene.obj" "$d/user.txt" --threads "$threads" --runs "$runs" --label "$s" --table "$res/embree.md" \
        > "$work/data/$s/embree.txt" || say "note: $s: embree_rays reports an agreement below 99.9% (see $work/data/$s/embree.txt)"
    done
    # The same rays on the scenes written out (one object of every polygon: no copies).
    for s in 100k 1m; do
      case " $sizes " in *" $s "*) ;; *) continue ;; esac
      d=$work/scenes/$s
      [ -f "$d/mesh.obj" ] || continue
      say "$s: raca Tracer vs Embree, the scene written out"
      "$bin/embree_rays" "$d/mesh.obj" "$d/user.txt" --threads "$threads" --runs "$runs" --label "$s written out" --table "$res/embree.md" \
        > "$work/data/$s/embree_flat.txt" || say "note: $s written out: embree_rays reports an agreement below 99.9% (see $work/data/$s/embree_flat.txt)"
    done
  fi
  # --- softgra against llvmpipe --------------------------------------------------------
  echo "| scene | polygons | AA | samples | softgra render ms | llvmpipe draw + readback + 3x3 filter = total ms | softgra / llvmpipe | RMSE softgra vs llvmpipe |" > "$res/osmesa.md"
  echo "|---|---:|---|---|---:|---:|---:|---:|" >> "$res/osmesa.md"
  if have osmesa_gouraud; then
    for s in $sizes; do
      say "$s: softgra vs llvmpipe"
      d=$work/scenes/$s
      "$bin/osmesa_gouraud" "$d/scene.obj" "$d/user.txt" --threads "$threads" --runs "$runs" --label "$s" --table "$res/osmesa.md" \
        --images "$d/gl-" > "$work/data/$s/osmesa.txt"
    done
  fi
  # --- micro-benchmarks ----------------------------------------------------------------
  if have sr-micro; then
    say "micro-benchmarks"
    "$bin/sr-micro" --benchmark_min_time=0.2 --benchmark_color=false > "$res/micro.txt" 2> "$res/micro.err"
  fi
fi
if [ "$report_only" = 0 ]; then
  echo "$runs $threads" > "$work/settings"
  echo "$load_start" > "$work/load-start"
  cut -d' ' -f1-3 /proc/loadavg > "$work/load-end"
  # The measurements are over: a --busy run's spinner stops before the probe, which would
  # otherwise measure it.
  if [ -n "${spinner:-}" ]; then
    kill "$spinner" 2> /dev/null || true
    wait "$spinner" 2> /dev/null || true
  fi
  core_probe > "$work/probe-end"
  echo $(( $(date +%s) - started )) > "$work/seconds"
fi

# A --busy run measured the threads only: the other tables are not made from it.
busy_run=0
if [ "$busy" = 1 ] || [ -f "$work/busy" ]; then busy_run=1; fi
if [ "$busy_run" = 0 ]; then
{
  echo "| scene | polygons | mode | raca s | POV-Ray s | raca / POV | POV / raca | raca MiB | POV MiB |"
  echo "|---|---:|---|---:|---:|---:|---:|---:|---:|"
  for s in $sizes; do
    data=$work/data/$s
    n=$(polygons_of "$data/raca.aa_sh.out")
    for c in $configs; do
      rt=$(median "$data/raca.$c" 1); pt=$(median "$data/pov.$c" 1)
      echo "| $s | $n | ${cfg_name[$c]} | $(secs "$rt") | $(secs "$pt") | $(ratio "$rt" "$pt") | $(ratio "$pt" "$rt") | $(mib "$(median "$data/raca.$c" 2)") | $(mib "$(median "$data/pov.$c" 2)") |"
    done
  done
} > "$res/raca_pov.md"

{
  echo "| scene | polygons | raca parse + place s | raca render s (AA, shadows) | raca write s | POV-Ray parse s | POV-Ray bounding s | POV-Ray trace s (AM2, shadows) |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|"
  for s in $sizes; do
    data=$work/data/$s
    out=$data/raca.aa_sh.out
    n=$(polygons_of "$out")
    pf=$(awk -v a="$(stat_median "$out" time.parse)" -v b="$(stat_median "$out" time.place)" 'BEGIN { printf "%.3f", a + b }')
    echo "| $s | $n | $pf | $(printf %.3f "$(stat_median "$out" time.render)") | $(printf %.3f "$(stat_median "$out" time.write)") | $(povray_time "$data/pov.aa_sh.err" Parse) | $(povray_time "$data/pov.aa_sh.err" Bounding) | $(povray_time "$data/pov.aa_sh.err" Trace) |"
  done
} > "$res/phases.md"

# raca's render phase split (--stats: thread seconds of tracing and shading the samples; the
# rest is the corner grid and antialiasing's bookkeeping), and raca on the written-out scenes.
split_row() {  # split_row LABEL STATS-FILE
  local f=$2
  awk -v l="$1" -v a="$(stat_median "$f" raca.time.trace_primary)" -v b="$(stat_median "$f" raca.time.trace_shadow)" \
      -v c="$(stat_median "$f" raca.time.shade)" -v d="$(stat_median "$f" raca.time.outside_samples)" \
      -v r="$(stat_median "$f" time.render)" -v bu="$(stat_median "$f" raca.time.build)" 'BEGIN {
    t = a + b + c + d; printf "| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f %% |\n", l, r, bu, a, b, c, d, (t > 0 ? 100 * (c + d) / t : 0) }'
}
{
  echo "| scene | render s (wall) | of which build s | trace primary s | trace shadow s | shade s | outside samples s | not tracing |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|"
  for s in $sizes; do
    data=$work/data/$s
    [ -f "$data/raca.aa_sh.out" ] && split_row "$s" "$data/raca.aa_sh.out"
    [ -f "$data/raca_flat.aa_sh.out" ] && split_row "$s written out" "$data/raca_flat.aa_sh.out"
  done
} > "$res/split.md"
{
  echo "| scene | polygons | raca s (written out) | parse + place s | render s | raca MiB | POV-Ray s | POV / raca | POV-Ray MiB |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
  for s in 100k 1m; do
    data=$work/data/$s
    [ -f "$data/raca_flat.aa_sh" ] || continue
    out=$data/raca_flat.aa_sh.out
    rt=$(median "$data/raca_flat.aa_sh" 1); pt=$(median "$data/pov.aa_sh" 1)
    pf=$(awk -v a="$(stat_median "$out" time.parse)" -v b="$(stat_median "$out" time.place)" 'BEGIN { printf "%.3f", a + b }')
    echo "| $s | $(polygons_of "$out") | $(secs "$rt") | $pf | $(printf %.3f "$(stat_median "$out" time.render)") | $(mib "$(median "$data/raca_flat.aa_sh" 2)") | $(secs "$pt") | $(ratio "$pt" "$rt") | $(mib "$(median "$data/pov.aa_sh" 2)") |"
  done
} > "$res/written_out.md"

{
  echo "| scene | mode | RMSE (0..1) | RMSE (8-bit levels) | max difference | pixels that differ |"
  echo "|---|---|---:|---:|---:|---:|"
  for s in $sizes; do
    d=$work/scenes/$s
    for c in $configs; do
      idiff -v -a -fail 1e-6 -warn 1e-6 "$d/raca-$c.png" "$d/pov-$c.png" > "$work/data/$s/idiff.$c.txt" 2>&1 || true
      awk -v s="$s" -v m="${cfg_name[$c]}" '
        /RMS error/ { rms = $4 }
        /Max error/ { max = $4 }
        /pixels .* over/ { if (!pix) { pix = $1 " (" substr($3, 2, length($3) - 2) ")" } }
        END { if (pix == "") pix = "0"; printf "| %s | %s | %.6f | %.3f | %.4f | %s |\n", s, m, rms, rms * 255, max, pix }' "$work/data/$s/idiff.$c.txt"
    done
  done
} > "$res/images.md"

{
  echo "| scene | mode | raca primary rays | raca shadow rays | POV-Ray rays | POV-Ray shadow ray tests |"
  echo "|---|---|---:|---:|---:|---:|"
  for s in $sizes; do
    data=$work/data/$s
    for c in $configs; do
      awk '/^raca.rays.primary:/ { p = $2 } /^raca.rays.shadow:/ { sh = $2 } END { printf "%s %s ", p, sh }' "$data/raca.$c.last" > "$data/work.$c"
      awk '/^Rays:/ { print $2 } /^Shadow Ray Tests:/ { print $4 }' "$data/pov.$c.err" | tr '\n' ' ' >> "$data/work.$c"
      read -r rp rs pp ps < "$data/work.$c" || true
      echo "| $s | ${cfg_name[$c]} | $rp | $rs | $pp | ${ps:-0} |"
    done
  done
} > "$res/work.md"

{
  echo "| scene | polygons | AA | softgra process s | softgra render phase s | MiB |"
  echo "|---|---:|---|---:|---:|---:|"
  for s in $sizes; do
    data=$work/data/$s
    n=$(polygons_of "$data/raca.aa_sh.out")
    for a in none 3x3; do
      echo "| $s | $n | $a | $(secs "$(median "$data/softgra.$a" 1)") | $(printf %.3f "$(stat_median "$data/softgra.$a.out" time.render)") | $(mib "$(median "$data/softgra.$a" 2)") |"
    done
  done
} > "$res/softgra_process.md"

{
  echo "| scene | polygons | raca MiB (adaptive AA, shadows) | softgra MiB (3x3) | POV-Ray MiB (+AM2, shadows) | raca / POV | softgra / POV |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
  for s in $sizes; do
    data=$work/data/$s
    rr=$(median "$data/raca.aa_sh" 2); sg=$(median "$data/softgra.3x3" 2); pr=$(median "$data/pov.aa_sh" 2)
    echo "| $s | $(polygons_of "$data/raca.aa_sh.out") | $(mib "$rr") | $(mib "$sg") | $(mib "$pr") | $(ratio "$rr" "$pr") | $(ratio "$sg" "$pr") |"
  done
} > "$res/memory.md"

# --- scaling (from embree_rays and raca's --stats) -------------------------------------
{
  echo "| scene | polygons | ours ns per primary ray (thread time) | Embree ns per primary ray | ours box tests per ray | ours polygon tests per ray | raca parse + place s |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
  for s in $sizes; do
    e=$work/data/$s/embree.txt
    [ -s "$e" ] || continue
    out=$work/data/$s/raca.aa_sh.out
    awk -v s="$s" -v th="$threads" -v pf="$(awk -v a="$(stat_median "$out" time.parse)" -v b="$(stat_median "$out" time.place)" 'BEGIN { printf "%.3f", a + b }')" '
      /^polygons:/ { n = $2 } /^primary.rays:/ { rays = $2 } /^primary.embree_s:/ { es = $2 }
      /^primary.ours_ns_per_ray:/ { ns = $2 } /^primary.ours_box_tests_per_ray:/ { bt = $2 }
      /^primary.ours_polygon_tests_per_ray:/ { pt = $2 }
      END { printf "| %s | %d | %.0f | %.0f | %.1f | %.2f | %s |\n", s, n, ns, 1e9 * es * th / rays, bt, pt, pf }' "$e"
  done
} > "$res/scaling.md"
fi

# --- threads table ---------------------------------------------------------------------
{
  echo "| scene | program | phase | --threads 1 s | --threads 2 s | 2 / 1 |"
  echo "|---|---|---|---:|---:|---:|"
  for s in 100k 1m; do
    for p in softgra raca; do
      a=$work/data/$s/threads.$p.1
      b=$work/data/$s/threads.$p.2
      [ -f "$a" ] && [ -f "$b" ] || continue
      t1=$(median "$a" 1); t2=$(median "$b" 1)
      awk -v s="$s" -v p="$p" -v a="$t1" -v b="$t2" 'BEGIN { printf "| %s | %s | whole process | %.3f | %.3f | %.2f |\n", s, p, a / 1e9, b / 1e9, b / a }'
      if [ "$p" = softgra ]; then phases="softgra.time.prepare softgra.time.sort softgra.time.scan"; else phases="time.render"; fi
      for k in $phases; do
        x=$(stat_median "$a.out" "$k"); y=$(stat_median "$b.out" "$k")
        awk -v s="$s" -v p="$p" -v k="$k" -v a="$x" -v b="$y" 'BEGIN { if (a > 0) printf "| %s | %s | %s | %.3f | %.3f | %.2f |\n", s, p, k, a, b, b / a }'
      done
    done
  done
} > "$res/threads.md"

# --- micro-benchmark table ---------------------------------------------------------
if [ "$busy_run" = 0 ]; then
if [ -s "$res/micro.txt" ]; then
  { echo '```'; grep -E "^(BM_|Benchmark|-)" "$res/micro.txt"; echo '```'; } > "$res/micro.md"
else
  echo "(sr-micro not built: Google Benchmark missing)" > "$res/micro.md"
fi

# --- targets -------------------------------------------------------------------------
{
  echo "| target | scene | measured | target | verdict |"
  echo "|---|---|---:|---:|---|"
  for s in 100k 1m; do
    data=$work/data/$s
    [ -f "$data/raca.aa_sh" ] || continue
    sp=$(ratio "$(median "$data/pov.aa_sh" 1)" "$(median "$data/raca.aa_sh" 1)")
    want=4; [ "$s" = 1m ] && want=8
    awk -v s="$s" -v v="$sp" -v w="$want" 'BEGIN { printf "| raca adaptive AA + shadows, whole process, POV-Ray +AM2 time / raca time | %s | %.2f× | ≥ %d× | %s |\n", s, v, w, (v >= w ? "met" : sprintf("short by %.1f×", w / v)) }'
    if [ -f "$data/raca_flat.aa_sh" ]; then
      sp=$(ratio "$(median "$data/pov.aa_sh" 1)" "$(median "$data/raca_flat.aa_sh" 1)")
      awk -v s="$s" -v v="$sp" -v w="$want" 'BEGIN { printf "| the same, the scene written out (one object) | %s | %.2f× | ≥ %d× | %s |\n", s, v, w, (v >= w ? "met" : sprintf("short by %.1f×", w / v)) }'
    fi
    if [ "$s" = 100k ] && grep -q '^raca.time.trace_primary: ' "$data/raca.aa_sh.out"; then
      awk -v a="$(stat_median "$data/raca.aa_sh.out" raca.time.trace_primary)" -v b="$(stat_median "$data/raca.aa_sh.out" raca.time.trace_shadow)" \
          -v c="$(stat_median "$data/raca.aa_sh.out" raca.time.shade)" -v d="$(stat_median "$data/raca.aa_sh.out" raca.time.outside_samples)" 'BEGIN {
        t = a + b + c + d; v = t > 0 ? 100 * (c + d) / t : 0
        printf "| work not tracing, share of raca'"'"'s render phase (thread time) | 100k | %.0f %% | ≤ 30 %% | %s |\n", v, (v <= 30 ? "met" : sprintf("short by %.1f×", v / 30)) }'
    fi
    for e in "embree:" "embree_flat:, the scene written out"; do
      [ -f "$data/${e%%:*}.txt" ] || continue
      for k in primary shadow; do
        v=$(awk -v k="$k.ratio_ours_embree:" '$1 == k { print $2 }' "$data/${e%%:*}.txt")
        awk -v s="$s" -v k="$k" -v v="$v" -v w="${e#*:}" 'BEGIN { printf "| raca %s rays/s / Embree rtc%s1 rays/s%s | %s | %.2f | ≥ 0.8 | %s |\n", k, (k == "primary" ? "Intersect" : "Occluded"), w, s, v, (v >= 0.8 ? "met" : sprintf("short by %.1f×", 0.8 / v)) }'
      done
    done
    if [ -f "$data/osmesa.txt" ]; then
      sgr=$(awk '$1 == "3x3.softgra_render_s:" { print $2 }' "$data/osmesa.txt")
      glt=$(awk '$1 == "3x3.mesa_total_s:" { print $2 }' "$data/osmesa.txt")
      awk -v s="$s" -v a="$sgr" -v b="$glt" 'BEGIN { v = a / b; printf "| softgra 3x3 render phase / llvmpipe 3072x2304 + box filter | %s | %.2f | < 1 | %s |\n", s, v, (v < 1 ? "met" : sprintf("short by %.1f×", v)) }'
      sgp=$(median "$data/softgra.3x3" 1)
      awk -v s="$s" -v a="$sgp" -v b="$glt" 'BEGIN { v = a / 1e9 / b; printf "| softgra 3x3 whole process / llvmpipe 3072x2304 + box filter | %s | %.2f | ≤ 2 | %s |\n", s, v, (v <= 2 ? "met" : sprintf("short by %.1f×", v / 2)) }'
    fi
  done
  data=$work/data/1m
  if [ -f "$data/raca.aa_sh" ]; then
    pr=$(median "$data/pov.aa_sh" 2)
    for p in "raca adaptive AA + shadows:raca.aa_sh" "softgra 3x3:softgra.3x3"; do
      m=$(median "$data/${p#*:}" 2)
      awk -v n="${p%%:*}" -v m="$m" -v p="$pr" 'BEGIN { printf "| peak memory, %s | 1m | %.0f MiB | < POV-Ray %.0f MiB | %s |\n", n, m / 1024, p / 1024, (m < p ? "met" : sprintf("short by %.1f×", m / p)) }'
    done
    m=$(median "$data/raca.aa_sh" 2)
    awk -v m="$m" 'BEGIN { printf "| peak memory, raca (instanced bench scene) | 1m | %.0f MiB | ≤ 108 MiB (a quarter of the flattened 433) | %s |\n", m / 1024, (m / 1024 <= 108 ? "met" : sprintf("short by %.1f×", m / 1024 / 108)) }'
    if [ -f "$data/raca_flat.aa_sh" ]; then
      m=$(median "$data/raca_flat.aa_sh" 2)
      awk -v m="$m" -v p="$pr" 'BEGIN { printf "| peak memory, raca, the scene written out | 1m | %.0f MiB | < POV-Ray %.0f MiB | %s |\n", m / 1024, p / 1024, (m < p ? "met" : sprintf("short by %.2f×", m / p)) }'
    fi
  fi
  g=$work/data/giga/raca
  if [ -f "$g" ]; then
    gt=$(median "$g" 1); gm=$(median "$g" 2)
    awk -v t="$gt" 'BEGIN { v = t / 1e9; printf "| raca 10^9 placed polygons, 1024×768, adaptive AA + shadows, whole process | giga | %.2f s | < 10 s | %s |\n", v, (v < 10 ? "met" : sprintf("short by %.1f×", v / 10)) }'
    awk -v m="$gm" 'BEGIN { v = m / 1024; printf "| peak memory, raca 10^9 placed polygons | giga | %.0f MiB | < 1024 MiB | %s |\n", v, (v < 1024 ? "met" : "short") }'
  fi
} > "$res/targets.md"
fi

# --- environment ---------------------------------------------------------------------
if [ -s "$work/settings" ]; then read -r runs threads < "$work/settings"; fi
load_start=$(cat "$work/load-start" 2>/dev/null || echo -)
load_end=$(cat "$work/load-end" 2>/dev/null || echo -)
{
  echo "| | |"
  echo "|---|---|"
  echo "| measured | $(cat "$work/date" 2>/dev/null || echo -) |"
  echo "| CPU | $(awk -F': ' '/model name/ { print $2; exit }' /proc/cpuinfo), $(nproc) cores |"
  echo "| threads (every program) | $threads (\`--threads $threads\`, POV-Ray \`+WT$threads\`, Embree \`threads=$threads\`, \`LP_NUM_THREADS=$threads\`) |"
  echo "| runs | median of $runs, ours and the peer alternating run by run |"
  echo "| load average (1, 5, 15 min) | $load_start at the start, $load_end at the end |"
  echo "| vCPU probe (one vCPU's ray rate with the other busy / alone) | $(cat "$work/probe-start" 2>/dev/null || echo -) at the start, $(cat "$work/probe-end" 2>/dev/null || echo -) at the end |"
  echo "| POV-Ray | $(povray --version 2>&1 | grep -m1 POV-Ray) |"
  echo "| Embree | $(dpkg-query -W -f='${Version}' libembree-dev 2>/dev/null || echo -) |"
  echo "| Mesa (OSMesa) | $(awk -F': ' '/^renderer:/ { print $2; exit }' "$work"/data/*/osmesa.txt 2>/dev/null || echo -), libosmesa6 $(dpkg-query -W -f='${Version}' libosmesa6 2>/dev/null || echo -) |"
  echo "| compiler | $(c++ --version | head -1) |"
  echo "| source (when measured) | $(cat "$work/git" 2>/dev/null || echo -) |"
  echo "| bench/run.sh took | $(cat "$work/seconds" 2>/dev/null || echo -) s (build included) |"
} > "$res/environment.md"

# --- into docs/performance.md --------------------------------------------------------
# With --busy only the table of threads on a busy machine is written (threads_busy); the
# rest of the page keeps its idle-machine numbers.
only=""
if [ "$busy" = 1 ] || [ -f "$work/busy" ]; then
  cp "$res/threads.md" "$res/threads_busy.md"
  only=threads_busy
fi
write_doc_tables "$only"
say "done; raw data in $work"
