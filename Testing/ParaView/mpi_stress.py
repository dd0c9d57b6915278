"""Stress of the pvbatch MPI tests: runs them many times on 1 to N ranks, each run with a
timeout, and keeps every run's log.

    python3 mpi_stress.py --mpiexec MPIEXEC --pvbatch PVBATCH --plugin SDFTrace.so \\
        --scene paraview_scene.json --baselines Testing/Baselines --out DIR \\
        [--np 2,3,4] [--runs 100] [--cases split,render,mpi,example] [--timeout 180]
        [--hog N]

Run it under an X server (xvfb-run), as CTest does (labels mpi-stress and, for the short
form, mpi; Testing/ParaView/CMakeLists.txt). A run is one `mpiexec -np N pvbatch` of one
case; the cases take turns:
- split:  test_mpi_split.py (sampling, meshing and OpenVDB export split by ranks, equal
          to a one-rank run's fixtures, which the stress writes first into DIR);
- render: mpi_render.py (an SDF Surface beside a mesh, composited by IceT, equal to the
          one-rank baseline);
- mpi:    test_render.py --mpi (the SDF Scene's frames at two times, inline constants);
- example: Examples/ParaView/render_scene.py as a user runs it, under an X server of its
          own that xvfb-run starts without -noreset (`xvfb-run -a mpiexec ...`); the
          script holds no X connection itself. Passes when it exits 0 with its frame.
On 1 rank pvbatch runs without mpiexec (the mpi case needs 2 ranks and is skipped there).

Each run's log, DIR/runs/<np>-<case>-<n>.log, holds the command, the ranks' output
(mpiexec --tag-output: each line starts with [job,rank]), the exit status, the signal
that ended a rank, the stack traces a crash handler printed (pvbatch --enable-bt) and
those of the ranks' core files (gdb). A run that passes its timeout is not just killed:
first every rank's threads' stacks are taken with `gdb -batch -p`, so a hang's log shows
where each rank waits. Passing logs are deleted unless --keep-logs. DIR/summary.txt sums
up the runs per number of ranks; the exit status is 1 when any run failed.
"""
import argparse
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCRIPTS = {"split": "test_mpi_split.py", "render": "mpi_render.py", "mpi": "test_render.py",
           "example": os.path.join(ROOT, "Examples", "ParaView", "render_scene.py")}


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--mpiexec", required=True)
    p.add_argument("--pvbatch", required=True)
    p.add_argument("--plugin", required=True)
    p.add_argument("--scene", required=True)
    p.add_argument("--baselines", required=True)
    p.add_argument("--out", required=True, help="folder of the logs, fixtures and frames")
    p.add_argument("--vdb-print", help="vdb_print, for the split case's OpenVDB tree")
    p.add_argument("--np", default="2,3,4", help="numbers of ranks, comma separated")
    p.add_argument("--runs", type=int, default=100, help="runs per number of ranks")
    p.add_argument("--cases", default="split,render,mpi,example", help="cases, comma separated")
    p.add_argument("--timeout", type=float, default=180.0, help="seconds per run")
    p.add_argument("--budget", type=float, default=0.0,
                   help="stop starting runs after this many seconds (0: no limit); runs not "
                        "started are reported, and fail the stress")
    p.add_argument("--hog", type=int, default=0, help="busy-looping processes started as load")
    p.add_argument("--xvfb-run", default="xvfb-run", help="xvfb-run, for the example case")
    p.add_argument("--keep-logs", action="store_true", help="keep the logs of passing runs")
    args = p.parse_args()
    # Each rank runs in a folder of its own: paths must not depend on the working folder.
    for name in ("plugin", "scene", "baselines", "out"):
        setattr(args, name, os.path.abspath(getattr(args, name)))
    args.np = [int(n) for n in args.np.split(",") if n]
    args.cases = [c for c in args.cases.split(",") if c]
    for c in args.cases:
        if c not in SCRIPTS:
            p.error("unknown case %r (known: %s)" % (c, ", ".join(SCRIPTS)))
    if not args.np or min(args.np) < 1 or args.runs < 1 or not args.cases:
        p.error("need ranks >= 1, runs >= 1 and at least one case")
    return args


def descendants(pid):
    """The process ids below pid (children, their children, ...), from /proc."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
        except OSError:
            continue
        # The command name is in parentheses and may hold spaces: the fields after it.
        ppid = int(stat[stat.rindex(")") + 2:].split()[1])
        children.setdefault(ppid, []).append(int(entry))
    found, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            found.append(c)
            todo.append(c)
    return found


def command_name(pid):
    try:
        with open("/proc/%d/comm" % pid) as f:
            return f.read().strip()
    except OSError:
        return "?"


def gdb_stacks(target, core=None, timeout=60):
    """Every thread's stack of process target (a pid) or of a core file of executable
    target, as text."""
    cmd = ["gdb", "-batch", "-nx", "-ex", "set pagination off", "-ex", "thread apply all bt"]
    cmd += [target, core] if core else ["-p", str(target)]
    try:
        res = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, errors="replace",
                             timeout=timeout)
        return res.stdout
    except FileNotFoundError:
        return "(gdb not found: no stacks)\n"
    except subprocess.TimeoutExpired:
        return "(gdb took over %d s)\n" % timeout


class Stress:
    def __init__(self, args):
        self.args = args
        self.runs_dir = os.path.join(args.out, "runs")
        self.ref_dir = os.path.join(args.out, "mpi-reference")
        self.frames = os.path.join(args.out, "frames")
        for d in (self.runs_dir, self.frames):
            os.makedirs(d, exist_ok=True)
        # Per number of ranks: {"runs": n, "passed": n, "failed": [(log, why)]}.
        self.results = {}

    def script_args(self, case, ranks, reference=False):
        a = self.args
        cmd = [a.pvbatch, "--force-offscreen-rendering", "--enable-bt",
               os.path.join(HERE, SCRIPTS[case])]
        if case == "example":
            # The README's script as a user runs it: no display held, no checks of its own.
            return cmd + [a.plugin, self.example_frame(ranks), a.scene]
        cmd += ["--plugin", a.plugin, "--scene", a.scene, "--baselines", a.baselines,
                "--out", self.frames]
        if case == "split":
            cmd += ["--reference-dir", self.ref_dir, "--ranks", str(ranks)]
            cmd += ["--write-reference"] if reference else []
            cmd += ["--vdb-print", a.vdb_print] if a.vdb_print else []
        elif case == "render":
            cmd += ["--ranks", str(ranks)]
        elif case == "mpi":
            cmd += ["--mpi"]
        return cmd

    def example_frame(self, ranks):
        return os.path.join(self.frames, "example-np%d.png" % ranks)

    def launch_command(self, ranks, case, cmd, workdir):
        """The command line of one run: each rank in its own folder (its core file, if
        it dumps one, lands there), core dumps allowed."""
        wrapper = ('d="%s/rank${OMPI_COMM_WORLD_RANK:-0}"; mkdir -p "$d" && cd "$d" && '
                   'ulimit -c unlimited 2>/dev/null; exec "$@"' % workdir)
        inner = ["/bin/sh", "-c", wrapper, "rank"] + cmd
        xvfb = []
        if case == "example":
            xvfb = [self.args.xvfb_run, "-a", "-s", "-screen 0 1280x1024x24"]
        if ranks == 1:
            return xvfb + inner
        return xvfb + [self.args.mpiexec, "--allow-run-as-root", "--oversubscribe", "--tag-output",
                "-np", str(ranks)] + inner

    def run_once(self, ranks, case, n, reference=False):
        """One run; returns (passed, why)."""
        a = self.args
        name = "%d-%s-%03d" % (ranks, case, n) if not reference else "1-split-reference"
        log_path = os.path.join(self.runs_dir, name + ".log")
        workdir = os.path.join(self.runs_dir, name + ".d")
        shutil.rmtree(workdir, ignore_errors=True)
        os.makedirs(workdir)
        cmd = self.launch_command(ranks, case, self.script_args(case, ranks, reference),
                                  workdir)
        if case == "example" and os.path.exists(self.example_frame(ranks)):
            os.remove(self.example_frame(ranks))
        start = time.monotonic()
        with open(log_path, "w") as log:
            log.write("run: %s, %d rank(s), case %s\ncommand: %s\n\n"
                      % (name, ranks, case, " ".join(cmd)))
            log.flush()
            proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=log,
                                    stderr=subprocess.STDOUT, start_new_session=True)
            timed_out = False
            try:
                proc.wait(timeout=a.timeout)
            except subprocess.TimeoutExpired:
                timed_out = True
                self.dump_hang(proc, log)
            seconds = time.monotonic() - start
        with open(log_path, errors="replace") as f:
            text = f.read()
        passed, why = self.judge(proc.returncode, timed_out, text, ranks, case)
        with open(log_path, "a") as log:
            log.write("\n--- exit status %s after %.1f s%s\n"
                      % (proc.returncode, seconds, " (timeout)" if timed_out else ""))
            self.dump_cores(workdir, log)
            log.write("--- %s: %s\n" % ("PASS" if passed else "FAIL", why))
        if passed and not a.keep_logs:
            os.remove(log_path)
        if passed or not any(files for _, _, files in os.walk(workdir)):
            shutil.rmtree(workdir, ignore_errors=True)
        print("%s %s %.1f s%s" % (name, "ok" if passed else "FAILED", seconds,
                                  "" if passed else ": %s (log %s)" % (why, log_path)))
        sys.stdout.flush()
        return passed, why

    def dump_hang(self, proc, log):
        """Takes every rank's stacks, then ends the run."""
        pids = [p for p in descendants(proc.pid) if command_name(p).startswith("pvbatch")]
        log.write("\n--- timeout after %.0f s: stacks of %d pvbatch process(es)\n"
                  % (self.args.timeout, len(pids)))
        for pid in pids:
            log.write("\n--- gdb -p %d\n" % pid)
            log.flush()
            log.write(gdb_stacks(pid))
        log.flush()
        self.kill(proc, pids)

    @staticmethod
    def kill(proc, pids):
        for sig in (signal.SIGTERM, signal.SIGKILL):
            for pid in [proc.pid] + pids:
                try:
                    os.kill(pid, sig)
                except ProcessLookupError:
                    pass
            try:
                proc.wait(timeout=10)
                break
            except subprocess.TimeoutExpired:
                continue
        for pid in pids:  # a rank that outlived mpiexec
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

    def dump_cores(self, workdir, log):
        for root, _, files in os.walk(workdir):
            for f in sorted(files):
                if f == "core" or f.startswith("core."):
                    path = os.path.join(root, f)
                    log.write("\n--- core file %s\n" % path)
                    log.write(gdb_stacks(self.args.pvbatch_binary, path, timeout=300))

    def judge(self, code, timed_out, text, ranks, case):
        if timed_out:
            return False, "timeout (hang)"
        m = re.search(r"exited on signal (\d+)", text)
        if m:
            return False, "a rank died of signal %s" % m.group(1)
        if code is not None and code < 0:
            return False, "killed by signal %d" % -code
        if code != 0:
            fail = re.search(r"FAIL: (.*)", text)
            return False, "exit status %d%s" % (code, ": " + fail.group(1)[:200] if fail else "")
        if case == "example":
            frame = self.example_frame(ranks)
            if not (os.path.exists(frame) and os.path.getsize(frame) > 0):
                return False, "exit status 0 without the frame %s" % frame
            return True, "OK"
        # Rank 0 prints OK last; under --tag-output its newline may come as a line of its
        # own tag: "[1,0]<stdout>:OK[1,0]<stdout>:".
        ok = r"^\[\d+,0\]<stdout>:OK(?:\[\d+,0\]<stdout>:)?$" if ranks > 1 else r"^OK$"
        if not re.search(ok, text, re.M):
            return False, "exit status 0 without the script's OK"
        return True, "OK"

    def record(self, ranks, passed, why, name):
        r = self.results.setdefault(ranks, {"runs": 0, "passed": 0, "failed": []})
        r["runs"] += 1
        if passed:
            r["passed"] += 1
        else:
            r["failed"].append((name, why))

    def run(self):
        a = self.args
        start = time.monotonic()
        if "split" in a.cases:
            ok, why = self.run_once(1, "split", 0, reference=True)
            if not ok:
                print("the one-rank reference run failed: %s" % why)
                return False
        not_started = 0
        for n in range(a.runs):
            for ranks in a.np:
                cases = [c for c in a.cases if not (c == "mpi" and ranks == 1)]
                if not cases:
                    continue
                case = cases[(n + ranks) % len(cases)]
                if a.budget and time.monotonic() - start > a.budget:
                    not_started += 1
                    continue
                ok, why = self.run_once(ranks, case, n)
                self.record(ranks, ok, why, "%d-%s-%03d" % (ranks, case, n))
        return self.summarize(time.monotonic() - start, not_started)

    def summarize(self, seconds, not_started):
        lines = ["MPI stress: %.0f s, timeout %.0f s per run" % (seconds, self.args.timeout)]
        ok = not_started == 0
        for ranks in sorted(self.results):
            r = self.results[ranks]
            lines.append("np %d: %d of %d runs passed" % (ranks, r["passed"], r["runs"]))
            for name, why in r["failed"]:
                lines.append("  %s: %s" % (name, why))
            ok = ok and not r["failed"]
        if not_started:
            lines.append("%d run(s) not started: the budget of %.0f s was spent"
                         % (not_started, self.args.budget))
        text = "\n".join(lines) + "\n"
        with open(os.path.join(self.args.out, "summary.txt"), "w") as f:
            f.write(text)
        print(text, end="")
        return ok


def start_hogs(n):
    """n busy-looping processes at the lowest priority, as load beside the runs."""
    hogs = []
    for _ in range(n):
        hogs.append(subprocess.Popen([sys.executable, "-c", "while True: pass"],
                                     preexec_fn=lambda: os.nice(19)))
    return hogs


def main():
    args = parse_args()
    try:  # core files for the stacks of a crashed rank
        hard = resource.getrlimit(resource.RLIMIT_CORE)[1]
        resource.setrlimit(resource.RLIMIT_CORE, (hard, hard))
    except (ValueError, OSError):
        pass
    args.pvbatch_binary = shutil.which(args.pvbatch) or args.pvbatch
    os.makedirs(args.out, exist_ok=True)
    hogs = start_hogs(args.hog)
    try:
        ok = Stress(args).run()
    finally:
        for h in hogs:
            h.kill()
            h.wait()
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
