#!/usr/bin/env python3
"""Checks deploy/k8s and deploy/container against the real binaries.

Every YAML manifest is parsed; the fields that matter are checked (gRPC probes on the serving
port, a headless Service selecting the pods, resources, the read-only map database); then the
manifests' own commands are run on this machine with their container paths mapped to local
ones: the Indexed Job's shards, the merge Job, the init container's import script, the serving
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
    shards = only(docs, "Job", "foothold-shards-getup")
    merge = only(docs, "Job", "foothold-merge-getup")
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
    for c in (pod["initContainers"] + pod["containers"] + shards["spec"]["template"]["spec"]["containers"] +
              merge["spec"]["template"]["spec"]["containers"]):
        res = c.get("resources", {})
        check("requests" in res and "limits" in res, f"container {c['name']} has requests and limits")
    check(service["spec"].get("clusterIP") == "None", "the Service is headless")
    check(service["spec"]["selector"].items() <= labels.items(), "the Service selects the pods")
    for p in service["spec"]["ports"]:
        check(p["targetPort"] in ports, f"Service port {p['name']} targets a container port")
    for j in (shards, merge):
        claim = j["spec"]["template"]["spec"]["volumes"][0]["persistentVolumeClaim"]["claimName"]
        check(claim == volumes["artifacts"]["persistentVolumeClaim"]["claimName"],
              f"Job {j['metadata']['name']} uses the volume the replicas read")
    spec = shards["spec"]
    script = spec["template"]["spec"]["containers"][0]["args"][0]
    n = re.search(r'--shard "\$SHARD/(\d+)"', script)
    check(spec.get("completionMode") == "Indexed", "the shard Job is an Indexed Job")
    check(n is not None and spec["completions"] == spec["parallelism"] == int(n.group(1)),
          "completions = parallelism = N of --shard I/N")
    env = {e["name"]: e for e in spec["template"]["spec"]["containers"][0]["env"]}
    check(env["SHARD"]["valueFrom"]["fieldRef"]["fieldPath"] ==
          "metadata.annotations['batch.kubernetes.io/job-completion-index']", "SHARD is the completion index")
    out = re.search(r'--out "([^"]*)/shard-\$SHARD\.fhs"', script)
    merge_script = merge["spec"]["template"]["spec"]["containers"][0]["args"][0]
    check(out is not None and f"foothold-build merge {out.group(1)}/shard-*.fhs" in merge_script,
          "the merge Job reads the shards the Indexed Job writes")
    return deployment, shards, merge


def mapped(text, paths):
    for container_path, local in paths.items():
        text = text.replace(container_path, local)
    return text


def check_script_flags(script, bin_dir):
    for line in script.splitlines():
        words = [w for w in shlex.split(line) if w not in ("&", "exec")]
        if words and words[0] in ("footholdd", "foothold", "foothold-build"):
            check_flags(words[0], bin_dir, words)


def run_script(container, script, env, what):
    r = subprocess.run(container["command"] + [script], env=env, capture_output=True, text=True,
                       check=False, timeout=600)
    check(r.returncode == 0, what + ": " + r.stderr.strip()[-400:])


def rehearse(deployment, shards, merge, repo, bin_dir):
    """Runs the manifests' commands here: shards, merge, import (init), serve, probe, plan, scrape."""
    env = dict(os.environ, PATH=bin_dir + os.pathsep + os.environ["PATH"])
    with tempfile.TemporaryDirectory() as tmp:
        artifacts, maps = os.path.join(tmp, "artifacts"), os.path.join(tmp, "maps")
        os.mkdir(artifacts)
        os.mkdir(maps)
        paths = {"/usr/share/foothold": os.path.join(repo, "deploy"), "/artifacts": artifacts, "/maps": maps}
        shard = shards["spec"]["template"]["spec"]["containers"][0]
        check_script_flags(shard["args"][0], bin_dir)
        # The Job's exact script, but a coarser lattice so that the rehearsal stays quick.
        script = re.sub(r"--step \S+", "--step 0.5", mapped(shard["args"][0], paths))
        for index in range(shards["spec"]["completions"]):
            run_script(shard, script, dict(env, SHARD=str(index)), f"shard {index} of the Indexed Job")
        container = merge["spec"]["template"]["spec"]["containers"][0]
        check_script_flags(container["args"][0], bin_dir)
        run_script(container, mapped(container["args"][0], paths), env, "the merge Job")
        check(os.path.exists(os.path.join(artifacts, "getup.fhm")), "the merge Job writes getup.fhm")

        pod = deployment["spec"]["template"]["spec"]
        init = pod["initContainers"][0]
        script = mapped(init["args"][0], paths).replace("127.0.0.1:50051", f"127.0.0.1:{free_port()}")
        check_script_flags(script, bin_dir)
        run_script(init, script, env, "the init container's script imports")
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
    deployment, shards, merge = check_static(docs)
    rehearse(deployment, shards, merge, repo, bin_dir)
    check_dockerfile(repo, bin_dir)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
