#!/usr/bin/env bash
# Runs the fuzz targets of a WEARPLACE_FUZZ build, each for SECONDS (or for RUNS executions), on a seed
# corpus made from the examples and tests, and fails on any finding (a crash, a hang over 10 s, a leak,
# an exception other than an InputError, more than 2 GB of memory). tests/fuzz/README.md says more.
#
#   tests/fuzz/run.sh BUILD_DIR SECONDS [TARGET ...]        e.g. tests/fuzz/run.sh build-fuzz 60
#   RUNS=1000000 tests/fuzz/run.sh BUILD_DIR 0 fuzz_path    a fixed number of executions instead
set -euo pipefail
build=$(cd "${1:?usage: tests/fuzz/run.sh BUILD_DIR SECONDS [TARGET ...]}" && pwd)
seconds=${2:?usage: tests/fuzz/run.sh BUILD_DIR SECONDS [TARGET ...]}
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_path fuzz_study fuzz_cell fuzz_urdf fuzz_xacro fuzz_csv fuzz_mesh fuzz_part)
src="$(cd "$(dirname "$0")/../.." && pwd)"
work="$build/fuzz-work"
mkdir -p "$work"

# seeds: the files of the examples and tests a reader takes (csv and mesh: a first byte picks the kind)
seed() {
  local target=$1 dir=$2
  rm -rf "$dir" && mkdir -p "$dir"
  case $target in
    fuzz_path) cp "$src"/examples/paths/*.yaml "$src"/examples/workcell/edge.yaml "$dir"/ ;;
    fuzz_study) for f in "$src"/examples/*/study.yaml "$src"/tests/data/small_study.yaml; do cp "$f" "$dir/$(basename "$(dirname "$f")").yaml"; done ;;
    fuzz_cell) cp "$src"/assets/cells/workcell/cell.yaml "$dir"/ ;;
    fuzz_urdf) cp "$src"/assets/robots/ur3/ur3.urdf "$src"/tests/data/*.urdf "$dir"/
               find "$src"/tests/data/robots -name '*.urdf' -exec cp {} "$dir"/ \; ;;
    fuzz_xacro) # the real packages' xacro files (their includes and $(find)s resolve: the target's package path)
               find "$src"/tests/data/robots/ur_description/urdf "$src"/tests/data/xacro -name '*.xacro' | while read -r f; do
                 cp "$f" "$dir/$(basename "$(dirname "$(dirname "$f")")")_$(basename "$f")"
               done ;;
    fuzz_csv) { printf '\0'; cat "$src"/examples/torques/ur3_states.csv; } > "$dir/states"
              { printf '\1'; printf 't,x,y,z,roll_deg,pitch_deg,yaw_deg\n0,0,0,0,180,0,0\n0.1,0.01,0,0,180,0,10\n0.2,0.02,0,0,180,0,20\n'; } > "$dir/poses_rpy"
              { printf '\1'; printf 't,x,y,z,qx,qy,qz,qw\n0,0.3,0,0.2,0,0,0,1\n0.1,0.31,0,0.2,0,0,0,1\n'; } > "$dir/poses_quat"
              # an RTDE log of a 2-joint arm (the first byte's bits 2-4: the joint count - 1), both layouts
              { printf '\6'; printf 'timestamp actual_q_0 actual_q_1 actual_qd_0 actual_qd_1 target_moment_0 target_moment_1\n1.0 0 0 0 0 1 2\n1.008 0.01 0 1 0 1 2\n'; } > "$dir/rtde_spaces"
              { printf '\6'; printf 'timestamp,actual_q_0,actual_q_1,actual_qd_0,actual_qd_1,target_moment_0,target_moment_1\n1.0,0,0,0,0,1,2\n1.008,0.01,0,1,0,1,2\n'; } > "$dir/rtde_commas"
              { printf '\3'; printf 'timestamp actual_TCP_pose_0 actual_TCP_pose_1 actual_TCP_pose_2 actual_TCP_pose_3 actual_TCP_pose_4 actual_TCP_pose_5\n0 0.3 0 0.2 3.14 0 0\n0.008 0.301 0 0.2 3.14 0 0\n0.016 0.302 0 0.2 3.14 0 0\n'; } > "$dir/rtde_tcp" ;;
    fuzz_mesh) # (the index of each format in supported_mesh_formats(): stl obj ply gltf glb dae 3mf step stp iges igs)
               local i=0
               for f in box_mm.stl box_mm_ascii.stl box_m.obj box_m.ply box_mm_quads.ply box.gltf box_m_yup.dae box_in_zup.dae box_mm.3mf; do
                 case $f in *.stl) b=0 ;; *.obj) b=1 ;; *.ply) b=2 ;; *.gltf) b=3 ;; *.dae) b=5 ;; *.3mf) b=6 ;; esac
                 { printf "\\$(printf %03o $b)"; cat "$src/tests/data/meshes/$f"; } > "$dir/seed$i"; i=$((i + 1))
               done
               { printf '\7'; cat "$src/tests/data/cad/test_ocaf.stp"; } > "$dir/seed_step"
               { printf '\11'; cat "$src/tests/data/cad/testfile.igs"; } > "$dir/seed_iges" ;;
    fuzz_part) # the binary form of two chunks of 2 trajectories (first byte 2) and a part.json (first byte 1)
               python3 - "$dir" <<'PY'
import math, struct, sys
def chunk(k, m, T=2):
    status = bytes((0 if (i % 3 == 0) else 1 + (i % 6)) | (0x80 if i % 5 == 4 else 0) for i in range(m * T))
    ff = [0.3 + i / 1000 if status[i] == 0 else 0.0 for i in range(m * T)]
    task = [0.5 if i % 2 == 0 else math.nan for i in range(m)]
    rows = [f"A1,{k * 32},0,0,0,floor,0,LUF,valid,,0.3\n".encode(), b"", b"1,0,0,0,floor,0,0.4,0.5,0.1\n"]
    out = struct.pack("<IqQ", 0x4B4E4843, k, m * T)
    out += status + struct.pack(f"<{m * T}d", *ff) + struct.pack("<Q", m) + struct.pack(f"<{m}d", *task)
    out += struct.pack("<Q", len(rows)) + b"".join(struct.pack("<Q", len(r)) + r for r in rows)
    return out
open(sys.argv[1] + "/chunks", "wb").write(b"\x02" + chunk(0, 32) + chunk(3, 4))
open(sys.argv[1] + "/part_json", "wb").write(b"\x01" + b'{"format": "wearplace part", "format_version": 1, "study": "s", "study_file": "/s.yaml", "shard": 0, "shards": 2, "candidates": 100, "trajectories": 2, "chunk_size": 32, "chunks": 2, "chunks_bytes": 0, "chunks_hash": "00", "inputs": {"wearplace": "0.1.0"}}')
PY
               ;;
    *) echo "run.sh: no seeds for $target" >&2; return 1 ;;
  esac
}

failed=0
for t in "${targets[@]}"; do
  corpus="$work/corpus-$t"
  [ -d "$corpus" ] || seed "$t" "$corpus"
  limit=(-max_total_time="$seconds")
  [ -n "${RUNS:-}" ] && limit=(-runs="$RUNS")
  log="$work/$t.log"
  # (assimp allocates what a corrupt mesh declares: ASan's allocations are capped for the mesh target only,
  # the others' readers allocate up to their own limits, a path's samples some 400 MB)
  cap=""
  [ "$t" = fuzz_mesh ] && cap=":max_allocation_size_mb=256:allocator_may_return_null=1"
  echo "fuzz: $t ($( [ -n "${RUNS:-}" ] && echo "$RUNS runs" || echo "$seconds s")) on $(ls "$corpus" | wc -l) inputs"
  if (cd "$work" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1$cap UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        LSAN_OPTIONS=suppressions="$src/tests/fuzz/lsan.supp" \
        "$build/tests/fuzz/$t" "$corpus" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
        -artifact_prefix="$work/$t-" -print_final_stats=1) > "$log" 2>&1; then
    echo "fuzz: $t: $(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}') executions, no finding"
  else
    echo "fuzz: $t: FINDING (log $log; the input is in $work/$t-*)" >&2
    grep -E "ERROR|SUMMARY|finding|Test unit written" "$log" | head -20 >&2
    failed=1
  fi
done
exit $failed
