"""Segments per second per core of the network job, and its scaling from
local[1] to local[2], measured side by side in one run (issue 15).

    .venv/bin/python scripts/bench-spark.py [--lines 8] [--line-m 50]

A generated network of survey lines (SMA texture, 1 mm spacing, seeds
1..lines) rolled along in 10 m segments at the default request, run once
with each master on the same input; prints one JSON object.
"""

import argparse
import json
import os
import platform
import shutil
import sys
import tempfile
import time

import texroll
from pyspark.sql import SparkSession

from texroll.spark import run_network


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--lines", type=int, default=8)
    p.add_argument("--line-m", type=float, default=50.0)
    a = p.parse_args()
    rows = [
        ("B", str(k), 0.0, 1.0, texroll.synth("SMA", k + 1, length_m=a.line_m, spacing_mm=0.5)[::2].tolist())
        for k in range(a.lines)
    ]
    os.environ["PYSPARK_PYTHON"] = sys.executable  # the workers' Python, with texroll
    out = {"machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores", "lines": a.lines, "line_m": a.line_m}
    for master in ("local[1]", "local[2]"):
        spark = (
            SparkSession.builder.master(master)
            .config("spark.ui.enabled", "false")
            .getOrCreate()
        )
        df = spark.createDataFrame(rows, "route string, lane string, chainage_m double, spacing_mm double, heights_mm array<double>")
        folder = tempfile.mkdtemp()
        started = time.perf_counter()
        s = run_network(spark, df, os.path.join(folder, "out.parquet"), rows_per_chunk=len(rows))
        seconds = time.perf_counter() - started
        cores = int(master[6:-1])
        out[master] = {
            "segments": s["segments_written"],
            "errors": s["errors_written"],
            "seconds": seconds,
            "segments_per_s": s["segments_written"] / seconds,
            "segments_per_s_per_core": s["segments_written"] / seconds / cores,
            "tyres_built": s["tyres_built"],
            "tasks": s["tasks"],
        }
        spark.stop()
        shutil.rmtree(folder)
    out["speed_up_2_over_1"] = out["local[2]"]["segments_per_s"] / out["local[1]"]["segments_per_s"]
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
