# Three phongd replicas behind nginx (least connections, retries on the next
# replica), from the root of the repository, as docs/containers.md writes it:
# the two images built first (docker build, or podman build --format docker),
# then
#   docker compose -f docker/compose.yaml up -d      (or podman-compose)
# and http://127.0.0.1:8080/v1/render. `docker compose ... up --build` builds
# the image once (phongd-1 builds it; the other replicas run it) with the
# build arguments below; podman-compose 1.0 builds in the OCI format, which
# drops the HEALTHCHECK, so build with podman itself.
name: phongd

# What the three replicas share. Only phongd-1 builds the image; the others
# run what it built, and none is ever pulled from a registry: the image is
# local, and a missing one is an error at once.
x-phongd: &phongd
  image: localhost/phongd:latest
  pull_policy: never
  environment:
    PHONGD_WORKERS: "0"      # one render worker per CPU the container sees
    PHONGD_DRAIN_MS: "10000"
    PHONGD_UNREADY_MS: "0"   # nginx moves on at a refused connection: no wait needed
    PHONGD_MAX_CONNECTIONS_PER_CLIENT: "0"  # every connection is nginx's: it bounds each client
    PHONGD_CACHE_BYTES: "${PHONGD_CACHE_BYTES:-67108864}"  # 0: every request is drawn (measurements)
  # docker stop sends SIGTERM and waits this long before SIGKILL: the drain and a margin.
  stop_grace_period: 15s
  read_only: true
  tmpfs:
    - /var/cache/phongd:mode=1777  # the shader cache; uid= is not an option podman 4.3 takes
    - /tmp
  restart: unless-stopped

services:
  phongd-1:
    <<: *phongd
    build:
      context: ..
      dockerfile: docker/Dockerfile
      args:
        PHONGD_COMMIT: "${PHONGD_COMMIT:-unknown}"
  phongd-2: *phongd
  phongd-3: *phongd
  nginx:
    build:
      context: ..
      dockerfile: docker/nginx/Dockerfile
    image: localhost/phongd-nginx:latest
    pull_policy: never
    ports:
      - "127.0.0.1:${PHONGD_PUBLISHED_PORT:-8080}:8080"
    depends_on:
      - phongd-1
      - phongd-2
      - phongd-3
    read_only: true
    tmpfs:
      - /tmp
    restart: unless-stopped

