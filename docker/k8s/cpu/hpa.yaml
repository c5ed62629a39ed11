# More replicas when the CPUs are busy, or, where the cluster runs a custom
# metrics adapter (prometheus-adapter) exposing phongd_queue_depth from
# /metrics as a pods metric, when renders wait for a worker. Without the
# adapter, drop the second metric.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: phongd
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: phongd
  minReplicas: 3
  maxReplicas: 12
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
    - type: Pods
      pods:
        metric:
          name: phongd_queue_depth
        target:
          type: AverageValue
          averageValue: "2"
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
