# phongd on NVIDIA GPUs: docker/k8s/cpu as it is, and one GPU a pod
# (deployment-gpu.yaml, merged into its Deployment), on nodes with the NVIDIA
# device plugin and container toolkit (docs/containers.md). Instead of
# docker/k8s/cpu, not beside it:
#   kubectl apply -k docker/k8s/gpu
# The image is docker/k8s/cpu/kustomization.yaml's; to set another here:
#   kustomize edit set image phongd=REGISTRY/phongd:TAG   (in docker/k8s/gpu/)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - ../cpu
patches:
  - path: deployment-gpu.yaml
