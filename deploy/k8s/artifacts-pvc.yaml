# Map artifacts: written once by the build Job, read by every replica's init container.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: foothold-artifacts
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 2Gi
