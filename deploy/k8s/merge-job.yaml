# Joins the shards of job/lockstep-conform into one report on the results volume
# (/results/report/index.html, results.json, junit.xml). Apply after that Job completed.
apiVersion: batch/v1
kind: Job
metadata:
  name: lockstep-conform-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: lockstep-conform:latest
          imagePullPolicy: IfNotPresent
          command: ["deploy/merge.sh"]
          env:
            - name: LOCKSTEP_OUT
              value: /results
          volumeMounts:
            - name: results
              mountPath: /results
      volumes:
        - name: results
          persistentVolumeClaim:
            claimName: lockstep-results
