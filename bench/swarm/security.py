#!/usr/bin/python3
"""DDS Security overhead (issue 8): ticks/s of one scenario with --secure against without.

Runs formation_opposite with the scripted policy over DDS, plain and --secure alternately,
--repeats times each in one session on this machine (pairs interleaved, so a noisy neighbour
hits both), and reports the median ticks/s of each, their ratio, the median setup time of the
credentials and the discovery time, and whether every secure run wrote the same episodes.csv
and trajectories.csv as the plain runs.

  /usr/bin/python3 bench/swarm/security.py --build build [--episodes 100] [--repeats 3]
      [--out docs/benchmarks_security.md]
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENARIO = os.path.join(REPO, "configs/scenarios/formation_opposite.yaml")


def run(build, out, episodes, secure):
    cmd = [os.path.join(build, "bin/swarm"), "run", SCENARIO, "--out", out, "--policy",
           "scripted", "--episodes", str(episodes), "--progress", "off"]
    if secure:
        cmd.append("--secure")
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=1800,
                          check=False)
    if proc.returncode != 0:
        sys.exit(f"security.py: {' '.join(cmd)} exited {proc.returncode}:\n"
                 f"{proc.stdout.decode()[-2000:]}")
    with open(os.path.join(out, "metrics.json")) as f:
        metrics = json.load(f)
    with open(os.path.join(out, "episodes.csv"), "rb") as f:
        episodes_csv = f.read()
    with open(os.path.join(out, "trajectories.csv"), "rb") as f:
        trajectories = f.read()
    return metrics, episodes_csv + trajectories


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default=os.path.join(REPO, "build"))
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", help="write the Markdown table here (default: stdout only)")
    args = ap.parse_args()
    if args.episodes <= 0 or args.repeats <= 0:
        sys.exit("security.py: --episodes and --repeats must be > 0")
    tmp = tempfile.mkdtemp(prefix="bnl_security_bench_")
    try:
        rows = {False: [], True: []}
        files = {False: set(), True: set()}
        for i in range(args.repeats):
            for secure in (False, True):
                label = "secure" if secure else "plain"
                print(f"[{i + 1}/{args.repeats}] {label} ...", file=sys.stderr, flush=True)
                m, content = run(args.build, os.path.join(tmp, f"{label}_{i}"), args.episodes,
                                 secure)
                rows[secure].append(m)
                files[secure].add(content)

        def med(secure, key, dds=False):
            return statistics.median((r["dds"] if dds else r)[key] for r in rows[secure])

        plain_tps, secure_tps = med(False, "ticks_per_second"), med(True, "ticks_per_second")
        identical = len(files[False]) == 1 and files[False] == files[True]
        lines = [
            "| | plain | --secure |",
            "|---|---|---|",
            f"| ticks/s (median of {args.repeats}) | {plain_tps:.0f} | {secure_tps:.0f} |",
            f"| tick latency p50 [us] | {med(False, 'tick_latency_p50_us', True):.0f} | "
            f"{med(True, 'tick_latency_p50_us', True):.0f} |",
            f"| tick latency p99 [us] | {med(False, 'tick_latency_p99_us', True):.0f} | "
            f"{med(True, 'tick_latency_p99_us', True):.0f} |",
            f"| discovery [s] | {med(False, 'discovery_seconds', True):.2f} | "
            f"{med(True, 'discovery_seconds', True):.2f} |",
            f"| credentials setup [s] | - | {med(True, 'security_setup_seconds', True):.2f} |",
            f"| wall time [s] | {med(False, 'wall_seconds'):.1f} | "
            f"{med(True, 'wall_seconds'):.1f} |",
            "",
            f"secure/plain ticks/s ratio: {secure_tps / plain_tps:.2f}; episodes.csv and "
            f"trajectories.csv byte-identical across all runs: {'yes' if identical else 'NO'}",
            "",
            f"Command: `/usr/bin/python3 bench/swarm/security.py --build build --episodes "
            f"{args.episodes} --repeats {args.repeats}` (formation_opposite, scripted policy, "
            f"{rows[False][0]['processes']} processes).",
        ]
        text = "\n".join(lines) + "\n"
        print(text)
        if args.out:
            with open(args.out, "w") as f:
                f.write("# DDS Security overhead\n\n" + text)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
