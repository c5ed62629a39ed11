# The balancer in front of phongd replicas (docker/compose.yaml): Debian's
# nginx, unprivileged, with docker/nginx/nginx.conf. Built from the root of
# the repository: docker build -f docker/nginx/Dockerfile -t phongd-nginx .
FROM debian:bookworm-slim
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nginx-light curl \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin
COPY docker/nginx/nginx.conf /etc/nginx/nginx.conf
USER www-data
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=3s --retries=3 CMD curl -fsS -o /dev/null http://127.0.0.1:8080/nginx-health || exit 1
STOPSIGNAL SIGQUIT
ENTRYPOINT ["nginx", "-g", "daemon off;"]
