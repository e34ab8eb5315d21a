#!/usr/bin/env python3
"""Columns of a beadpack run file's time series as JSON (no h5py needed: reads h5dump).
   bench/h5series.py RUN.h5 strain mu phi fluct_energy localization ... > series.json"""
import json, re, subprocess, sys

def column(path, name):
    out = subprocess.run(["h5dump", "-y", "-w", "0", "-d", f"/observables/{name}/value", path],
                         capture_output=True, text=True, check=True).stdout
    body = out[out.index("DATA {") + 6:out.rindex("}")]
    return [float(x) for x in re.findall(r"[-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|nan|inf)", body)]

if __name__ == "__main__":
    path, names = sys.argv[1], sys.argv[2:]
    json.dump({n: column(path, n) for n in names}, sys.stdout)
