# What the GPU variant changes in docker/k8s/cpu/deployment.yaml (a strategic
# merge patch: env entries and resources merge by name, all else stays as
# the CPU variant has it: probes, stop, security, volumes, annotations). The
# toolkit mounts the driver's EGL vendor library (libEGL_nvidia) into the
# container, where libglvnd finds it; PHONGD_EGL_DEVICE picks the EGL device
# (GET /v1/info's gl.renderer says which one renders). The autoscaler's 3 to
# 12 replicas hold here too: one GPU each.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: phongd
spec:
  template:
    spec:
      containers:
        - name: phongd
          env:
            - name: NVIDIA_VISIBLE_DEVICES
              value: all
            - name: NVIDIA_DRIVER_CAPABILITIES
              value: graphics,utility  # graphics: the EGL and GL libraries
            - name: PHONGD_BACKEND
              value: egl
            - name: PHONGD_EGL_DEVICE
              value: "0"
            # Four GL contexts on one GPU; the reference renderer's threads
            # on the four CPUs of the limit.
            - name: PHONGD_WORKERS
              value: "4"
            - name: PHONGD_REFERENCE_THREADS
              value: "4"
            - name: LP_NUM_THREADS
              value: "4"
          resources:
            requests:
              cpu: "4"
              memory: 2Gi
            limits:
              cpu: "4"
              memory: 4Gi
              nvidia.com/gpu: 1
