# Joins the shards of foothold-shards-getup into the map artifact getup.fhm, which every
# footholdd replica imports at start. The merge refuses shards of different builds, a missing
# or a repeated index; until all 4 shards are there it fails and the Job retries it.
apiVersion: batch/v1
kind: Job
metadata:
  name: foothold-merge-getup
spec:
  completions: 1
  parallelism: 1
  backoffLimit: 6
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
        - name: merge
          image: foothold
          command: ["sh", "-ec"]
          args:
            - |
              exec foothold-build merge /artifacts/shards/shard-*.fhs --out /artifacts/getup.fhm
          resources:
            requests: {cpu: "2", memory: 1Gi}
            limits: {cpu: "2", memory: 4Gi}
          volumeMounts:
            - name: artifacts
              mountPath: /artifacts
      volumes:
        - name: artifacts
          persistentVolumeClaim:
            claimName: foothold-artifacts
