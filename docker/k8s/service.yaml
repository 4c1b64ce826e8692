# service.yaml - one address for all replicas.
apiVersion: v1
kind: Service
metadata:
  name: syncplan
  labels: {app.kubernetes.io/name: syncplan}
spec:
  type: ClusterIP
  selector: {app.kubernetes.io/name: syncplan}
  ports:
    - {name: http, port: 80, targetPort: http, protocol: TCP}
