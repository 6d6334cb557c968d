#!/usr/bin/python3
"""Polls a run's live view as the live page does (GET live.json?from=K every 100 ms, K the
curve rows it has) until the run's observe.json is gone. Usage: poll.py RUN_DIR"""
import json
import os
import sys
import time
import urllib.request

run_dir = sys.argv[1]
observe = os.path.join(run_dir, "observe.json")
url = None
rows = 0
while url is None:
    try:
        with open(observe) as f:
            url = json.load(f)["live_view"]
    except (OSError, ValueError, KeyError):
        time.sleep(0.02)
while os.path.exists(observe):
    try:
        with urllib.request.urlopen(f"{url}live.json?from={rows}", timeout=2) as r:
            rows += len(json.load(r)["curve"])
    except OSError:
        break  # the run has ended between the check and the request
    time.sleep(0.1)
