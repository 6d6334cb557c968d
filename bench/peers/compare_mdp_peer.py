#!/usr/bin/python3
"""CPU time of `bnl-bench mdp` against the PyTorch peer on CartPole-v1 (issue 23).

Runs, in every round, the peer (cleanrl_dqn_cartpole.py), `bnl-bench mdp --algo dqn` and
`bnl-bench mdp --algo bnl-ids`, interleaved (the order rotates from round to round so that no
program always follows the same neighbour), each for the same environment steps on one thread,
and prints per program the median CPU seconds over the rounds and the peer's median divided by
each (how many times less CPU the program uses than the peer).

Two CPU figures per bnl-bench run:
  - train: `per_seed[0].train_cpu_seconds` of its summary.json, the training thread's CPU over
    the training loop with the evaluations excluded; the peer reports the same span
    (time.process_time() around its loop). The ratios use this one.
  - process: user + sys of the whole child process (getrusage), startup and the one final
    evaluation episode included, for a binary that has no train_cpu_seconds (an older build).
With --baseline, an older bnl-bench runs dqn and bnl-ids in the same rounds (old-dqn,
old-bnl-ids), for old against new on process CPU. Copy bnl-bench outside the source tree (e.g. /tmp/x/bin/) so it finds no plot script and
spawns no Python child.

The load average before and after the rounds is printed: the machine may be shared.
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
PEER = os.path.join(HERE, "cleanrl_dqn_cartpole.py")
ALGOS = ("dqn", "bnl-ids")


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--bnl-bench", required=True, help="path of the bnl-bench binary")
    p.add_argument("--baseline", help="an older bnl-bench, run in the same rounds (old-dqn, "
                   "old-bnl-ids; compare on process CPU if it has no train_cpu_seconds)")
    p.add_argument("--steps", type=int, default=10000, help="environment steps per run")
    p.add_argument("--rounds", type=int, default=5, help="interleaved rounds (median over them)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--python", default="/usr/bin/python3", help="interpreter with torch")
    args = p.parse_args(argv)
    if args.steps <= 0 or args.rounds <= 0:
        p.error("--steps and --rounds must be > 0")
    for path in (args.bnl_bench, args.baseline):
        if path is not None and not os.access(path, os.X_OK):
            p.error(f"{path}: not an executable file")
    return args


def run_child(cmd):
    """Runs cmd; returns (stdout, user + sys CPU seconds of the child). Raises on failure."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(cmd, capture_output=True, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {done.returncode}: {done.stderr.strip()}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return done.stdout, cpu


def run_peer(args):
    out, process_cpu = run_child(
        [args.python, PEER, "--steps", str(args.steps), "--seed", str(args.seed)])
    report = json.loads(out.strip().splitlines()[-1])
    return {"train": report["cpu_seconds"], "process": process_cpu}


def run_bnl(args, binary, algo, out_dir):
    cmd = [binary, "mdp", "--env", "CartPole-v1", "--algo", algo, "--seeds", "1",
           "--seed-offset", str(args.seed), "--threads", "1", "--steps", str(args.steps),
           "--eval-interval", str(args.steps), "--eval-episodes", "1", "--progress", "off",
           "--out", out_dir]
    _, process_cpu = run_child(cmd)
    summary_path = os.path.join(out_dir, "summary.json")
    try:
        with open(summary_path) as f:
            seed = json.load(f)["per_seed"][0]
    except (OSError, ValueError, KeyError, IndexError) as e:
        raise RuntimeError(f"{summary_path}: cannot read per_seed[0] ({e})") from e
    return {"train": seed.get("train_cpu_seconds", float("nan")), "process": process_cpu}


def main(argv):
    args = parse_args(argv)
    programs = ["peer"] + list(ALGOS)
    if args.baseline:
        programs += ["old-" + a for a in ALGOS]
    times = {p: {"train": [], "process": []} for p in programs}
    print(f"load average before: {os.getloadavg()}")
    with tempfile.TemporaryDirectory(prefix="mdp_peer_") as tmp:
        for r in range(args.rounds):
            order = programs[r % len(programs):] + programs[:r % len(programs)]
            for p in order:
                if p == "peer":
                    t = run_peer(args)
                elif p.startswith("old-"):
                    t = run_bnl(args, args.baseline, p[4:], os.path.join(tmp, f"{p}-{r}"))
                else:
                    t = run_bnl(args, args.bnl_bench, p, os.path.join(tmp, f"{p}-{r}"))
                for k in t:
                    times[p][k].append(t[k])
                print(f"round {r + 1} {p:8s} train {t['train']:.3f} s  process "
                      f"{t['process']:.3f} s", flush=True)
    print(f"load average after: {os.getloadavg()}")
    peer = {k: statistics.median(times["peer"][k]) for k in ("train", "process")}
    print(f"\n{args.steps} steps, one thread, medians of {args.rounds} interleaved rounds")
    print(f"{'program':11s} {'train CPU s':>12s} {'peer / it':>10s} {'process CPU s':>14s} "
          f"{'peer / it':>10s}")
    for p in programs:
        train = statistics.median(times[p]["train"])
        process = statistics.median(times[p]["process"])
        print(f"{p:11s} {train:12.3f} {peer['train'] / train:10.2f} {process:14.3f} "
              f"{peer['process'] / process:10.2f}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except RuntimeError as e:
        print(f"compare_mdp_peer: {e}", file=sys.stderr)
        sys.exit(1)
