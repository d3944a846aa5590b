# A mien experiment as a Kubernetes Indexed Job: one pod per shard, all writing into one
# shared volume. Kubernetes sets JOB_COMPLETION_INDEX (0 .. completions-1) in each pod;
# MIEN_SHARDS must equal `completions`. mien runs the trials whose index i has
# i mod MIEN_SHARDS = JOB_COMPLETION_INDEX.
#
#     kubectl apply -f docs/experiment-job.yaml -l step=shards
#     kubectl wait --for=condition=complete job/mien-experiment --timeout=24h
#     kubectl apply -f docs/experiment-job.yaml -l step=finish
apiVersion: batch/v1
kind: Job
metadata:
  name: mien-experiment
  labels: {step: shards}
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 16          # a failed pod is retried; complete trials are skipped
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: mien
          image: registry.example.org/mien:0.1.0   # an image with the mien binary
          command: ["mien", "experiment", "/data/experiments/mouth-dampening.ron", "--out", "/data/out/run1"]
          env:
            - name: MIEN_SHARDS
              value: "8"                           # = completions
          resources:
            requests: {cpu: "1", memory: 1Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: mien-data                   # ReadWriteMany (NFS, CephFS, …)
---
# The finishing run, applied after the Indexed Job completes: no shard, so it checks
# every trial (redoing any that is missing) and writes manifest.csv.
#
apiVersion: batch/v1
kind: Job
metadata:
  name: mien-experiment-finish
  labels: {step: finish}
spec:
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: mien
          image: registry.example.org/mien:0.1.0
          command: ["mien", "experiment", "/data/experiments/mouth-dampening.ron", "--out", "/data/out/run1"]
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: mien-data
