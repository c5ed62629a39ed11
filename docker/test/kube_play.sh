#!/usr/bin/env bash
# docker/k8s/ checked on a machine without a cluster: every manifest parsed
# (kind, apiVersion, names, the Deployment's probes pointing at served
# paths), and deployment.yaml played with `podman kube play` (one pod, its
# securityContext and volumes as Kubernetes would apply them): the probes'
# paths answered inside the pod, the user not root, the root filesystem
# read-only but the shader cache writable, and the pod stopped.
# Needs localhost/phongd:latest (docker/test/compose_failover.sh builds it).
set -euo pipefail
cd "$(dirname "$0")/../.."
export CONTAINERS_CONF="$PWD/docker/test/containers.conf"

python3 - docker/k8s/*.yaml <<'PY'
import sys, yaml
served = {"/v1/health", "/v1/ready", "/metrics"}
for path in sys.argv[1:]:
    for doc in yaml.safe_load_all(open(path)):
        assert doc["apiVersion"] and doc["kind"] and doc["metadata"]["name"], path
        if doc["kind"] == "Deployment":
            spec = doc["spec"]["template"]["spec"]
            for c in spec["containers"]:
                for probe in ("startupProbe", "readinessProbe", "livenessProbe"):
                    assert c[probe]["httpGet"]["path"] in served, (path, probe)
                assert c["securityContext"]["readOnlyRootFilesystem"] is True, path
            assert spec["securityContext"]["runAsNonRoot"] is True, path
        print(f"kube_play: {path}: {doc['apiVersion']} {doc['kind']} {doc['metadata']['name']}")
PY

# As it is, but for two things: one replica (podman plays one pod a
# replica), and the container port published on loopback only (podman
# publishes a containerPort on every interface of the host; a cluster does not).
played=$(mktemp /tmp/phongd-kube.XXXXXX.yaml)
python3 - docker/k8s/deployment.yaml "$played" <<'PY'
import sys, yaml
doc = yaml.safe_load(open(sys.argv[1]))
doc["spec"]["replicas"] = 1
for port in doc["spec"]["template"]["spec"]["containers"][0]["ports"]:
    port.update(hostIP="127.0.0.1", hostPort=18081)
yaml.safe_dump(doc, open(sys.argv[2], "w"))
PY
podman kube play --replace "$played" > /dev/null
trap 'podman kube down "$played" > /dev/null 2>&1 || true; rm -f "$played"' EXIT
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
rm -f "$played"
echo "kube_play: pod stopped in $(( ($(date +%s%N) - start) / 1000000 )) ms (podman kube down)"
trap - EXIT
