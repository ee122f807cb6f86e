#!/usr/bin/env python3
"""Kill footholdd with SIGKILL at random moments and check what survives.

Each round starts the real footholdd on one database, drives it through the real `foothold`
CLI (map builds that run and publish, deletes, surface registrations, and plan traffic on two
golden maps), and kills it at a random moment. Then, with the daemon down, the SQLite file
must pass PRAGMA integrity_check and foreign_key_check, and no map may be half written: a
ready map has all its blob bytes, any other has none. After a restart every write the CLI saw
acknowledged is there (ready maps, deleted maps, surfaces), every ready map loads and plans
(a blob that fails its checks would be DATA_LOSS), no build is left 'building', and the golden
plans and the golden map export are the same bytes as before the first kill.

tests/crash/CMakeLists.txt runs it from ctest (FOOTHOLD_CRASH_ROUNDS rounds, 5 in CI);
`--rounds 50` is the long run (docs/hardening.md). The seed is printed; `--seed` repeats a
run's choices (the kill moments still land on whatever the daemon is doing then).
"""
import argparse
import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import tempfile
import threading
import time

GOLDEN_KSTEP = ["plan", "--map", "room", "--start", "1,1", "--direction", "1,0.3", "--json"]
GOLDEN_RECOVERY = ["plan", "--map", "getup", "--start", "prone", "--json"]
GOLDEN_EXPORT = ["maps", "export", "room", "--json"]
BATCH = ('{"id": 1, "start": "prone"}\n'
         '{"id": 2, "start": "supine", "torque_limits": {"elbow": 20}}\n')
GOAL = "8.5,1.0,0.5"
AIMED_DS = 0.03


class Failure(Exception):
    pass


class Daemon:
    """footholdd on `db`, listening on a free loopback port."""

    def __init__(self, args, db, log_path):
        self.port_file = db + ".port"
        if os.path.exists(self.port_file):
            os.remove(self.port_file)
        self.log = open(log_path, "ab")
        self.proc = subprocess.Popen(
            [args.footholdd, "--db", db, "--listen", "127.0.0.1:0", "--port-file", self.port_file,
             "--deploy-dir", args.deploy_dir, "--log-level", "warn", "--grace-seconds", "2",
             "--build-threads", "2"],
            stdout=self.log, stderr=self.log)
        self.address = self._wait_for_port()

    def _wait_for_port(self):
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise Failure(f"footholdd exited with {self.proc.returncode} on start")
            if os.path.exists(self.port_file):
                with open(self.port_file) as f:
                    address = f.read().strip()
                if address:
                    return address
            time.sleep(0.02)
        raise Failure("footholdd did not start listening within 60 s")

    def kill(self):
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait()
        self.log.close()

    def stop(self):
        self.proc.send_signal(signal.SIGTERM)
        code = self.proc.wait(timeout=30)
        self.log.close()
        if code != 0:
            raise Failure(f"footholdd exited with {code} on SIGTERM")


class Cli:
    def __init__(self, path, address):
        self.path, self.address = path, address

    def run(self, args, stdin=None, timeout=60):
        try:
            p = subprocess.run([self.path, "--server", self.address, "--timeout", "30"] + args,
                               input=stdin, capture_output=True, text=True, timeout=timeout)
            return p.returncode, p.stdout, p.stderr
        except subprocess.TimeoutExpired:
            return -1, "", "the CLI did not return within %d s" % timeout

    def ok(self, args, stdin=None):
        code, out, err = self.run(args, stdin)
        if code != 0:
            raise Failure(f"foothold {' '.join(args)} failed ({code}): {err.strip()}")
        return out


class Acknowledged:
    """Writes the CLI reported done: they must survive any later kill."""

    def __init__(self):
        self.ready, self.deleted, self.surfaces = set(), set(), {}
        self.names = []  # every map name the rounds asked for, oldest first (deleted in turn)


def golden_queries():
    return [(GOLDEN_KSTEP, None), (GOLDEN_RECOVERY, None), (GOLDEN_EXPORT, None),
            (["plan-batch", "--map", "getup", "-"], BATCH)]


def make_golden(cli, deploy_dir):
    cli.ok(["surfaces", "add", os.path.join(deploy_dir, "surfaces", "thesis-room.json")])
    cli.ok(["maps", "build", "--kind", "kstep", "--surface", "thesis-room", "--ds", "0.25",
            "--goal", GOAL, "--name", "room"])
    cli.ok(["maps", "build", "--kind", "recovery", "--robot", "skeleton5", "--surface", "flat",
            "--step", "0.3", "--name", "getup"])
    golden = {tuple(q): cli.ok(q, stdin) for q, stdin in golden_queries()}
    # How long a K-step build of ds AIMED_DS takes here: publish-aimed rounds kill around its end.
    calib = json.loads(cli.ok(["--json", "maps", "build", "--kind", "kstep", "--surface",
                               "thesis-room", "--ds", str(AIMED_DS), "--goal", GOAL, "--name", "calib"]))
    cli.ok(["maps", "delete", "calib"])
    return golden, calib["build_seconds"]


class Traffic:
    """Builds, deletes, registrations and plans from threads until the daemon goes away."""

    def __init__(self, cli, rng, round_no, golden, acked):
        self.cli, self.rng, self.round, self.golden, self.acked = cli, rng, round_no, golden, acked
        self.stop = threading.Event()
        self.kill_time = None
        self.errors = []      # failures seen before the kill: the daemon must not fail then
        self.counts = {"plans": 0, "builds": 0, "deletes": 0, "surfaces": 0}
        self.serial = 0
        self.lock = threading.Lock()
        self.aimed_start = None
        self.aimed_name = None

    def _before_kill(self, started):
        return self.kill_time is None or started < self.kill_time

    def _check(self, what, started, code, err):
        # kill_time is set before the signal is sent: a failure seen earlier is the daemon's.
        if code != 0 and self.kill_time is None:
            self.errors.append(f"{what} failed before the kill ({code}): {err.strip()[:300]}")
        return code == 0 and self._before_kill(started)

    def plans(self, seed):
        rng = random.Random(seed)  # one per thread, so a seed repeats each thread's choices
        queries = golden_queries()
        while not self.stop.is_set():
            q, stdin = rng.choice(queries)
            started = time.monotonic()
            code, out, err = self.cli.run(q, stdin)
            if self._check(" ".join(q), started, code, err):
                self.counts["plans"] += 1
                if out != self.golden[tuple(q)]:
                    self.errors.append(f"{' '.join(q)} gave other bytes than the golden run")

    def _name(self, prefix):
        with self.lock:
            self.serial += 1
            return f"{prefix}{self.round}x{self.serial}"

    def _build(self, name, ds):
        """A K-step build (a second or less), followed to its end: acknowledged when ready."""
        ds = "%.4f" % ds
        started = time.monotonic()
        code, out, err = self.cli.run(["--json", "maps", "build", "--kind", "kstep", "--surface",
                                       "thesis-room", "--ds", ds, "--goal", GOAL, "--name", name])
        if not self._check("maps build " + name, started, code, err):
            self.acked.names.append(name)  # it may have a record all the same
            return
        record = json.loads(out)
        if record["existing"]:
            return  # these parameters were built before, under another name
        self.acked.names.append(name)
        if record["state"] != "ready":
            self.errors.append(f"maps build {name} ended {record['state']}: {record.get('error')}")
        self.acked.ready.add(name)
        self.counts["builds"] += 1

    def aimed_build(self, ds):
        self.aimed_name = self._name("a")
        self.aimed_start = time.monotonic()
        self._build(self.aimed_name, ds)

    def recovery_build(self, seed):
        """One recovery build (seconds of work, then a 5 MB publish), started and left to run."""
        name = self._name("r")
        self.acked.names.append(name)
        started = time.monotonic()
        code, _, err = self.cli.run(["maps", "build", "--kind", "recovery", "--robot", "skeleton5",
                                     "--surface", "flat", "--step", "0.3", "--seed",
                                     str(seed), "--name", name, "--detach"])
        self._check("maps build " + name, started, code, err)

    def _delete(self):
        if len(self.acked.names) < 4:
            return
        name = self.acked.names.pop(0)
        started = time.monotonic()
        code, _, err = self.cli.run(["maps", "delete", name])
        if code != 0 and "NOT_FOUND" in err:
            return  # its build never got a record (the kill came first)
        if self._check("maps delete " + name, started, code, err):
            self.acked.ready.discard(name)
            self.acked.deleted.add(name)
            self.counts["deletes"] += 1

    def _surface(self, workdir):
        name = self._name("s")
        doc = {"name": name, "loops": [{"profile": [[-10, 0], [10, round(self.rng.uniform(-2, 2), 3)]]}],
               "friction": round(self.rng.uniform(0.2, 1.0), 3), "theta_max_deg": 15}
        path = os.path.join(workdir, name + ".json")
        with open(path, "w") as f:
            json.dump(doc, f)
        started = time.monotonic()
        code, out, err = self.cli.run(["--json", "surfaces", "add", path])
        if self._check("surfaces add " + name, started, code, err):
            self.acked.surfaces[name] = json.loads(out)["content_hash"]
            self.counts["surfaces"] += 1

    def writes(self, workdir):
        while not self.stop.is_set():
            r = self.rng.random()
            if r < 0.5:
                self._build(self._name("k"), self.rng.uniform(0.03, 0.09))
            elif r < 0.8 or len(self.acked.names) > 8:
                self._delete()
            else:
                self._surface(workdir)


def check_file(db):
    """With the daemon down: SQLite's own checks, and no half-written map."""
    con = sqlite3.connect(db)
    try:
        integrity = [r[0] for r in con.execute("PRAGMA integrity_check")]
        if integrity != ["ok"]:
            raise Failure(f"integrity_check: {integrity[:5]}")
        if list(con.execute("PRAGMA foreign_key_check")):
            raise Failure("foreign_key_check found rows")
        rows = con.execute(
            "SELECT m.name, m.state, m.blob_bytes, COUNT(b.seq), COALESCE(SUM(LENGTH(b.data)), 0) "
            "FROM maps m LEFT JOIN map_blobs b ON b.map_id = m.id GROUP BY m.id").fetchall()
        orphans = con.execute("SELECT COUNT(*) FROM map_blobs WHERE map_id NOT IN "
                              "(SELECT id FROM maps)").fetchone()[0]
    finally:
        con.close()
    if orphans:
        raise Failure(f"{orphans} blob chunks belong to no map")
    states = {}
    for name, state, blob_bytes, chunks, stored in rows:
        if state == "ready" and (chunks == 0 or stored != blob_bytes or blob_bytes == 0):
            raise Failure(f"ready map {name} has {stored} of its {blob_bytes} blob bytes")
        if state != "ready" and chunks != 0:
            raise Failure(f"{state} map {name} has {chunks} blob chunks (a half-written map)")
        states[name] = state
    return states


def plan_args(record):
    if record["kind"] == "kstep":
        return ["plan", "--map", record["name"], "--start", "1,1", "--direction", "1,0.3"]
    return ["plan", "--map", record["name"], "--start", "prone"]


def check_restarted(cli, golden, acked):
    maps = {m["name"]: m for m in json.loads(cli.ok(["--json", "maps", "list"]))["maps"]}
    for name, record in maps.items():
        if record["state"] == "building":  # nothing was started since: it was interrupted
            raise Failure(f"map {name} is still 'building' after the restart")
        if record["state"] == "ready":
            cli.ok(plan_args(record))  # loads it: a blob that fails its checks is DATA_LOSS
    for name in acked.ready:
        if maps.get(name, {}).get("state") != "ready":
            raise Failure(f"map {name} was built (the CLI said ready) but is not ready now")
    for name in acked.deleted:
        if name in maps:
            raise Failure(f"map {name} was deleted but is back")
    surfaces = {s["name"]: s["content_hash"] for s in
                json.loads(cli.ok(["--json", "surfaces", "list"]))["surfaces"]}
    for name, digest in acked.surfaces.items():
        if surfaces.get(name) != digest:
            raise Failure(f"surface {name} was registered but is {'changed' if name in surfaces else 'gone'}")
    for q, stdin in golden_queries():
        if cli.ok(q, stdin) != golden[tuple(q)]:
            raise Failure(f"after the restart {' '.join(q)} gives other bytes than the golden run")
    return len(maps)


def kill_moment(rng, args, traffic, started, calib_seconds):
    """Sleeps until the round's kill moment; returns its name and seconds after the start."""
    if traffic.aimed_start is None:
        time.sleep(rng.uniform(args.min_delay, args.max_delay))
        return "random", time.monotonic() - started
    while traffic.aimed_start == 0.0:
        time.sleep(0.001)
    # Around where the aimed build publishes: before it, in it, or just after (the traffic
    # slows it down from its calibrated time, by about 2x here).
    time.sleep(max(0.0, traffic.aimed_start + rng.uniform(0.8, 3.0) * calib_seconds - time.monotonic()))
    return "publish-aimed", time.monotonic() - started


def one_round(args, rng, round_no, db, workdir, golden, calib_seconds, acked):
    daemon = Daemon(args, db, os.path.join(workdir, "footholdd.log"))
    cli = Cli(args.foothold, daemon.address)
    traffic = Traffic(cli, random.Random(rng.random()), round_no, golden, acked)
    threads = [threading.Thread(target=traffic.plans, args=(rng.random(),)),
               threading.Thread(target=traffic.plans, args=(rng.random(),)),
               threading.Thread(target=traffic.writes, args=(workdir,))]
    if rng.random() < 0.5:
        threads.append(threading.Thread(target=traffic.recovery_build, args=(rng.randrange(2, 1 << 30),)))
    if rng.random() < 0.4:
        traffic.aimed_start = 0.0  # set by the build when it starts
        threads.append(threading.Thread(target=traffic.aimed_build,
                                        args=(AIMED_DS + rng.uniform(-0.003, 0.003),)))
    started = time.monotonic()
    for t in threads:
        t.start()
    mode, delay = kill_moment(rng, args, traffic, started, calib_seconds)
    traffic.kill_time = time.monotonic()
    daemon.kill()
    traffic.stop.set()
    for t in threads:
        t.join()
    if traffic.errors:
        raise Failure("; ".join(traffic.errors[:3]))
    states = check_file(db)
    building = sum(state == "building" for state in states.values())
    if traffic.aimed_name is not None:
        mode += ", its map " + ("published" if states.get(traffic.aimed_name) == "ready" else "not yet")
    daemon = Daemon(args, db, os.path.join(workdir, "footholdd.log"))
    try:
        maps = check_restarted(Cli(args.foothold, daemon.address), golden, acked)
    finally:
        daemon.stop()
    c = traffic.counts
    print(f"round {round_no}: killed ({mode}) after {delay:.2f} s with {building} build(s) in flight; "
          f"{c['plans']} plans, {c['builds']} builds, {c['deletes']} deletes, {c['surfaces']} "
          f"surfaces acknowledged; {maps} maps after restart: ok", flush=True)
    return building


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--footholdd", required=True)
    p.add_argument("--foothold", required=True)
    p.add_argument("--deploy-dir", required=True)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--min-delay", type=float, default=0.1, help="earliest kill, s after start")
    p.add_argument("--max-delay", type=float, default=3.0, help="latest kill, s after start")
    p.add_argument("--keep", action="store_true", help="keep the work directory")
    args = p.parse_args()
    seed = args.seed if args.seed is not None else random.SystemRandom().randrange(1 << 31)
    rng = random.Random(seed)
    workdir = tempfile.mkdtemp(prefix="foothold-crash-")
    db = os.path.join(workdir, "foothold.db")
    print(f"kill_rounds: {args.rounds} rounds, seed {seed}, in {workdir}", flush=True)
    started = time.monotonic()
    try:
        daemon = Daemon(args, db, os.path.join(workdir, "footholdd.log"))
        try:
            golden, calib_seconds = make_golden(Cli(args.foothold, daemon.address), args.deploy_dir)
        finally:
            daemon.stop()
        acked, interrupted = Acknowledged(), 0
        for r in range(1, args.rounds + 1):
            interrupted += one_round(args, rng, r, db, workdir, golden, calib_seconds, acked)
    except Failure as e:
        print(f"FAILED (seed {seed}): {e}", file=sys.stderr)
        print(f"daemon log: {os.path.join(workdir, 'footholdd.log')}", file=sys.stderr)
        return 1
    print(f"kill_rounds: {args.rounds} rounds ok in {time.monotonic() - started:.0f} s; "
          f"{interrupted} builds interrupted; {len(acked.ready)} acknowledged maps, "
          f"{len(acked.deleted)} deletes, {len(acked.surfaces)} surfaces survived", flush=True)
    if not args.keep:
        subprocess.run(["rm", "-rf", workdir])
    return 0


if __name__ == "__main__":
    sys.exit(main())
