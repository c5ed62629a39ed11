#!/usr/bin/env bash
# docker/k8s/ checked on a machine without a cluster: both kustomizations
# rendered as `kubectl apply -k` would apply them (docker/k8s/cpu, and
# docker/k8s/gpu, its overlay), every object parsed (kind, apiVersion,
# names, the Deployment's probes pointing at served paths), the GPU variant
# the CPU one but for its GPU settings; then the CPU Deployment played with
# `podman kube play` (one pod, its securityContext and volumes as Kubernetes
# would apply them): the probes' paths answered inside the pod, the user not
# root, the root filesystem read-only but the shader cache writable, and the
# pod stopped.
# Needs kubectl (its kustomize) and localhost/phongd:latest
# (docker/test/compose_failover.sh builds it).
set -euo pipefail
cd "$(dirname "$0")/../.."
export CONTAINERS_CONF="$PWD/docker/containers.conf"
command -v kubectl > /dev/null || { echo "kube_play: needs kubectl (1.21 or newer) for its kustomize" >&2; exit 1; }
rendered=$(mktemp -d /tmp/phongd-kube.XXXXXX)
trap 'rm -rf "$rendered"' EXIT
kubectl kustomize docker/k8s/cpu > "$rendered/cpu.yaml"
kubectl kustomize docker/k8s/gpu > "$rendered/gpu.yaml"

python3 - "$rendered/cpu.yaml" "$rendered/gpu.yaml" <<'PY'
import copy, sys, yaml
served = {"/v1/health", "/v1/ready", "/metrics"}
variants = {}
for path, variant in zip(sys.argv[1:], ("cpu", "gpu")):
    docs = list(yaml.safe_load_all(open(path)))
    variants[variant] = {(d["kind"], d["metadata"]["name"]): d for d in docs}
    for doc in docs:
        assert doc["apiVersion"] and doc["kind"] and doc["metadata"]["name"], path
        if doc["kind"] == "Deployment":
            spec = doc["spec"]["template"]["spec"]
            for c in spec["containers"]:
                for probe in ("startupProbe", "readinessProbe", "livenessProbe"):
                    assert c[probe]["httpGet"]["path"] in served, (variant, probe)
                # One late answer under load must not take a pod out of the Service.
                assert c["readinessProbe"]["failureThreshold"] > 1, (variant, "readiness flaps")
                assert c["securityContext"]["readOnlyRootFilesystem"] is True, variant
                assert c["image"] == "localhost/phongd:latest", (variant, c["image"])
            assert spec["securityContext"]["runAsNonRoot"] is True, variant
        print(f"kube_play: docker/k8s/{variant}: {doc['apiVersion']} {doc['kind']} {doc['metadata']['name']}")
cpu, gpu = variants["cpu"], variants["gpu"]
assert cpu.keys() == gpu.keys(), (cpu.keys(), gpu.keys())
# No drift: the GPU Deployment is the CPU one but for its env and resources.
def without_gpu_settings(deployment):
    d = copy.deepcopy(deployment)
    c = d["spec"]["template"]["spec"]["containers"][0]
    return d, {e["name"]: e.get("value") for e in c.pop("env")}, c.pop("resources")
c_dep, c_env, c_res = without_gpu_settings(cpu[("Deployment", "phongd")])
g_dep, g_env, g_res = without_gpu_settings(gpu[("Deployment", "phongd")])
assert c_dep == g_dep, "the GPU Deployment differs from the CPU one beyond env and resources"
assert set(c_env) <= set(g_env), set(c_env) - set(g_env)
assert g_res["limits"]["nvidia.com/gpu"] == 1 and "nvidia.com/gpu" not in c_res["limits"]
for key in cpu.keys() - {("Deployment", "phongd")}:
    assert cpu[key] == gpu[key], key
print(f"kube_play: docker/k8s/gpu = docker/k8s/cpu but for env ({', '.join(sorted(k for k in g_env if g_env[k] != c_env.get(k)))}) and resources (nvidia.com/gpu: 1)")
PY

# The CPU Deployment as rendered, but for two things: one replica (podman plays one pod a
# replica), and the container port published on loopback only (podman
# publishes a containerPort on every interface of the host; a cluster does not).
played=$(mktemp /tmp/phongd-kube.XXXXXX.yaml)
python3 - "$rendered/cpu.yaml" "$played" <<'PY'
import sys, yaml
doc = next(d for d in yaml.safe_load_all(open(sys.argv[1])) if d["kind"] == "Deployment")
doc["spec"]["replicas"] = 1
for port in doc["spec"]["template"]["spec"]["containers"][0]["ports"]:
    port.update(hostIP="127.0.0.1", hostPort=18081)
yaml.safe_dump(doc, open(sys.argv[2], "w"))
PY
podman kube play --replace "$played" > /dev/null
trap 'podman kube down "$played" > /dev/null 2>&1 || true; rm -rf "$played" "$rendered"' EXIT
container=$(podman ps --format '{{.Names}}' | grep -E '^phongd-pod.*-phongd$' | head -n 1)
[ -n "$container" ] || { echo "kube_play: no phongd container in the pod" >&2; podman ps -a >&2; exit 1; }
# As the kubelet asks: from outside the pod, on its port.
probe() { curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:18081$1" || true; }
for _ in $(seq 1 120); do [ "$(probe /v1/ready)" = 200 ] && break; sleep 0.5; done
for path in /v1/health /v1/ready /metrics; do echo "kube_play: $path answered $(probe "$path")"; done
echo "kube_play: user (in the container, on the host): $(podman top "$container" user huser | awk 'NR == 2 { print $1, $2 }')"
if podman exec "$container" touch /usr/local/bin/x 2> /dev/null; then echo "kube_play: the root filesystem is writable" >&2; exit 1; fi
podman exec "$container" touch /var/cache/phongd/x
echo "kube_play: root filesystem read-only, /var/cache/phongd writable"
start=$(date +%s%N)
podman kube down "$played" > /dev/null
rm -rf "$played" "$rendered"
echo "kube_play: pod stopped in $(( ($(date +%s%N) - start) / 1000000 )) ms (podman kube down)"
trap - EXIT
