# The image as docker/test/container_image.sh builds it by default: the
# runtime stage of docker/Dockerfile (RUNTIME, built with --target runtime)
# with the host's phongd and its OpenImageIO plugin where the build stage
# installs them. The context is a folder holding only out/.
ARG RUNTIME=localhost/phongd-runtime:test
FROM ${RUNTIME}
COPY out/ /
ARG PHONGD_COMMIT=unknown
LABEL org.opencontainers.image.revision="$PHONGD_COMMIT"
