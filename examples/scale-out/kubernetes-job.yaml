# A wearplace study split over a Kubernetes Indexed Job (docs/scale-out.md): each of the 8 pods searches
# one shard ($JOB_COMPLETION_INDEX of 8) into a shared volume; once the Job is complete, the merge Job
# below puts the parts together into the study's output folder and report. No MPI needed.
#
#   kubectl apply -f kubernetes-job.yaml -l step=shards
#   kubectl wait --for=condition=complete --timeout=2h job/wearplace-shards
#   kubectl apply -f kubernetes-job.yaml -l step=merge
#
# The image holds the wearplace binary (its Debian 12 packages: scripts/install-deps.sh); the volume
# "cells" holds the study and its files, "results" is shared by every pod (ReadWriteMany).
apiVersion: batch/v1
kind: Job
metadata:
  name: wearplace-shards
  labels: {app: wearplace, step: shards}
spec:
  completionMode: Indexed
  completions: 8          # the shards: keep equal to the N of --shard below
  parallelism: 8
  backoffLimit: 2         # a failed pod's shard is run again; its part folder is replaced whole
  template:
    metadata:
      labels: {app: wearplace, step: shards}
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.com/wearplace:0.1.0
          command: ["sh", "-c"]
          args:
            - wearplace run /cells/cell-a/study.yaml --shard "$JOB_COMPLETION_INDEX/8" --out "/results/parts/$JOB_COMPLETION_INDEX" --threads 4 --quiet
          resources:
            requests: {cpu: "4", memory: 2Gi}
            limits: {memory: 4Gi}
          volumeMounts:
            - {name: cells, mountPath: /cells, readOnly: true}
            - {name: results, mountPath: /results}
      volumes:
        - name: cells
          persistentVolumeClaim: {claimName: wearplace-cells}
        - name: results
          persistentVolumeClaim: {claimName: wearplace-results}
---
apiVersion: batch/v1
kind: Job
metadata:
  name: wearplace-merge
  labels: {app: wearplace, step: merge}
spec:
  backoffLimit: 0         # a missing or damaged part is exit code 2: look at the shards, do not retry
  template:
    metadata:
      labels: {app: wearplace, step: merge}
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.com/wearplace:0.1.0
          command: ["sh", "-c"]
          args:
            - wearplace merge /results/parts/* --out /results/reports/cell-a --threads 4 --quiet
          resources:
            requests: {cpu: "4", memory: 2Gi}
            limits: {memory: 4Gi}
          volumeMounts:
            - {name: cells, mountPath: /cells, readOnly: true}
            - {name: results, mountPath: /results}
      volumes:
        - name: cells
          persistentVolumeClaim: {claimName: wearplace-cells}
        - name: results
          persistentVolumeClaim: {claimName: wearplace-results}
