# Lockstep conformance on Kubernetes: the suite in 4 shards as an Indexed Job, then one merge Job.
#   kubectl apply -f deploy/k8s/conform-job.yaml
#   kubectl wait --for=condition=complete --timeout=1h job/lockstep-conform
#   kubectl apply -f deploy/k8s/merge-job.yaml     # the report: /results/report/index.html on the volume
# Each pod gets JOB_COMPLETION_INDEX (0-based) from Kubernetes; LOCKSTEP_SHARD_TOTAL must equal
# spec.completions (tests/test_deploy.py checks it). The image is deploy/Dockerfile.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: lockstep-results
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 2Gi
---
apiVersion: batch/v1
kind: Job
metadata:
  name: lockstep-conform
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: lockstep-conform:latest
          imagePullPolicy: IfNotPresent
          command: ["deploy/run-shard.sh"]
          env:
            - name: LOCKSTEP_SHARD
              value: "k8s"
            - name: LOCKSTEP_SHARD_TOTAL
              value: "4"
            - name: LOCKSTEP_JOBS
              value: "2"
            - name: LOCKSTEP_OUT
              value: /results
          resources:
            requests:
              cpu: "2"
              memory: 2Gi
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: lockstep-results
