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
            # the memory limit below is derived from these three (README "Sizing")
            - {name: SYNCPLAN_MAX_ANSWER_BYTES, value: "33554432"}
            - {name: SYNCPLAN_MAX_INFLIGHT_BYTES, value: "67108864"}
            - {name: SYNCPLAN_MAX_QUEUE, value: "256"}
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
          # memory limit = 32 Mi (the process and 1024 connections x 16 kB)
          #   + SYNCPLAN_MAX_INFLIGHT_BYTES (64 Mi: bodies held, answers being sent)
          #   + 3 x SYNCPLAN_THREADS x SYNCPLAN_MAX_ANSWER_BYTES (192 Mi: per thread an answer
          #     being built, a copy of it (a batch assembles its plans), one finished beyond the
          #     in-flight budget)
          #   + SYNCPLAN_THREADS x 32 Mi (a 1 MiB body's tree and decoded request)
          #   = 352 Mi, rounded up: 384 Mi. More threads or larger answers: raise it with them.
          resources:
            requests: {cpu: 500m, memory: 64Mi}
            limits: {cpu: "2", memory: 384Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: ["ALL"]}
