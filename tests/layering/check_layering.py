#!/usr/bin/env python3
"""The build enforces the layering (docs/design.md, "Layers").

check_layering.py SOURCE_ROOT BUILD_DIR CHECK...
  includes  every library compiles with only its own folder and those it links: a core
            source cannot see server/, storage/, client/ or sim/ (a real compile of an
            include, which must fail), and still sees what it links (which must compile).
  binaries  no binary we ship holds the source root's path in its read-only data.
  core      core/ configures on its own (cmake -S core) with only its dependencies.
"""
import json
import os
import shlex
import subprocess
import sys
import tempfile

ROOT, BUILD = os.path.realpath(sys.argv[1]), os.path.realpath(sys.argv[2])
failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def compile_commands():
    with open(os.path.join(BUILD, "compile_commands.json")) as f:
        return json.load(f)


def command_for(entries, source_prefix):
    for e in entries:
        rel = os.path.relpath(os.path.realpath(e["file"]), ROOT)
        if rel.startswith(source_prefix) and rel.endswith(".cc"):
            return e
    raise SystemExit(f"no compile command for {source_prefix}*.cc in {BUILD}")


def try_include(entry, header):
    """Compiles `#include "header"` with the flags of entry's source: "ok", "not found" (the
    header itself is not on the include path) or the compiler's error."""
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    with tempfile.TemporaryDirectory() as tmp:
        probe = os.path.join(tmp, "probe.cc")
        with open(probe, "w") as f:
            f.write(f'#include "{header}"\n')
        out = []
        skip = False
        for a in args:  # drop the output and the source, keep every flag
            if skip:
                skip = False
                continue
            if a in ("-o", "-MF", "-MT", "-MQ"):
                skip = True
                continue
            if a in ("-c", "-MD", "-MMD") or os.path.realpath(os.path.join(entry["directory"], a)) == os.path.realpath(entry["file"]):
                continue
            out.append(a)
        result = subprocess.run(out + ["-fsyntax-only", probe], cwd=entry["directory"],
                                capture_output=True, text=True)
        if result.returncode == 0:
            return "ok"
        if f"{header}: No such file or directory" in result.stderr:
            return "not found"
        return result.stderr[-1500:]


def check_includes():
    entries = compile_commands()
    cases = [  # (a source of this library, headers it must not see, one it must see)
        ("core/geometry/", ["core/pim/query.h", "server/daemon.h"], "core/geometry/surface.h"),
        ("core/pim/", ["server/daemon.h", "storage/store.h", "sim/replay.h",
                       "client/render/svg.h", "foothold/v1/planner.pb.h"], "core/statics/margin.h"),
        ("core/kstep/", ["server/daemon.h", "core/pim/query.h"], "core/geometry/surface.h"),
        ("storage/", ["server/daemon.h", "core/pim/query.h"], "storage/store.h"),
        ("sim/", ["server/daemon.h", "storage/store.h"], "core/geometry/surface.h"),
        ("client/render/", ["core/geometry/surface.h", "server/daemon.h"], "foothold/v1/planner.pb.h"),
    ]
    for prefix, hidden, visible in cases:
        entry = command_for(entries, prefix)
        seen = try_include(entry, visible)
        if seen != "ok":
            fail(f"{prefix} cannot include {visible}, which it links: {seen}")
        for header in hidden:
            seen = try_include(entry, header)
            if seen != "not found":
                fail(f"{prefix} reaches {header} outside its layer: {seen}")


def check_binaries():
    for name in ("footholdd", "foothold", "foothold-build"):
        path = os.path.join(BUILD, "bin", name)
        with tempfile.NamedTemporaryFile() as data:
            subprocess.run(["objcopy", "-O", "binary", "--only-section=.rodata", path, data.name],
                           check=True)
            if ROOT.encode() in open(data.name, "rb").read():
                fail(f"{name} holds the source path {ROOT} in its read-only data")


def check_core_alone():
    with tempfile.TemporaryDirectory() as tmp:
        result = subprocess.run(["cmake", "-S", os.path.join(ROOT, "core"), "-B", tmp, "-G", "Ninja"],
                                capture_output=True, text=True)
        if result.returncode != 0:
            fail("core/ does not configure on its own:\n" + result.stdout[-2000:] + result.stderr[-2000:])
        else:
            with open(os.path.join(tmp, "CMakeCache.txt")) as f:
                cache = f.read()
            for other in ("gRPC_DIR", "SQLite3_INCLUDE_DIR", "mujoco_DIR", "spdlog_DIR", "Protobuf_"):
                if other in cache:
                    fail(f"core/ alone looked for {other}: not one of its dependencies")


for check in sys.argv[3:]:
    {"includes": check_includes, "binaries": check_binaries, "core": check_core_alone}[check]()
if failures:
    sys.exit(f"{len(failures)} layering failure(s)")
print("layering holds:", " ".join(sys.argv[3:]))
