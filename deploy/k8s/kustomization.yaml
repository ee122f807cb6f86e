# Foothold on any Kubernetes cluster (README.md here says how, step by step).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
labels:
  - pairs:
      app.kubernetes.io/part-of: foothold
resources:
  - artifacts-pvc.yaml
  - merge-job.yaml
  - shard-job.yaml
  - deployment.yaml
  - service.yaml
images:
  - name: foothold
    newName: foothold
    newTag: dev
