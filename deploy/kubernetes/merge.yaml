# Joins the shards written by deploy/kubernetes/generate.yaml.
apiVersion: batch/v1
kind: Job
metadata:
  name: preshape-merge
spec:
  backoffLimit: 2
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: merge
          image: preshape:latest
          command: ["sh", "-c"]
          args:
            - >-
              preshape dataset merge /data/preshape-grid-standard-4400/shards/* --out /data/preshape-grid-standard-4400
              && preshape dataset info /data/preshape-grid-standard-4400 > /data/preshape-grid-standard-4400/info.json
          volumeMounts:
            - { name: data, mountPath: /data }
      volumes:
        - name: data
          persistentVolumeClaim: { claimName: preshape-data }
