# footholdd replicas serving one verified map database read-only. Each pod's init container
# imports the artifact into a fresh database on an emptyDir (footholdd verifies its checksum
# and that the map loads before writing it) and stops that daemon cleanly, so the file is
# complete; the serving container opens it with --read-only (SQLite immutable) from a
# read-only mount. Probes use the gRPC health service on the serving port.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: footholdd
spec:
  replicas: 3
  selector:
    matchLabels:
      app.kubernetes.io/name: footholdd
  template:
    metadata:
      labels:
        app.kubernetes.io/name: footholdd
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      initContainers:
        - name: load-maps
          image: foothold
          command: ["sh", "-ec"]
          args:
            - |
              footholdd --db /maps/foothold.db --listen 127.0.0.1:50051 --deploy-dir /usr/share/foothold &
              daemon=$!
              until foothold --server 127.0.0.1:50051 health; do sleep 0.2; done
              for artifact in /artifacts/*.fhm; do
                foothold --server 127.0.0.1:50051 --timeout 600 maps import "$artifact"
              done
              kill -TERM "$daemon"
              wait "$daemon"
          resources:
            requests: {cpu: "1", memory: 512Mi}
            limits: {cpu: "2", memory: 2Gi}
          volumeMounts:
            - name: artifacts
              mountPath: /artifacts
              readOnly: true
            - name: maps
              mountPath: /maps
      containers:
        - name: footholdd
          image: foothold
          command: ["footholdd"]
          args:
            - --read-only
            - --db
            - /maps/foothold.db
            - --listen
            - 0.0.0.0:50051
            - --metrics-listen
            - 0.0.0.0:9090
            - --max-connection-age-seconds
            - "300"
            - --grace-seconds
            - "10"
          ports:
            - name: grpc
              containerPort: 50051
            - name: metrics
              containerPort: 9090
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50051
            initialDelaySeconds: 10
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests: {cpu: "1", memory: 512Mi}
            limits: {cpu: "2", memory: 2Gi}
          volumeMounts:
            - name: maps
              mountPath: /maps
              readOnly: true
      terminationGracePeriodSeconds: 15
      volumes:
        - name: artifacts
          persistentVolumeClaim:
            claimName: foothold-artifacts
            readOnly: true
        - name: maps
          emptyDir: {}
