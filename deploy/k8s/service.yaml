# Headless: DNS answers with every ready pod's address, so clients balance across replicas
# themselves (foothold --server dns:///footholdd.NAMESPACE.svc.cluster.local:50051, round_robin),
# rather than pinning one long-lived HTTP/2 connection to one pod behind a virtual IP.
apiVersion: v1
kind: Service
metadata:
  name: footholdd
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: footholdd
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
    - name: metrics
      port: 9090
      targetPort: metrics
