# Merges the parts written by job.yaml into /work/scene.png (see job.yaml).
apiVersion: batch/v1
kind: Job
metadata:
  name: povrs-merge
spec:
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: povrs
          workingDir: /work
          command: ["sh", "-c", "povrs merge -o scene.png parts/part-*.png"]
          volumeMounts:
            - { name: work, mountPath: /work }
      volumes:
        - name: work
          persistentVolumeClaim: { claimName: povrs-work }
