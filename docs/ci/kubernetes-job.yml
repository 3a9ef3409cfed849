# An Indexed Job: 4 pods with JOB_COMPLETION_INDEX 0..3; the Job has no count variable, so
# --shard-count repeats `completions`. A pod succeeds once its report is written (a failed case
# is the merge's verdict, not a reason to retry the pod); the merge Job runs after it completes:
#   kubectl apply -f golden-job.yml
#   kubectl wait --for=condition=complete --timeout=30m job/toyrun-golden
#   kubectl apply -f golden-merge-job.yml   (the second document below)
# The image holds a build of toyrun (on PATH) and the repository at /src; /reports is a volume
# that every pod mounts (ReadWriteMany).
apiVersion: batch/v1
kind: Job
metadata:
  name: toyrun-golden
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: golden
          image: registry.example.com/toyrun:latest
          workingDir: /src
          command:
            - sh
            - -c
            - |
              rm -f /reports/golden-$JOB_COMPLETION_INDEX.json
              toyrun test --shard auto --shard-count 4 -q --json /reports/golden-$JOB_COMPLETION_INDEX.json
              test -f /reports/golden-$JOB_COMPLETION_INDEX.json
          volumeMounts:
            - name: reports
              mountPath: /reports
      volumes:
        - name: reports
          persistentVolumeClaim:
            claimName: toyrun-reports
---
apiVersion: batch/v1
kind: Job
metadata:
  name: toyrun-golden-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: registry.example.com/toyrun:latest
          workingDir: /src
          command:
            - sh
            - -c
            - |
              toyrun report merge /reports/golden-*.json --json /reports/golden.json --junit /reports/golden.xml
          volumeMounts:
            - name: reports
              mountPath: /reports
      volumes:
        - name: reports
          persistentVolumeClaim:
            claimName: toyrun-reports
