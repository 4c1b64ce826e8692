# hpa.yaml - more replicas when CPU is busy: plans are CPU-bound.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: syncplan
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: syncplan}
  minReplicas: 3
  maxReplicas: 20
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 120
