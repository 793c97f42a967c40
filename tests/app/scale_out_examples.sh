#!/usr/bin/env bash
# The scale-out examples (examples/scale-out) run as a scheduler would run them, on the small study:
# the Slurm array's tasks and merge with Slurm's variables set by hand, the Kubernetes Jobs' commands
# with each pod's index (their volumes mapped to temporary folders), and the MPI batch script on this
# machine. Each merged folder must hold a single run's bytes.
#   scale_out_examples.sh WEARPLACE_BINARY SOURCE_DIR
set -euo pipefail
bin=$1; src=$2
ex=$src/examples/scale-out
study=$src/tests/data/small_study.yaml
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
same() {  # the files a single run writes, byte for byte
  for f in results.json candidates.csv task.csv scene.json; do cmp -s "$tmp/single/$f" "$1/$f" || fail "$2: $f differs from the single run's"; done
}

"$bin" run "$study" --out "$tmp/single" --threads 2 --quiet --no-report >/dev/null

# Slurm: an array of 3 tasks, then the merge
for i in 0 1 2; do
  SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=1 WEARPLACE=$bin bash "$ex/slurm-shards.sbatch" "$study" "$tmp/slurm-parts" >/dev/null
done
SLURM_CPUS_PER_TASK=2 WEARPLACE=$bin bash "$ex/slurm-merge.sbatch" "$tmp/slurm-parts" "$tmp/slurm-out" >/dev/null
same "$tmp/slurm-out" "slurm-shards + slurm-merge"
# outside an array job the script says how to submit it
if bash "$ex/slurm-shards.sbatch" "$study" "$tmp/x" 2>"$tmp/err"; then fail "slurm-shards.sbatch ran outside an array job"; fi
grep -q "submit as an array job" "$tmp/err" || fail "slurm-shards.sbatch: $(cat "$tmp/err")"

# Kubernetes: the Indexed Job's pods, then the merge Job, their commands taken from the manifest
python3 - "$ex/kubernetes-job.yaml" "$tmp/k8s" <<'PY'
import re, sys, yaml
docs = list(yaml.safe_load_all(open(sys.argv[1])))
shards, merge = docs
assert shards["spec"]["completionMode"] == "Indexed", "the shards' Job is not Indexed"
n = shards["spec"]["completions"]
args = shards["spec"]["template"]["spec"]["containers"][0]["args"][0]
m = re.search(r'--shard "\$JOB_COMPLETION_INDEX/(\d+)"', args)
assert m and int(m.group(1)) == n, f"--shard's N ({m and m.group(1)}) is not the Job's completions ({n})"
with open(sys.argv[2] + ".shard.sh", "w") as f: f.write(args + "\n")
with open(sys.argv[2] + ".merge.sh", "w") as f: f.write(merge["spec"]["template"]["spec"]["containers"][0]["args"][0] + "\n")
with open(sys.argv[2] + ".n", "w") as f: f.write(str(n))
PY
mkdir -p "$tmp/k8s-results/parts"
map() { sed -e "s|/cells/cell-a/study.yaml|$study|g" -e "s|/results|$tmp/k8s-results|g" -e "s|^wearplace |$bin |" "$1"; }
n=$(cat "$tmp/k8s.n")
for ((i = 0; i < n; i++)); do JOB_COMPLETION_INDEX=$i sh -c "$(map "$tmp/k8s.shard.sh")" >/dev/null; done
sh -c "$(map "$tmp/k8s.merge.sh")" >/dev/null
same "$tmp/k8s-results/reports/cell-a" "the Kubernetes Jobs"

# Slurm with MPI, on this machine (one node: one rank)
if command -v mpirun >/dev/null; then
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 SLURM_CPUS_PER_TASK=2 WEARPLACE=$bin \
    bash "$ex/slurm-mpi.sbatch" "$study" "$tmp/mpi-out" >/dev/null
  same "$tmp/mpi-out" "slurm-mpi.sbatch"
else
  echo "SKIPPED LOUDLY: slurm-mpi.sbatch not run: no mpirun (scripts/install-deps.sh installs openmpi-bin)" >&2
fi
echo "scale-out examples: Slurm array and merge, Kubernetes Indexed Job and merge, Slurm MPI: the single run's bytes"
