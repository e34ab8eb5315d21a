#!/usr/bin/env python3
"""The bad-input corpus runner (docs/exit-codes.md).

Reads tests/badinput/cases.txt (one case a line, see its header), builds the fixtures once,
runs every case in its own scratch folder, in parallel, and checks for each:
  - the exit code is the expected one (no signal, no timeout = no hang);
  - a failing case prints exactly one line on stderr (or, with a '+' code, ends with an error
    line), never "internal error" where bad input is expected;
  - no partial output: a failing case leaves no new file in its folder, no temporary file,
    lock or probe anywhere, and files made by the case's setup are unchanged;
  - the shared fixtures are unchanged (size, inode, mtime after each case; sha256 at the end).
Prints one line per failure and a summary 'N passed, M failed'; --counts FILE writes the
per-class counts as JSON. Exit 0 when every case passes (or always with --no-fail).
"""
import argparse
import concurrent.futures as cf
import hashlib
import itertools
import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time

LEFTOVER = re.compile(r"(\.tmp|\.lock$|\.beadpack-probe|\.part\.mp4$)")


def expand(line):
    """@{a;b;c}@ groups -> the cartesian product of the alternatives."""
    parts = re.split(r"@\{(.*?)\}@", line)
    fixed, groups = parts[0::2], [g.split(";") for g in parts[1::2]]
    for combo in itertools.product(*groups):
        out = fixed[0]
        for value, tail in zip(combo, fixed[1:]):
            out += value + tail
        yield out


def load_cases(path):
    cases, section = [], "?"
    for lineno, raw in enumerate(open(path, encoding="utf-8"), 1):
        line = raw.rstrip("\n")
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if line.startswith("[") and line.rstrip().endswith("]"):
            section = line.strip()[1:-1]
            continue
        fields = [f.strip() for f in line.split(" | ")]
        if len(fields) != 3:
            sys.exit(f"{path}:{lineno}: expected 'CODE | SETUP | COMMAND'")
        for k, text in enumerate(expand(line)):
            code, setup, command = [f.strip() for f in text.split(" | ")]
            cases.append({"id": f"{lineno}.{k}", "section": section, "code": code, "setup": setup,
                          "command": command, "line": lineno})
    return cases


def snapshot_tree(root):
    """path -> (size, mtime_ns, ino, sha256) of every file under root."""
    out = {}
    for dirpath, dirnames, filenames in os.walk(root):
        for name in filenames + [d for d in dirnames if os.path.islink(os.path.join(dirpath, d))]:
            p = os.path.join(dirpath, name)
            try:
                st = os.lstat(p)
            except FileNotFoundError:
                continue
            digest = ""
            if os.path.isfile(p) and not os.path.islink(p) and st.st_size < (64 << 20):
                try:
                    digest = hashlib.sha256(open(p, "rb").read()).hexdigest()
                except OSError:
                    digest = "?"
            out[os.path.relpath(p, root)] = (st.st_size, st.st_mtime_ns, st.st_ino, digest)
    return out


def quick_stat(paths):
    out = {}
    for p in paths:
        try:
            st = os.lstat(p)
            out[p] = (st.st_size, st.st_mtime_ns, st.st_ino, st.st_mode)
        except FileNotFoundError:
            out[p] = None
    return out


def unmount_under(d):
    """Unmounts what a case's setup mounted (tiny tmpfs for full / read-only disks)."""
    try:
        mounts = [l.split()[1] for l in open("/proc/mounts")]
    except OSError:
        return
    for m in sorted((m for m in mounts if m.startswith(d + "/")), reverse=True):
        subprocess.run(["umount", "-l", m], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def can_mount(work):
    """True when this process may mount a tmpfs (root with CAP_SYS_ADMIN)."""
    m = os.path.join(work, "mount-probe")
    os.makedirs(m, exist_ok=True)
    ok = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=16k", "tmpfs", m], stdout=subprocess.DEVNULL,
                        stderr=subprocess.DEVNULL).returncode == 0
    if ok:
        subprocess.run(["umount", m])
    os.rmdir(m)
    return ok


def run_case(case, args, subst, fixture_paths, fixture_stat):
    d = os.path.join(args.work, "cases", case["id"])
    if "mount " in case["setup"] and not args.mount_ok:
        return dict(case, verdict="skipped", why="cannot mount a tmpfs here (needs root)", rc=None, wall=0, err="",
                    argv=case["command"])
    unmount_under(d)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    env = dict(os.environ, BEADPACK_BADINPUT="1")
    holder = None
    if case["setup"] and case["setup"] != "-":
        setup = case["setup"]
        for k, v in subst.items():
            setup = setup.replace(k, v)
        holder = subprocess.Popen(["bash", "-c", setup], cwd=d, env=env, stdin=subprocess.DEVNULL,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        try:
            holder.wait(timeout=30)
        except subprocess.TimeoutExpired:
            pass  # a background holder (e.g. a lock): killed after the case
    before = snapshot_tree(d)
    fixture_stat = quick_stat(fixture_paths)  # this case's own effect on the fixtures
    cmd, want = case["command"], ""
    if " ~~ " in cmd:
        cmd, want = cmd.split(" ~~ ", 1)
    for k, v in subst.items():
        cmd = cmd.replace(k, v)
    argv = shlex.split(cmd)
    if argv and argv[0] == "@GUI@":
        return dict(case, verdict="skipped", why="no GUI in this build", rc=None, wall=0, err="", argv=cmd)
    t0 = time.monotonic()
    verdict, why = "pass", ""
    try:
        p = subprocess.run(argv, cwd=d, env=env, stdin=subprocess.DEVNULL, capture_output=True,
                           timeout=args.timeout)
        rc, err = p.returncode, p.stderr.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        rc, err = None, (e.stderr or b"").decode("utf-8", "replace")
    except FileNotFoundError as e:
        rc, err = 127, str(e)
    wall = time.monotonic() - t0
    if holder is not None and holder.poll() is None:
        try:
            os.killpg(holder.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        holder.wait()
    code = case["code"]
    multi = code.endswith("+")
    expected = {int(c) for c in code.rstrip("+").split("/")}
    lines = [l for l in err.split("\n") if l.strip()]
    if rc is None:
        verdict, why = "hang", f"killed after {args.timeout:.0f} s"
    elif rc < 0 or (rc >= 128 and rc not in expected):
        verdict, why = "signal", f"signal {-rc if rc < 0 else rc - 128}"
    elif rc not in expected:
        verdict, why = "wrong_exit", f"exit {rc}, expected {code}"
    elif rc != 0 and not multi and len(lines) != 1:
        verdict, why = "message", f"{len(lines)} stderr lines"
    elif rc != 0 and multi and (not lines or "error" not in lines[-1]):
        verdict, why = "message", "last stderr line is not an error"
    elif rc == 2 and "internal error" in err:
        verdict, why = "message", "bad input reported as an internal error"
    elif want and not re.search(want, err):
        verdict, why = "message", f"stderr does not match '{want}'"
    # Outputs and damage are looked at whatever the verdict (counted apart: a wrong exit code
    # that also replaced a file counts in both classes).
    after = snapshot_tree(d)
    left = [p for p in after if p not in before and ((rc or 0) != 0 or LEFTOVER.search(os.path.basename(p)))]
    changed = [p for p in before if p in after and after[p][3] != before[p][3] and before[p][3]]
    gone = [p for p in before if p not in after]
    now = quick_stat(fixture_paths)
    bad_fix = [p for p in fixture_paths if now[p] != fixture_stat[p]]
    damage = changed + gone + [os.path.basename(p) for p in bad_fix]
    if verdict == "pass" and left:
        verdict, why = "partial_output", "left " + ", ".join(sorted(left)[:3])
    elif verdict == "pass" and damage:
        verdict, why = "damaged", "changed " + ", ".join(sorted(damage)[:3])
    unmount_under(d)
    if verdict == "pass":
        shutil.rmtree(d, ignore_errors=True)
    return dict(case, verdict=verdict, why=why, rc=rc, wall=wall, err=lines[-1] if lines else "", argv=cmd,
                left=bool(left), damage=bool(damage))


def slowest(results, k=5):
    return sorted((r for r in results if r.get("wall")), key=lambda r: -r["wall"])[:k]


def make_fixtures(args):
    fix = os.path.join(args.work, "fix")
    shutil.rmtree(fix, ignore_errors=True)
    os.makedirs(fix)
    subprocess.run(["bash", os.path.join(os.path.dirname(os.path.abspath(__file__)), "make_fixtures.sh"),
                    args.beadpack, args.helper or "", fix], check=True)
    return fix


def start_xvfb():
    if not shutil.which("Xvfb"):
        return None, None
    for n in range(90 + os.getpid() % 50, 200):
        if os.path.exists(f"/tmp/.X11-unix/X{n}") or os.path.exists(f"/tmp/.X{n}-lock"):
            continue
        proc = subprocess.Popen(["Xvfb", f":{n}", "-screen", "0", "1920x1080x24", "-nolisten", "tcp"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            if os.path.exists(f"/tmp/.X11-unix/X{n}"):
                return proc, f":{n}"
            time.sleep(0.05)
        proc.kill()
    return None, None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--beadpack", required=True)
    ap.add_argument("--gui", default="")
    ap.add_argument("--helper", default="", help="badinput_fixtures (damaged run files)")
    ap.add_argument("--cases", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=float, default=20)
    ap.add_argument("--counts", default="", help="write per-class counts as JSON here")
    ap.add_argument("--no-fail", action="store_true", help="exit 0 whatever the result (to count)")
    ap.add_argument("--filter", default="", help="only cases whose command matches this regex")
    ap.add_argument("--exclude", default="", help="leave out cases whose command matches this regex")
    args = ap.parse_args()
    args.work = os.path.abspath(args.work)
    args.beadpack = os.path.abspath(args.beadpack)
    args.gui = os.path.abspath(args.gui) if args.gui else ""
    args.helper = os.path.abspath(args.helper) if args.helper else ""
    os.makedirs(args.work, exist_ok=True)
    t0 = time.monotonic()
    args.mount_ok = can_mount(args.work)
    fix = make_fixtures(args)
    fixture_paths = sorted(os.path.join(fix, p) for p in snapshot_tree(fix))
    fixture_stat = quick_stat(fixture_paths)
    fixture_hash = snapshot_tree(fix)
    xvfb, display = (None, None)
    subst = {"@BP@": args.beadpack, "@FIX@": fix, "@SRC@": os.path.dirname(os.path.abspath(__file__))}
    if args.gui:
        subst["@GUI@"] = args.gui
        xvfb, display = start_xvfb()
        if display:
            os.environ["DISPLAY"] = display
    cases = load_cases(args.cases)
    if args.filter:
        cases = [c for c in cases if re.search(args.filter, c["command"])]
    if args.exclude:
        cases = [c for c in cases if not re.search(args.exclude, c["command"])]
    results = []
    try:
        with cf.ThreadPoolExecutor(max_workers=args.jobs) as ex:
            futs = [ex.submit(run_case, c, args, subst, fixture_paths, fixture_stat) for c in cases]
            for f in cf.as_completed(futs):
                results.append(f.result())
    finally:
        if xvfb:
            xvfb.kill()
    if snapshot_tree(fix) != fixture_hash:
        results.append({"id": "fixtures", "section": "fixtures", "verdict": "damaged", "why": "fixture hashes changed",
                        "argv": "", "err": "", "line": 0})
    results.sort(key=lambda r: (r["line"], r["id"]))
    counts = {}
    for r in results:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
    failed = [r for r in results if r["verdict"] not in ("pass", "skipped")]
    for r in failed:
        print(f"FAIL [{r['verdict']}] line {r['line']}: {r['argv']} -- {r['why']}; stderr: {r.get('err', '')[:160]}")
    ran = [r for r in results if r["verdict"] != "skipped"]
    for r in slowest(ran):
        print(f"slow: {r['wall']:.1f} s line {r['line']}: {r['argv'][:120]}")
    clean2 = sum(1 for r in ran if r.get("rc") == 2 and r["verdict"] == "pass")
    summary = {"cases": len(ran), "passed": len(ran) - len(failed), "clean_exit_2": clean2,
               "signals": counts.get("signal", 0), "hangs": counts.get("hang", 0),
               "wrong_exit_codes": counts.get("wrong_exit", 0), "bad_messages": counts.get("message", 0),
               "partial_outputs": sum(1 for r in ran if r.get("left")),
               "damaged_files": sum(1 for r in ran if r.get("damage")),
               "skipped": counts.get("skipped", 0), "seconds": round(time.monotonic() - t0, 1)}
    by_section = {}
    for r in ran:
        s = by_section.setdefault(r["section"], [0, 0])
        s[0] += 1
        s[1] += r["verdict"] == "pass"
    summary["sections"] = {k: {"cases": v[0], "passed": v[1]} for k, v in by_section.items()}
    if args.counts:
        json.dump(summary, open(args.counts, "w"), indent=1)
    print("badinput: " + ", ".join(f"{k} {v}" for k, v in summary.items() if k != "sections"))
    print(f"{summary['passed']} passed, {len(failed)} failed" + (f", {summary['skipped']} skipped" if summary["skipped"] else ""))
    return 0 if args.no_fail or not failed else 1


if __name__ == "__main__":
    sys.exit(main())
