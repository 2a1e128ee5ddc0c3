"""Shared helpers of the performance scripts (bench/compare-peer, bench/roofline.py,
bench/scaling.py): building the binaries they drive, running and parsing
`clraster bench` / `render --stats` / `plan` and glref, machine facts, and
in-place updates of the generated blocks of docs/performance.md.

Standard library only (CI and a fresh machine need nothing else)."""
import contextlib
import datetime
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared"))
BENCH_SCENES = os.path.join(SHARED, "bench-scenes")
SCENE_ORDER = ["bunny-phong", "bunny-shadow", "glass", "heavy", "gouraud-flat", "spot-blinn"]
DEFAULT_BUILD = os.path.join(ROOT, "build", "perf")
GLREF_BUILD = os.path.join(ROOT, "build", "glref")


def log(msg):
    print(msg, file=sys.stderr, flush=True)


def run(cmd, timeout=None, env=None, cwd=None, check=True):
    """Runs cmd (a list), returns stdout+stderr as text; raises with the output on failure."""
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=timeout, env=env, cwd=cwd or ROOT)
    if check and p.returncode != 0:
        raise RuntimeError(f"command failed ({p.returncode}): {' '.join(cmd)}\n{p.stdout[-4000:]}")
    return p.stdout


def jobs():
    return str(max(1, min(os.cpu_count() or 1, 2)))


def ensure_clraster(build_dir=DEFAULT_BUILD, targets=("clraster",), no_build=False):
    """Configures (if needed) and builds `targets` in build_dir incrementally, so
    a rerun measures the current sources; on a fresh machine as root, installs
    the Debian packages first (scripts/install-deps.sh). Returns the binary dir."""
    exes = [os.path.join(build_dir, t) for t in targets]
    if no_build:
        missing = [e for e in exes if not os.access(e, os.X_OK)]
        if missing:
            raise RuntimeError(f"--no-build but missing: {' '.join(missing)}")
        return build_dir
    if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
        if os.geteuid() == 0:
            log("perf: scripts/install-deps.sh (Debian packages, as root)")
            run(["bash", os.path.join(ROOT, "scripts", "install-deps.sh")])
        gen = ["-G", "Ninja"] if shutil.which("ninja") else []
        log(f"perf: configuring {build_dir}")
        run(["cmake", "-S", ROOT, "-B", build_dir, *gen, "-DCMAKE_BUILD_TYPE=Release"])
    log(f"perf: building {' '.join(targets)} in {build_dir}")
    run(["cmake", "--build", build_dir, "-j", jobs(), "--target", *targets])
    return build_dir


def ensure_glref(build_dir=GLREF_BUILD):
    """build/glref/glref, built by ../shared/tools/glref/build.sh when missing
    (it apt-gets its Debian packages as root)."""
    exe = os.path.join(build_dir, "glref")
    if not os.access(exe, os.X_OK):
        script = os.path.join(SHARED, "tools", "glref", "build.sh")
        log(f"perf: building glref: {script} {build_dir}")
        run(["bash", script, build_dir])
    return exe


def bench_scene(name):
    return os.path.join(BENCH_SCENES, name + ".json")


def _calibration_work(n):
    x = 1.0
    for _ in range(n):
        x = x * 1.0000001 + 1e-9
    return x


def calibration_ratio(n=3_000_000):
    """The host's calibration ratio (pocl-notes): wall time of a fixed scalar loop in two
    processes at once over one process alone; about 1.0 with two free cores, about 2.0
    when other load leaves one (the same measure as bench/limits.cpp's, in processes)."""
    import concurrent.futures
    import time
    with concurrent.futures.ProcessPoolExecutor(max_workers=2) as ex:
        list(ex.map(_calibration_work, [1000, 1000]))  # start both workers first
        t0 = time.monotonic()
        ex.submit(_calibration_work, n).result()
        one = time.monotonic() - t0
        t0 = time.monotonic()
        list(ex.map(_calibration_work, [n, n]))
        two = time.monotonic() - t0
    return two / one


def median(v):
    return statistics.median(v) if v else float("nan")


# ---- clraster output parsing --------------------------------------------------

BENCH_FRAMES = re.compile(r"^frames: (\d+) \(warm-up (\d+)\).*?: median ([\d.]+) ms/frame wall "
                          r"\(min ([\d.]+), max ([\d.]+)\), device ([\d.]+) ms", re.M)
BENCH_STAGE = re.compile(r"^  (.+?)\s+median\s+([\d.]+) ms\s+\(min ([\d.]+), max ([\d.]+)\)", re.M)
# The kernels of a scoped stage (a shadow map), printed beneath it as "      raster  N ms median (...)".
BENCH_PART = re.compile(r"^      (\S+)\s+([\d.]+) ms median\s+\(min ([\d.]+), max ([\d.]+)\)")
BENCH_SCENE = re.compile(r"^scene: (\S+)\s+(\d+)x(\d+)\s+(\d+) samples\s+(\d+) triangles", re.M)


def parse_bench(text):
    m = BENCH_FRAMES.search(text)
    if not m:
        raise RuntimeError("no 'frames:' line in clraster bench output:\n" + text[-3000:])
    out = {"frames": int(m.group(1)), "warmup": int(m.group(2)), "wall_ms": float(m.group(3)),
           "min_ms": float(m.group(4)), "max_ms": float(m.group(5)), "device_ms": float(m.group(6)),
           "stages": {}}
    for s in BENCH_STAGE.finditer(text):
        out["stages"][s.group(1).strip()] = float(s.group(2))
    out["parts"] = {}  # scoped stage -> {kernel stage: median ms}
    current = None
    for line in text.splitlines():
        stage, part = BENCH_STAGE.match(line), BENCH_PART.match(line)
        if stage:
            current = stage.group(1).strip()
        elif part and current:
            out["parts"].setdefault(current, {})[part.group(1)] = float(part.group(2))
    sc = BENCH_SCENE.search(text)
    if sc:
        out.update(width=int(sc.group(2)), height=int(sc.group(3)), samples=int(sc.group(4)),
                   triangles=int(sc.group(5)))
    return out


def clraster_bench(exe, scene, frames, warmup, extra=(), sets=(), timeout=1800):
    cmd = [exe, "bench", scene, "--frames", str(frames), "--warmup", str(warmup), *extra]
    for s in sets:
        cmd += ["--set", s]
    return parse_bench(run(cmd, timeout=timeout))


STATS_FRAME = re.compile(r"^frame: ([\d.]+) ms device, ([\d.]+) ms wall", re.M)
STATS_STAGE = re.compile(r"^  (.+?): ([\d.]+) ms \((\d+) launch", re.M)
STATS_TRIS = re.compile(r"^triangles: (\d+) in, (\d+) culled, (\d+) outside, (\d+) clipped, (\d+) rasterised", re.M)
STATS_FRAGS = re.compile(r"^bin entries: (\d+), fragments tested: (\d+)", re.M)
STATS_OIT = re.compile(r"^transparency: (\d+) fragments stored(?: \([^)]*\))?, (\d+) dropped.*pool (\d+) MiB", re.M)


def clraster_stats(exe, scene, sets=(), timeout=1800):
    """`clraster render --stats` of one frame: counters and per-stage device ms."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [exe, "render", scene, "-o", os.path.join(tmp, "out.png"), "--stats"]
        for s in sets:
            cmd += ["--set", s]
        text = run(cmd, timeout=timeout)
    out = {"stages": {}, "launches": {}}
    for s in STATS_STAGE.finditer(text):
        out["stages"][s.group(1)] = float(s.group(2))
        out["launches"][s.group(1)] = int(s.group(3))
    m = STATS_TRIS.search(text)
    if m:
        out.update(triangles_in=int(m.group(1)), culled=int(m.group(2)), outside=int(m.group(3)),
                   clipped=int(m.group(4)), rasterised=int(m.group(5)))
    m = STATS_FRAGS.search(text)
    if m:
        out.update(bin_entries=int(m.group(1)), fragments=int(m.group(2)))
    m = STATS_OIT.search(text)
    if m:
        out.update(oit_stored=int(m.group(1)), oit_dropped=int(m.group(2)), oit_pool_mib=int(m.group(3)))
    return out


PLAN_BUFFER = re.compile(r"^  (\S.*?)  (\d+) KiB  \(", re.M)


def clraster_plan_kib(exe, scene, sets=()):
    """Sum of the planned buffers (`clraster plan`), KiB: the device memory the
    plan asks for before any growth (transparency pool, bin overflow)."""
    cmd = [exe, "plan", scene]
    for s in sets:
        cmd += ["--set", s]
    text = run(cmd)
    sec = text.split("buffers:", 1)[-1].split("kernel programs:", 1)[0]
    return sum(int(m.group(2)) for m in PLAN_BUFFER.finditer(sec))


# ---- glref ----------------------------------------------------------------------

GLREF_FRAMES = re.compile(r"^frames (\d+) \(warm-up (\d+)\): median ([\d.]+) ms\s+min ([\d.]+)\s+max ([\d.]+)", re.M)
GLREF_SPLIT = re.compile(r"^split .*?: (.*)$", re.M)


def glref_bench(exe, scene, frames, warmup, timeout=1800):
    with tempfile.TemporaryDirectory() as tmp:
        text = run([exe, scene, "-o", os.path.join(tmp, "out.png"), "--frames", str(frames),
                    "--warmup", str(warmup)], timeout=timeout)
    m = GLREF_FRAMES.search(text)
    if not m:
        raise RuntimeError("no 'frames' line in glref output:\n" + text[-3000:])
    out = {"wall_ms": float(m.group(3)), "min_ms": float(m.group(4)), "max_ms": float(m.group(5)), "split": {}}
    s = GLREF_SPLIT.search(text)
    if s:
        for k, v in re.findall(r"(\w+) ([\d.]+)", s.group(1)):
            out["split"][k] = float(v)
    return out


# ---- machine, doc blocks ----------------------------------------------------------

def machine_info(clraster_exe=None):
    info = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}
    try:
        ls = run(["lscpu"], check=False)
        model = re.search(r"^Model name:\s+(.*)$", ls, re.M)
        cpus = re.search(r"^CPU\(s\):\s+(\d+)", ls, re.M)
        info["cpu"] = model.group(1).strip() if model else "?"
        info["cpus"] = int(cpus.group(1)) if cpus else os.cpu_count()
    except Exception:
        info["cpu"], info["cpus"] = "?", os.cpu_count()
    try:
        with open("/proc/meminfo") as f:
            kb = int(re.search(r"MemTotal:\s+(\d+)", f.read()).group(1))
        info["mem_gib"] = round(kb / 1024 / 1024, 1)
    except Exception:
        info["mem_gib"] = None
    if clraster_exe:
        try:
            info["device"] = run([clraster_exe, "devices"]).strip().splitlines()[0]
        except Exception:
            info["device"] = "?"
    try:
        info["commit"] = run(["git", "rev-parse", "--short", "HEAD"], check=False).strip()
        dirty = run(["git", "status", "--porcelain", "--untracked-files=no"], check=False).strip()
        if dirty:
            info["commit"] += "+dirty"
    except Exception:
        info["commit"] = "?"
    return info


def machine_line(info):
    return (f"{info['date']}, commit {info.get('commit', '?')}; {info['cpu']}, {info['cpus']} CPUs, "
            f"{info.get('mem_gib')} GiB; `{info.get('device', '?')}`")


@contextlib.contextmanager
def atomic_open(path, mode="w", **kwargs):
    """A file object for writing `path` whole, as clraster writes every file
    (host/image/atomic_file.cpp): a temporary file beside it, flushed and
    fsync'ed, then renamed over it. On any failure (a full disk, an exception
    in the caller) the temporary is removed, `path` stays byte for byte as it
    was, and the script exits with one line naming `path` and the OS reason."""
    directory = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".tmp-", dir=directory)
    except OSError as e:
        sys.exit(f"{os.path.basename(sys.argv[0])}: cannot write {path}: {e.strerror}")
    try:
        with os.fdopen(fd, mode, **kwargs) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        if os.path.exists(path):
            os.chmod(tmp, os.stat(path).st_mode & 0o7777)
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException as e:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        if isinstance(e, OSError):
            sys.exit(f"{os.path.basename(sys.argv[0])}: cannot write {path}: {e.strerror}")
        raise


def save_figure(fig, path, **kwargs):
    """fig.savefig through atomic_open (the format from the extension)."""
    with atomic_open(path, "wb") as f:
        fig.savefig(f, format=os.path.splitext(path)[1][1:] or "png", **kwargs)


def fill_doc(doc, blocks, tag="perf"):
    """Replaces each `<!-- BEGIN perf:NAME -->` ... `<!-- END perf:NAME -->` block of doc
    with blocks[NAME] (a list of lines); blocks not in the doc are left out."""
    if not doc or not os.path.exists(doc):
        return False
    with open(doc) as f:
        text = f.read()

    def repl(m):
        name = m.group(1)
        if name not in blocks:
            return m.group(0)
        return f"<!-- BEGIN {tag}:{name} -->\n" + "\n".join(blocks[name]) + f"\n<!-- END {tag}:{name} -->"

    new = re.sub(r"<!-- BEGIN " + tag + r":([\w:-]+) -->.*?<!-- END " + tag + r":\1 -->", repl, text, flags=re.S)
    if new != text:
        with atomic_open(doc) as f:
            f.write(new)
        log(f"perf: updated {', '.join(sorted(k for k in blocks if f'BEGIN {tag}:{k} ' in text))} in {doc}")
    return True
