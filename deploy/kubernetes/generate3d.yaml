# The 3D preshape map's design (issue 34: the five-finger hand over a cube, 1,800 samples at the
# fast 3D preset, a 1 cm cell) in 8 shards as a Kubernetes Indexed Job; merge as merge.yaml does,
# with the paths below:
#
#   kubectl apply -f deploy/kubernetes/generate3d.yaml
#   kubectl wait --for=condition=complete job/preshape-generate-3d --timeout=6h
#   preshape dataset merge /data/preshape3d-five-finger-fast-1800/shards/* \
#     --out /data/preshape3d-five-finger-fast-1800
#
# A 3D sample takes 1.5-2 s on 2 cores at 1 cm (60^3 cells, about 25 steps to contact); each
# pod computes the samples k with k mod 8 = JOB_COMPLETION_INDEX and resumes its shard when
# restarted. The approach map: --map approach and its own seed and directory.
apiVersion: batch/v1
kind: Job
metadata:
  name: preshape-generate-3d
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 16
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: generate
          image: preshape:latest
          command: ["sh", "-c"]
          args:
            - >-
              preshape generate --dimension 3 --hand five_finger --map preshape --samples 1800
              --seed 2027 --preset fast --shard "$JOB_COMPLETION_INDEX/8"
              --out "/data/preshape3d-five-finger-fast-1800/shards/$JOB_COMPLETION_INDEX"
          env:
            - name: RAYON_NUM_THREADS
              value: "2"
          resources:
            requests: { cpu: "2", memory: "1Gi" }
            limits: { cpu: "2", memory: "2Gi" }
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: preshape-data }
