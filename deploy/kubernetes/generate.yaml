# One dataset in 16 shards as a Kubernetes Indexed Job, then a merge Job: the preshape map's
# grid `standard` design of 4,400 samples that the project ships (the name says method and preset).
#
#   kubectl apply -f deploy/kubernetes/generate.yaml
#   kubectl wait --for=condition=complete job/preshape-generate --timeout=6h
#   kubectl apply -f deploy/kubernetes/merge.yaml
#
# Each pod computes the samples k with k mod 16 = JOB_COMPLETION_INDEX of the same seeded
# design into its own directory on a shared volume; a restarted pod resumes its shard.
# The image is any image with the `preshape` binary on its PATH (cargo build --release).
apiVersion: batch/v1
kind: Job
metadata:
  name: preshape-generate
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimit: 32
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: generate
          image: preshape:latest
          command: ["sh", "-c"]
          args:
            - >-
              preshape generate --map preshape --samples 4400 --seed 2026 --method grid --preset standard
              --shard "$JOB_COMPLETION_INDEX/16"
              --out "/data/preshape-grid-standard-4400/shards/$JOB_COMPLETION_INDEX"
          env:
            - name: RAYON_NUM_THREADS
              value: "4"
          resources:
            requests: { cpu: "4", memory: "2Gi" }
            limits: { cpu: "4", memory: "4Gi" }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: preshape-data }
