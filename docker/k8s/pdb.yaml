# pdb.yaml - voluntary disruptions leave at least two replicas serving.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: syncplan
spec:
  minAvailable: 2
  selector:
    matchLabels: {app.kubernetes.io/name: syncplan}
