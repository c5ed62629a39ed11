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
# Behind a proxy that re-signs TLS, npm (the playground's packages, web/) needs
# the proxy's CA: mount a bundle into the build and name it here, e.g.
# podman build -v /etc/ssl/certs/ca-certificates.crt:/run/ca.crt:ro --build-arg NODE_EXTRA_CA_CERTS=/run/ca.crt
ARG NODE_EXTRA_CA_CERTS
# cpp-httplib: the .deps/cpp-httplib/httplib.h of the build context where
# setup.sh has fetched it before, else fetched here, pinned as setup.sh pins it.
RUN scripts/setup.sh --service-only \
 && install -D build/phongd /out/usr/local/bin/phongd \
 && install -D -m 644 build/libphongd_oiio.so /out/usr/local/lib/phongd/libphongd_oiio.so

# The runtime stage: the shared libraries phongd and its OpenImageIO plugin
# load, Mesa's EGL (llvmpipe, or a GPU's vendor library) and OSMesa, and curl
# for the health check. No compiler, no -dev package.
FROM debian:bookworm-slim
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libegl1 libegl-mesa0 libgl1-mesa-dri libosmesa6 libglvnd0 \
      libopenimageio2.4 libspdlog1.10 libdeflate0 libssl3 libprometheus-cpp-core1.0 \
      curl \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin
COPY --from=build /out/ /
# An unprivileged user, and the one folder it writes: Mesa's shader cache
# (llvmpipe compiles each program variant once; the cache keeps them across
# restarts where the folder is a volume). With a read-only root filesystem,
# mount a writable volume here (docker/k8s/deployment.yaml does).
RUN useradd --system --uid 10001 --user-group --home-dir /var/cache/phongd --shell /usr/sbin/nologin phongd \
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
