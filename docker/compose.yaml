# Three phongd replicas behind nginx (least connections, retries on the next
# replica), from the root of the repository:
#   docker compose -f docker/compose.yaml up --build     (or podman-compose)
# then http://127.0.0.1:8080/v1/render. docs/containers.md has the rest.
name: phongd

x-phongd: &phongd
  build:
    context: ..
    dockerfile: docker/Dockerfile
  image: localhost/phongd:latest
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
    - /var/cache/phongd:mode=1777  # the shader cache; uid= is not an option podman takes
    - /tmp
  restart: unless-stopped

services:
  phongd-1: *phongd
  phongd-2: *phongd
  phongd-3: *phongd
  nginx:
    build:
      context: ..
      dockerfile: docker/nginx/Dockerfile
    image: localhost/phongd-nginx:latest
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
