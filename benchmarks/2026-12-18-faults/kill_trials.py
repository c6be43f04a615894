"""Kill `galsph disk` at random moments and resume it, trial after trial (issue 19).

Each trial starts the run of tests/test_faults.py (4000 particles, 1000 K, 12 Myr, a checkpoint
at every sync point) on 1 or 2 threads and SIGKILLs it at a moment drawn uniformly over an
uninterrupted run's wall time (start-up included), up to `--kills` times in a row or until a
run ends before its kill, each time checking that every
file under its final name reads back whole (snapshots, and checkpoints against their CRC-32).
It then lets the run finish on the other thread count and compares every snapshot and the run
log's totals with the uninterrupted run.  One CSV row per kill.

    python benchmarks/2026-12-18-faults/kill_trials.py --trials 12 --out kill_trials.csv
"""
import argparse
import csv
import random
import sys
import tempfile
import time
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests"))
from test_faults import (assert_nothing_partial, assert_same_run, finish,  # noqa: E402
                         start, tiny_ics)

from galsph.io import write_dataset  # noqa: E402
from galsph.potentials import GalacticPotential  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=12)
    parser.add_argument("--kills", type=int, default=3, help="most kills per trial")
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--out", type=Path, default=Path(__file__).with_name("kill_trials.csv"))
    args = parser.parse_args()
    rng = random.Random(args.seed)
    work = Path(tempfile.mkdtemp(prefix="kill_trials."))
    ics = work / "ics.nc"
    ds = tiny_ics(4000)
    ds.attrs.update(experiment="disk_ics", potential=yaml.safe_dump(
        GalacticPotential().parameters(), sort_keys=True))
    write_dataset(ds, ics)
    t0 = time.perf_counter()
    result = finish(ics, work / "straight", threads=2)
    wall = time.perf_counter() - t0
    assert result.returncode == 0, result.stderr
    print(f"uninterrupted run: {wall:.2f} s", flush=True)
    rows = []
    for trial in range(args.trials):
        out = work / f"trial{trial}"
        threads = 1 + trial % 2
        for kill in range(rng.randint(1, args.kills)):
            delay = rng.uniform(0.0, wall)
            proc = start(ics, out, threads=threads)
            time.sleep(delay)
            ended = proc.poll() is not None
            proc.kill()
            proc.wait()
            writing = sorted(p.name.split(".")[1] for p in out.rglob(".*.tmp"))
            assert_nothing_partial(out)
            rows.append({"trial": trial, "kill": kill, "threads": threads,
                         "killed_after_s": round(delay, 3), "had_ended": ended,
                         "writing_at_kill": " ".join(writing),
                         "snapshots": len(list(out.glob("snapshot_*.nc"))),
                         "checkpoints": len(list((out / "checkpoints").glob("*.h5")))})
            if ended:  # finished before the kill: nothing left to interrupt
                break
        resumed_on = 3 - threads
        result = finish(ics, out, threads=resumed_on)
        assert result.returncode == 0, result.stderr
        assert_same_run(work / "straight", out)
        for row in rows:
            if row["trial"] == trial:
                row.update(resumed_on=resumed_on, identical=True)
        print(f"trial {trial}: {[r['killed_after_s'] for r in rows if r['trial'] == trial]} s,"
              f" resumed on {resumed_on} threads: identical", flush=True)
    with open(args.out, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print(f"{len(rows)} kills in {args.trials} trials, all resumed identical: {args.out}")


if __name__ == "__main__":
    main()
