# phongd as a container image: docker build -f docker/Dockerfile -t phongd .
# (or podman build), from the root of the repository. docs/containers.md says
# how to run it, behind a balancer (docker/compose.yaml) and on Kubernetes
# (docker/k8s/), and on an NVIDIA GPU.

# The build stage: Debian's -dev packages and cpp-httplib as scripts/setup.sh
# installs them, and the phongd binary alone (no tests, benchmarks or fuzzer).
FROM debian:bookworm-slim AS build
WORKDIR /src
# The packages first, in a layer of their own: a change of the sources does
# not download them again.
COPY scripts/setup.sh scripts/debian_mirror.sh scripts/
RUN scripts/setup.sh --service-only --packages-only \
 && rm -rf /var/lib/apt/lists/*
COPY . .
# Behind a proxy that re-signs TLS, npm (the playground's packages, web/)
# needs the proxy's CA: give the build a CA bundle that holds it as the
# secret proxy-ca, e.g. the host's (docs/containers.md):
#   --secret id=proxy-ca,src=/etc/ssl/certs/ca-certificates.crt
# Without it, npm trusts the image's own CAs. A secret is mounted for this
# one step and is in no layer of the image.
# cpp-httplib: the .deps/ of the build context where scripts/setup.sh has
# fetched it before (its header, or its verified tarball), else fetched
# here, pinned and verified as setup.sh does it.
RUN --mount=type=secret,id=proxy-ca \
    if [ -s /run/secrets/proxy-ca ]; then export NODE_EXTRA_CA_CERTS=/run/secrets/proxy-ca; fi \
 && scripts/setup.sh --service-only
# The commit the sources are at (the context has no .git), for phongd
# --version, GET /v1/info, phongd_build_info and the ETag:
#   --build-arg PHONGD_COMMIT=$(git rev-parse --short=12 HEAD)
# Set after the build above, so a new commit relinks phongd and compiles one
# file, rather than building it all again.
ARG PHONGD_COMMIT=unknown
RUN cmake -S . -B build -DPHONGD_COMMIT="$PHONGD_COMMIT" > /dev/null \
 && cmake --build build --target phongd \
 && install -D build/phongd /out/usr/local/bin/phongd \
 && install -D -m 644 build/libphongd_oiio.so /out/usr/local/lib/phongd/libphongd_oiio.so

# The runtime stage: the shared libraries phongd and its OpenImageIO plugin
# load, Mesa's EGL (llvmpipe, or a GPU's vendor library) and OSMesa, and curl
# for the health check. No compiler, no -dev package. Its own stage, so that
# docker/test/container_image.sh can put the host's phongd in the same
# runtime without compiling it again (docs/containers.md, "The image's test").
FROM debian:bookworm-slim AS runtime
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libegl1 libegl-mesa0 libgl1-mesa-dri libosmesa6 libglvnd0 \
      libopenimageio2.4 libspdlog1.10 libdeflate0 libssl3 libprometheus-cpp-core1.0 \
      curl \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin
# An unprivileged user, and the one folder it writes: Mesa's shader cache
# (llvmpipe compiles each program variant once; the cache keeps them across
# restarts where the folder is a volume). With a read-only root filesystem,
# mount a writable volume here (docker/k8s/cpu/deployment.yaml does). User and
# group are both 10001, the ids the Kubernetes manifests name.
RUN groupadd --gid 10001 phongd \
 && useradd --uid 10001 --gid 10001 --no-create-home --home-dir /var/cache/phongd --shell /usr/sbin/nologin phongd \
 && install -d -o phongd -g phongd -m 0750 /var/cache/phongd
ENV MESA_SHADER_CACHE_DIR=/var/cache/phongd/mesa \
    XDG_CACHE_HOME=/var/cache/phongd \
    PHONGD_HOST=0.0.0.0 \
    PHONGD_PORT=8080
USER 10001:10001
WORKDIR /var/cache/phongd
EXPOSE 8080
# Alive, not ready: /v1/health fails only for a wedged renderer (a restart
# helps); /v1/ready is for the balancer (docs/operations.md).
HEALTHCHECK --interval=10s --timeout=3s --start-period=20s --retries=3 \
  CMD curl -fsS -o /dev/null "http://127.0.0.1:${PHONGD_PORT}/v1/health" || exit 1
# Every option of `phongd serve` is also a PHONGD_* variable (docs/operations.md):
# docker run -e PHONGD_WORKERS=2 -e PHONGD_DRAIN_MS=20000 ...
# SIGTERM (docker stop) stops accepting, drains for PHONGD_DRAIN_MS, exits 0.
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/phongd"]
CMD ["serve"]

# The image: the runtime with the binary of the build stage (files COPY makes
# are root's, whatever USER says: the service cannot change its own binary).
FROM runtime
COPY --from=build /out/ /
# Last, so that a new commit changes only these metadata and the binary.
# (Podman 4.3 caches a LABEL by its text, not by the argument's value; the
# binary above holds the commit, so a new one rebuilds this layer too.)
ARG PHONGD_COMMIT=unknown
LABEL org.opencontainers.image.title="phongd" \
      org.opencontainers.image.description="A headless Phong shading service: JSON scene in, PNG out" \
      org.opencontainers.image.revision="$PHONGD_COMMIT" \
      org.opencontainers.image.base.name="docker.io/library/debian:bookworm-slim"
