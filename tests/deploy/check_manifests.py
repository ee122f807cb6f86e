#!/usr/bin/env python3
"""Checks deploy/k8s and deploy/container against the real binaries.

Every YAML manifest is parsed; the fields that matter are checked (gRPC probes on the serving
port, a headless Service selecting the pods, resources, the read-only map database); then the
manifests' own commands are run on this machine with their container paths mapped to local
ones: the build Job's foothold-build, the init container's import script, the serving
container's footholdd, probed with the CLI and scraped for metrics. The Dockerfile's stages,
user and entry point are checked, and its runtime package list is derived from the binaries.

usage: check_manifests.py REPO_ROOT BIN_DIR
"""
import os
import re
import shlex
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

import yaml

FAILURES = []


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print("FAIL: " + what, file=sys.stderr)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def load_manifests(k8s):
    docs = {}
    for name in sorted(os.listdir(k8s)):
        if name.endswith(".yaml"):
            with open(os.path.join(k8s, name)) as f:
                docs[name] = [d for d in yaml.safe_load_all(f) if d is not None]
    return docs


def only(docs, kind, name=None):
    found = [d for ds in docs.values() for d in ds
             if d.get("kind") == kind and (name is None or d["metadata"]["name"] == name)]
    check(len(found) == 1, f"exactly one {kind} {name or ''} (found {len(found)})")
    return found[0] if found else {}


def flags_of(args):
    return {a.split("=")[0] for a in args if a.startswith("--")}


def check_flags(binary, bin_dir, args, help_args=("--help",)):
    """Every --flag in args appears in the binary's own help text."""
    help_text = subprocess.run([os.path.join(bin_dir, binary), *help_args], capture_output=True,
                               text=True, check=False).stdout
    for flag in flags_of(args):
        check(re.search(re.escape(flag) + r"\b", help_text) is not None,
              f"{binary} has no flag {flag} (used in a manifest)")


def check_static(docs):
    kustomization = docs.pop("kustomization.yaml")[0]
    check(sorted(kustomization["resources"]) == sorted(docs), "kustomization lists every manifest")
    deployment = only(docs, "Deployment", "footholdd")
    service = only(docs, "Service", "footholdd")
    job = only(docs, "Job")
    pod = deployment["spec"]["template"]["spec"]
    labels = deployment["spec"]["template"]["metadata"]["labels"]
    check(deployment["spec"]["replicas"] >= 2, "several replicas")
    check(deployment["spec"]["selector"]["matchLabels"].items() <= labels.items(), "selector matches pods")
    serving = pod["containers"][0]
    ports = {p["name"]: p["containerPort"] for p in serving["ports"]}
    args = serving["args"]
    listen = args[args.index("--listen") + 1]
    check(int(listen.rsplit(":", 1)[1]) == ports["grpc"], "footholdd listens on the grpc port")
    for probe in ("readinessProbe", "livenessProbe"):
        check(serving.get(probe, {}).get("grpc", {}).get("port") == ports["grpc"],
              f"{probe} is a native gRPC probe on the grpc port")
    check("--read-only" in args, "replicas serve --read-only")
    mounts = {m["name"]: m for m in serving["volumeMounts"]}
    db = args[args.index("--db") + 1]
    maps_mount = [m for m in mounts.values() if db.startswith(m["mountPath"] + "/")]
    check(len(maps_mount) == 1 and maps_mount[0].get("readOnly") is True, "the map database is mounted read-only")
    init_mounts = {m["name"]: m for m in pod["initContainers"][0]["volumeMounts"]}
    check(maps_mount and maps_mount[0]["name"] in init_mounts and not init_mounts[maps_mount[0]["name"]].get("readOnly"),
          "the init container writes the database volume the server reads")
    volumes = {v["name"]: v for v in pod["volumes"]}
    check(maps_mount and "emptyDir" in volumes.get(maps_mount[0]["name"], {}), "the database lives on an emptyDir")
    for c in pod["initContainers"] + pod["containers"] + job["spec"]["template"]["spec"]["containers"]:
        res = c.get("resources", {})
        check("requests" in res and "limits" in res, f"container {c['name']} has requests and limits")
    check(service["spec"].get("clusterIP") == "None", "the Service is headless")
    check(service["spec"]["selector"].items() <= labels.items(), "the Service selects the pods")
    for p in service["spec"]["ports"]:
        check(p["targetPort"] in ports, f"Service port {p['name']} targets a container port")
    claim = job["spec"]["template"]["spec"]["volumes"][0]["persistentVolumeClaim"]["claimName"]
    check(claim == volumes["artifacts"]["persistentVolumeClaim"]["claimName"],
          "the build Job writes where the replicas read")
    return deployment, job


def mapped(text, paths):
    for container_path, local in paths.items():
        text = text.replace(container_path, local)
    return text


def rehearse(deployment, job, repo, bin_dir):
    """Runs the manifests' commands here: build, import (init), serve, probe, plan, scrape."""
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ["PATH"])
    with tempfile.TemporaryDirectory() as tmp:
        artifacts, maps = os.path.join(tmp, "artifacts"), os.path.join(tmp, "maps")
        os.mkdir(artifacts)
        os.mkdir(maps)
        paths = {"/usr/share/foothold": os.path.join(repo, "deploy"), "/artifacts": artifacts, "/maps": maps}
        build = job["spec"]["template"]["spec"]["containers"][0]
        check_flags("foothold-build", bin_dir, build["args"])
        # The Job's exact command, but a coarser lattice so that the rehearsal stays quick.
        args = [mapped(a, paths) for a in build["args"]]
        args[args.index("--step") + 1] = "0.5"
        r = subprocess.run(build["command"] + args, env=env, capture_output=True, text=True, check=False)
        check(r.returncode == 0, "the build Job's command builds: " + r.stderr.strip())

        pod = deployment["spec"]["template"]["spec"]
        init = pod["initContainers"][0]
        script = mapped(init["args"][0], paths).replace("127.0.0.1:50051", f"127.0.0.1:{free_port()}")
        for line in script.splitlines():
            words = shlex.split(line)
            if words and words[0] in ("footholdd", "foothold"):
                check_flags(words[0], bin_dir, [w for w in words if w not in ("&",)])
        r = subprocess.run(init["command"] + [script], env=env, capture_output=True, text=True,
                           check=False, timeout=300)
        check(r.returncode == 0, "the init container's script imports: " + r.stderr.strip()[-400:])
        check(not os.path.exists(os.path.join(maps, "foothold.db-wal")), "the init script leaves no write-ahead log")

        serving = pod["containers"][0]
        check_flags("footholdd", bin_dir, serving["args"])
        grpc, metrics = free_port(), free_port()
        args = [mapped(a, paths).replace("0.0.0.0:50051", f"127.0.0.1:{grpc}").replace(
            "0.0.0.0:9090", f"127.0.0.1:{metrics}") for a in serving["args"]]
        server = subprocess.Popen(serving["command"] + args, env=env, stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, text=True)
        try:
            server.stdout.readline()  # "listening HOST:PORT"
            cli = ["foothold", "--server", f"127.0.0.1:{grpc}"]
            r = subprocess.run(cli + ["health"], env=env, capture_output=True, text=True, check=False)
            check(r.returncode == 0, "the served replica is healthy")
            r = subprocess.run(cli + ["plan", "--map", "getup", "--start", "prone", "--json"], env=env,
                               capture_output=True, text=True, check=False)
            check(r.returncode == 0 and '"feasible":true' in r.stdout, "the replica plans on the imported map")
            r = subprocess.run(cli + ["maps", "delete", "getup"], env=env, capture_output=True, text=True, check=False)
            check(r.returncode == 1 and "read-only" in r.stderr, "the replica refuses changes")
            try:
                page = urllib.request.urlopen(f"http://127.0.0.1:{metrics}/metrics", timeout=10).read().decode()
            except OSError as e:
                page = str(e)
            check('foothold_plans_total{kind="recovery",outcome="planned"} 1' in page, "the replica's metrics count the plan")
        finally:
            server.terminate()
            server.wait(timeout=30)


def check_dockerfile(repo, bin_dir):
    path = os.path.join(repo, "deploy", "container", "Dockerfile")
    lines = [l.strip() for l in open(path) if l.strip() and not l.strip().startswith("#")]
    stages = [l for l in lines if l.startswith("FROM ")]
    check(len(stages) == 2 and stages[0].startswith("FROM debian:12 ") and stages[1] == "FROM debian:12-slim",
          "two stages: a Debian 12 builder, a slim Debian 12 runtime")
    users = [l.split()[1] for l in lines if l.startswith("USER ")]
    check(users and users[-1] not in ("0", "root"), "the runtime runs as a non-root user")
    check('ENTRYPOINT ["footholdd"]' in lines, "footholdd is the entry point")
    cmd = [l for l in lines if l.startswith("CMD ")]
    check(len(cmd) == 1, "one CMD")
    if cmd:
        check_flags("footholdd", bin_dir, yaml.safe_load(cmd[0][4:]))
    for binary in ("footholdd", "foothold", "foothold-build"):
        check(f"/build/bin/{binary}" in open(path).read(), f"the image carries {binary}")
    r = subprocess.run([os.path.join(repo, "deploy", "container", "runtime-packages.sh"),
                        *(os.path.join(bin_dir, b) for b in ("footholdd", "foothold", "foothold-build"))],
                       capture_output=True, text=True, check=False)
    packages = r.stdout.split()
    check(r.returncode == 0 and {"libsqlite3-0", "libgrpc++1.51", "libssl3"} <= set(packages),
          "runtime-packages.sh finds the runtime libraries: " + " ".join(packages))


def main():
    repo, bin_dir = sys.argv[1], sys.argv[2]
    docs = load_manifests(os.path.join(repo, "deploy", "k8s"))
    deployment, job = check_static(docs)
    rehearse(deployment, job, repo, bin_dir)
    check_dockerfile(repo, bin_dir)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
