apiVersion: v1
kind: Service
metadata:
  name: phongd
  labels:
    app.kubernetes.io/name: phongd
spec:
  selector:
    app.kubernetes.io/name: phongd
  ports:
    - name: http
      port: 80
      targetPort: http
