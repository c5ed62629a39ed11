# phongd on Kubernetes, rendering on the CPUs (llvmpipe): applied with the
# service, autoscaler and disruption budget by kustomization.yaml beside it
# (kubectl apply -k docker/k8s/cpu), which also sets the image;
# docker/k8s/gpu/ is the same on NVIDIA GPUs.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: phongd
  labels:
    app.kubernetes.io/name: phongd
spec:
  replicas: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: phongd
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxUnavailable: 0
      maxSurge: 1
  template:
    metadata:
      labels:
        app.kubernetes.io/name: phongd
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "8080"
        prometheus.io/path: /metrics
    spec:
      # The stop: SIGTERM; /v1/ready answers 503 for PHONGD_UNREADY_MS (5 s)
      # while the endpoints controller takes the pod out of the Service and
      # phongd still serves what arrives; then the listener closes and what is
      # in flight has PHONGD_DRAIN_MS (10 s); then exit 0. 5 + 10 s, the
      # cancelled renders' second to answer, and a margin: 20 s.
      terminationGracePeriodSeconds: 20
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: phongd
          image: phongd  # kustomization.yaml's images: sets the registry and tag
          imagePullPolicy: IfNotPresent
          args: ["serve"]
          ports:
            - name: http
              containerPort: 8080
          env:
            - name: PHONGD_HOST
              value: "0.0.0.0"
            - name: PHONGD_PORT
              value: "8080"
            # One render worker per CPU of the limit (a container sees the
            # node's CPUs, not its limit).
            - name: PHONGD_WORKERS
              value: "2"
            - name: PHONGD_REFERENCE_THREADS
              value: "2"
            - name: LP_NUM_THREADS
              value: "2"
            - name: PHONGD_UNREADY_MS
              value: "5000"
            - name: PHONGD_DRAIN_MS
              value: "10000"
            # Off: in a cluster phongd sees an ingress controller's pod, or a
            # node's address (a Service's SNAT), not the client's, so a bound
            # per address would bound every client behind it together. Bound
            # each client at the ingress, by its real address (ingress-nginx:
            # nginx.ingress.kubernetes.io/limit-connections). docs/operations.md
            - name: PHONGD_MAX_CONNECTIONS_PER_CLIENT
              value: "0"
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi  # the default limits' largest frame and mesh cache
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - name: cache  # Mesa's shader cache (MESA_SHADER_CACHE_DIR)
              mountPath: /var/cache/phongd
            - name: tmp
              mountPath: /tmp
          # The workers make their GL contexts and warm their programs before
          # the port opens: up to a minute on a slow node.
          startupProbe:
            httpGet:
              path: /v1/health
              port: http
            periodSeconds: 2
            failureThreshold: 30
          readinessProbe:
            httpGet:
              path: /v1/ready
              port: http
            periodSeconds: 2
            timeoutSeconds: 2
            # Three misses in a row (6 s), not one: a pod whose renders keep
            # its CPUs busy may answer one probe late, and a single miss would
            # take it out of the Service and put it back every few seconds.
            # A stopping pod leaves the Service's endpoints at once anyway.
            failureThreshold: 3
          livenessProbe:
            httpGet:
              path: /v1/health
              port: http
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
      volumes:
        - name: cache
          emptyDir:
            sizeLimit: 256Mi
        - name: tmp
          emptyDir:
            sizeLimit: 64Mi
