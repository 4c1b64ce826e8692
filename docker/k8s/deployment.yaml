# deployment.yaml - identical, stateless syncplan replicas.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: syncplan
  labels: {app.kubernetes.io/name: syncplan}
spec:
  replicas: 3
  revisionHistoryLimit: 5
  selector:
    matchLabels: {app.kubernetes.io/name: syncplan}
  strategy:
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 0, maxSurge: 1}
  template:
    metadata:
      labels: {app.kubernetes.io/name: syncplan}
    spec:
      # covers the preStop pause (5 s) plus the drain (SYNCPLAN_DRAIN_TIMEOUT, 20 s), with room
      terminationGracePeriodSeconds: 35
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile: {type: RuntimeDefault}
      containers:
        - name: syncplan
          image: syncplan:0.1.0
          imagePullPolicy: IfNotPresent
          args: ["serve"]
          env:
            - {name: SYNCPLAN_BIND, value: "0.0.0.0"}
            - {name: SYNCPLAN_PORT, value: "8080"}
            - {name: SYNCPLAN_DRAIN_TIMEOUT, value: "20"}
            - {name: SYNCPLAN_THREADS, value: "2"}
          ports:
            - {name: http, containerPort: 8080, protocol: TCP}
          readinessProbe:
            httpGet: {path: /readyz, port: http}
            periodSeconds: 5
            failureThreshold: 1
          livenessProbe:
            httpGet: {path: /healthz, port: http}
            periodSeconds: 10
            failureThreshold: 3
          lifecycle:
            # keep serving while the endpoint is removed from the Service, then drain
            preStop:
              exec: {command: ["sleep", "5"]}
          resources:
            requests: {cpu: 500m, memory: 64Mi}
            limits: {cpu: "2", memory: 512Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: ["ALL"]}
