# phongd on NVIDIA GPUs: the same image, one GPU a pod, on nodes with the
# NVIDIA device plugin and container toolkit (docs/containers.md). The
# toolkit mounts the driver's EGL vendor library (libEGL_nvidia) into the
# container, where libglvnd finds it; PHONGD_EGL_DEVICE picks the EGL device
# (GET /v1/info's gl.renderer says which one renders). Apply instead of
# deployment.yaml, with the same service, autoscaler and budget.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: phongd
  labels:
    app.kubernetes.io/name: phongd
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: phongd
  template:
    metadata:
      labels:
        app.kubernetes.io/name: phongd
    spec:
      terminationGracePeriodSeconds: 20
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: phongd
          image: localhost/phongd:latest
          args: ["serve"]
          ports:
            - name: http
              containerPort: 8080
          env:
            - name: NVIDIA_VISIBLE_DEVICES
              value: all
            - name: NVIDIA_DRIVER_CAPABILITIES
              value: graphics,utility  # graphics: the EGL and GL libraries
            - name: PHONGD_BACKEND
              value: egl
            - name: PHONGD_EGL_DEVICE
              value: "0"
            - name: PHONGD_WORKERS
              value: "4"  # contexts on one GPU
            - name: PHONGD_UNREADY_MS
              value: "5000"
            - name: PHONGD_DRAIN_MS
              value: "10000"
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
            limits:
              cpu: "4"
              memory: 4Gi
              nvidia.com/gpu: 1
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: cache
              mountPath: /var/cache/phongd
            - name: tmp
              mountPath: /tmp
          startupProbe:
            httpGet: {path: /v1/health, port: http}
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            httpGet: {path: /v1/ready, port: http}
            periodSeconds: 2
            failureThreshold: 1
          livenessProbe:
            httpGet: {path: /v1/health, port: http}
            periodSeconds: 10
            failureThreshold: 3
      volumes:
        - name: cache
          emptyDir: {}
        - name: tmp
          emptyDir: {}
