# phongd on Kubernetes, on CPUs: the Deployment, its Service, autoscaler and
# disruption budget (docs/containers.md), with kubectl 1.21 or newer:
#   kubectl apply -k docker/k8s/cpu
# The image is docker/Dockerfile's, pushed to a registry the cluster pulls
# from: set it below, or in docker/k8s/cpu/ with
#   kustomize edit set image phongd=REGISTRY/phongd:TAG
# docker/k8s/gpu/ is this with one NVIDIA GPU a pod: apply one or the other
# (both make a Deployment named phongd).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - deployment.yaml
  - service.yaml
  - hpa.yaml
  - pdb.yaml
images:
  - name: phongd
    newName: localhost/phongd
    newTag: latest
