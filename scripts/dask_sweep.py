#!/usr/bin/env python3
"""Runs a flexrotor sweep on a Dask distributed cluster (docs/sweep.md).

Each pending point is one task: a worker runs `flexrotor sweep SWEEP --point K --out -` and
returns its JSON row. The rows are streamed, as they finish, into
`flexrotor sweep SWEEP --out RESULTS --ingest`, so the results file (CSV, JSON lines or
Parquet, from its extension) has the format, the resume behaviour and the row checks of a
local `flexrotor sweep`. A point whose worker process
fails is recorded as a failed row with the reason.

    # an existing cluster (the binary and the sweep reachable at these paths on every worker)
    python scripts/dask_sweep.py cases/sweeps/ply_angle_mu.toml --out results.csv \\
        --scheduler tcp://scheduler-host:8786
    # a local cluster on loopback
    python scripts/dask_sweep.py cases/sweeps/ply_angle_mu.toml --out results.parquet --local-workers 2
"""

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

from dask.distributed import Client, LocalCluster, as_completed


def run_point(binary, sweep, k):
    """One point's JSON row (a worker task); a failed process gives a row with its reason."""
    done = subprocess.run([binary, "sweep", sweep, "--point", str(k), "--out", "-"], capture_output=True, text=True)
    lines = [line for line in done.stdout.splitlines() if line.strip()]
    if done.returncode == 0 and len(lines) == 1:
        return lines[0]
    reason = done.stderr.strip() or f"exit status {done.returncode}, {len(lines)} output lines"
    return json.dumps({"point": k, "error": f"worker process failed: {reason}"})


def pending_points(binary, sweep, out):
    """The points not yet in the results file, as the binary sees them."""
    done = subprocess.run([binary, "sweep", sweep, "--out", out, "--pending"], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(done.stderr.strip() or f"{binary} --pending failed with status {done.returncode}")
    return json.loads(done.stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("sweep", help="the sweep file")
    parser.add_argument("--out", required=True, help="results file, .csv, .jsonl or .parquet (points already in it are skipped)")
    parser.add_argument("--binary", default="flexrotor", help="the flexrotor binary here (default: on PATH)")
    parser.add_argument("--worker-binary", help="the binary's path on the workers (default: --binary)")
    parser.add_argument("--worker-sweep", help="the sweep file's path on the workers (default: the given path, absolute)")
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", help="address of a running scheduler, e.g. tcp://host:8786")
    where.add_argument("--local-workers", type=int, help="start a local cluster on 127.0.0.1 with this many single-threaded worker processes")
    args = parser.parse_args()

    sweep = str(Path(args.sweep).resolve())
    binary = str(Path(args.binary).resolve()) if Path(args.binary).exists() else args.binary
    pending = pending_points(binary, sweep, args.out)
    print(f"{len(pending)} points to run", file=sys.stderr)
    if not pending:
        return

    if args.scheduler:
        cluster, client = None, Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.local_workers, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None)
        client = Client(cluster)
    start = time.monotonic()
    ingest = subprocess.Popen([binary, "sweep", sweep, "--out", args.out, "--ingest"], stdin=subprocess.PIPE, text=True)
    try:
        futures = client.map(run_point, [args.worker_binary or binary] * len(pending), [args.worker_sweep or sweep] * len(pending), pending, pure=False)
        for n, future in enumerate(as_completed(futures), start=1):
            ingest.stdin.write(future.result() + "\n")
            ingest.stdin.flush()
            rate = n / (time.monotonic() - start)
            print(f"\r{n}/{len(pending)} points  {rate:.3f} points/s", end="", file=sys.stderr)
        print(file=sys.stderr)
    finally:
        ingest.stdin.close()
        status = ingest.wait()
        client.close()
        if cluster is not None:
            cluster.close()
    seconds = time.monotonic() - start
    print(f"{len(pending)} points in {seconds:.1f} s ({len(pending) / seconds:.3f} points/s) on {args.scheduler or f'{args.local_workers} local workers'}", file=sys.stderr)
    if status != 0:
        sys.exit(f"ingesting the rows failed with status {status}")


if __name__ == "__main__":
    main()
