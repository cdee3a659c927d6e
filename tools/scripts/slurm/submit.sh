#!/usr/bin/env bash
# Runs a bifurc sweep on a Slurm cluster as a job array of N shards and a merge job that
# depends on it (docs/sweeps.md). The scheduler is the cluster's; nothing else is started.
#
#   tools/scripts/slurm/submit.sh --shards N --out DIR [--bifurc PATH] [--sbatch "OPTIONS"] -- SWEEP_ARGS...
#
# SWEEP_ARGS are bifurc sweep's (the base file and --param/--set/--cache/...; not --out,
# --shard). Shard K writes DIR/shard-K; the merge job writes DIR/merged (results.csv,
# aggregate.csv, figures, summary.txt). Prints the two job ids. Every shard is resumable: resubmit
# the same command after a failure and finished rows are kept.
set -euo pipefail
shards="" out="" bifurc="" sbatch_opts=""
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --bifurc) bifurc="$2"; shift 2 ;;
    --sbatch) sbatch_opts="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "submit.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
  esac
done
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --shards must be a positive integer (got '$shards')" >&2; exit 2; }
[ -n "$out" ] || { echo "submit.sh: --out DIR is required" >&2; exit 2; }
[ $# -gt 0 ] || { echo "submit.sh: the sweep arguments follow --" >&2; exit 2; }
here="$(cd "$(dirname "$0")/../../.." && pwd)"
bifurc="${bifurc:-$here/build/bin/bifurc}"
[ -x "$bifurc" ] || { echo "submit.sh: $bifurc: not an executable (build first, or pass --bifurc)" >&2; exit 2; }
command -v sbatch >/dev/null || { echo "submit.sh: sbatch not found (is this a Slurm submit host?)" >&2; exit 2; }
mkdir -p "$out/slurm"
out="$(cd "$out" && pwd)"
args=$(printf ' %q' "$@")
cat > "$out/slurm/shard.sh" <<SCRIPT
#!/usr/bin/env bash
#SBATCH --job-name=bifurc-sweep
#SBATCH --output=$out/slurm/shard-%a.log
set -euo pipefail
cd $(printf '%q' "$here")
k=\$((SLURM_ARRAY_TASK_ID + 1))
exec $(printf '%q' "$bifurc") sweep$args --shard "\$k/$shards" --out "$out/shard-\$k" --quiet --no-figures
SCRIPT
merge_dirs=""
for k in $(seq 1 "$shards"); do merge_dirs="$merge_dirs $out/shard-$k"; done
cat > "$out/slurm/merge.sh" <<SCRIPT
#!/usr/bin/env bash
#SBATCH --job-name=bifurc-merge
#SBATCH --output=$out/slurm/merge.log
set -euo pipefail
cd $(printf '%q' "$here")
exec $(printf '%q' "$bifurc") merge$merge_dirs --out "$out/merged"
SCRIPT
chmod +x "$out/slurm/shard.sh" "$out/slurm/merge.sh"
# shellcheck disable=SC2086
array=$(sbatch --parsable $sbatch_opts --array=0-$((shards - 1)) "$out/slurm/shard.sh")
array="${array%%;*}"
# shellcheck disable=SC2086
merge=$(sbatch --parsable $sbatch_opts --dependency=afterok:"$array" "$out/slurm/merge.sh")
merge="${merge%%;*}"
echo "submitted: shards job $array ($shards tasks), merge job $merge (after all shards); results in $out/merged"
