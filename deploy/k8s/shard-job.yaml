# Builds the recovery map in 4 shards at once: pod I runs `foothold-build --shard I/4` and
# writes shards/shard-I.fhs on the shared volume. foothold-build writes a file whole or not at
# all, so an evicted pod (SIGTERM) leaves nothing behind and its index is simply run again.
apiVersion: batch/v1
kind: Job
metadata:
  name: foothold-shards-getup
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimitPerIndex: 2
  template:
    metadata:
      labels:
        app.kubernetes.io/name: foothold-build
    spec:
      restartPolicy: Never
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      containers:
        - name: shard
          image: foothold
          env:
            - name: SHARD
              valueFrom:
                fieldRef:
                  fieldPath: metadata.annotations['batch.kubernetes.io/job-completion-index']
          command: ["sh", "-ec"]
          args:
            - |
              mkdir -p /artifacts/shards
              exec foothold-build recovery --urdf /usr/share/foothold/robots/skeleton5.urdf --contacts /usr/share/foothold/robots/skeleton5.contacts.json --surface /usr/share/foothold/surfaces/flat.json --step 0.1 --name getup --shard "$SHARD/4" --out "/artifacts/shards/shard-$SHARD.fhs"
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
