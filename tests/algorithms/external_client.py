#!/usr/bin/env python3
"""A client of trajbench's ask/tell protocol (algorithms/EXTERNAL.md): random search.

Usage: external_client.py [BATCH] [MODE]. MODE misbehaves on purpose, for the tests:
random (default), done (one batch, then done), crash, hang, garbage, overask, outside.
Only the standard library: any python3 runs it.
"""
import json
import random
import sys
import time


def send(message):
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


def main():
    batch = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    mode = sys.argv[2] if len(sys.argv) > 2 else "random"
    hello = json.loads(sys.stdin.readline())
    rng = random.Random(hello["seed"])
    lower, upper = hello["lower"], hello["upper"]
    remaining = hello["budget"]
    if mode == "hang":
        time.sleep(3600)
    if mode == "garbage":
        print("this is not JSON")
        sys.stdout.flush()
    while True:
        count = remaining + 1 if mode == "overask" else min(batch, remaining)
        points = [[rng.uniform(lo, hi) for lo, hi in zip(lower, upper)] for _ in range(count)]
        if mode == "outside":
            points[0][0] = upper[0] + 1.0
        send({"type": "ask", "points": points})
        if mode == "crash":
            sys.exit(3)
        reply = json.loads(sys.stdin.readline())
        if reply["type"] != "values":
            return
        remaining = reply["remaining"]
        if mode == "done":
            send({"type": "done"})
            return
        stop = None
        if remaining == 0:
            stop = json.loads(sys.stdin.readline())
            assert stop["type"] == "stop", stop
            return


if __name__ == "__main__":
    main()
