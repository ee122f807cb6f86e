# Builds the recovery map without a daemon and writes it as an artifact to the shared volume.
# foothold-build writes the file whole or not at all, so a pod killed mid-build (SIGTERM on
# eviction) leaves no partial artifact for the replicas to pick up; the Job retries it.
apiVersion: batch/v1
kind: Job
metadata:
  name: foothold-build-getup
spec:
  completions: 1
  parallelism: 1
  backoffLimit: 3
  template:
    metadata:
      labels:
        app.kubernetes.io/name: foothold-build
    spec:
      restartPolicy: OnFailure
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      containers:
        - name: build
          image: foothold
          command: ["foothold-build"]
          args:
            - recovery
            - --urdf
            - /usr/share/foothold/robots/skeleton5.urdf
            - --contacts
            - /usr/share/foothold/robots/skeleton5.contacts.json
            - --surface
            - /usr/share/foothold/surfaces/flat.json
            - --step
            - "0.2"
            - --name
            - getup
            - --out
            - /artifacts/getup.fhm
          resources:
            requests: {cpu: "2", memory: 1Gi}
            limits: {cpu: "4", memory: 4Gi}
          volumeMounts:
            - name: artifacts
              mountPath: /artifacts
      volumes:
        - name: artifacts
          persistentVolumeClaim:
            claimName: foothold-artifacts
