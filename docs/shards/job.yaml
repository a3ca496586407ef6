# A Kubernetes Indexed Job rendering one scene in 8 shards, one per completion index, into
# a shared volume; a second Job merges them once this one has completed:
#
#   docker build -t povrs -f docs/shards/Dockerfile .     # then push it where the cluster pulls
#   kubectl apply -f docs/shards/job.yaml
#   kubectl wait --for=condition=complete job/povrs-shards --timeout=1h
#   kubectl apply -f docs/shards/merge.yaml
#
# `--shard auto/8` takes the band from JOB_COMPLETION_INDEX (0 to 7). The claim `povrs-work`
# must be ReadWriteMany and hold the scene as /work/scene.pov.
apiVersion: batch/v1
kind: Job
metadata:
  name: povrs-shards
spec:
  completions: 8
  parallelism: 8
  completionMode: Indexed
  backoffLimitPerIndex: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: povrs
          image: povrs
          workingDir: /work
          args: ["render", "scene.pov", "-W", "1920", "-H", "1080", "--antialias", "0.3",
                 "--shard", "auto/8", "-o", "parts/part-$(JOB_COMPLETION_INDEX).png", "-q"]
          resources:
            requests: { cpu: "2" }
          volumeMounts:
            - { name: work, mountPath: /work }
      volumes:
        - name: work
          persistentVolumeClaim: { claimName: povrs-work }
