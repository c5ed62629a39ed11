# A node drain takes one replica at a time.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: phongd
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: phongd
