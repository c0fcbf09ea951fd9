# SPDX-License-Identifier: Apache-2.0
# The STREAK pipeline as containers, one service per process, talking DDS over the compose
# network: UDPv4 with unicast discovery to the other services by name (STREAK_PEERS; a name that
# is not up yet is left out, and that service reaches the others when it starts). Validate with
# `docker-compose config -q`. Point DATA_DIR at a dataset (e.g. your HOMER download).
# Every service owns its state in a named volume (the buffer's SQLite database, the trainer's
# checkpoints, the graph's and the predictor's state files, the predictor's score database), so a
# container restarted on failure (`restart: on-failure`) resumes where it stopped (README, Crash safety).
# Secured by default (DDS Security): the one-shot `certs` service makes the CA, the identities
# and their permissions into the `security` volume on the first run (kept afterwards, never in
# the image or the repository) and exports each identity into a volume of its own
# (`identity-NAME`: the CA certificate, the governance and that one key), so each service mounts
# only its own key and no container but `certs` sees the CA's key.
# `STREAK_SECURITY= docker-compose up` (set but empty) runs unsecured, the old behaviour.
# `STREAK_NAMING=ros2 docker-compose up`: the ROS 2 topic and type names (README), for the
# services and the permissions the `certs` service signs.
# STREAK_STRATEGY names the learning preset the buffer and the trainer share (`streak`, the
# validated default, or `streak-paper`, the paper's recipe; see docs/results.md): its beta and
# lambda come with it, so the two services cannot disagree.
# Optional Discovery Server (unsecured: Fast DDS 2.9 cannot secure it), as a second file so that
# compose implementations without `profiles:` support (podman-compose 1.0) do not start it:
#   STREAK_SECURITY= docker-compose -f docker-compose.yml -f deploy/compose.discovery.yml up
# deploy/containers.sh builds the image and runs this file with podman (no registry needed).
version: "3.8"

x-streak-service: &streak-service
  build:
    context: .
    dockerfile: deploy/Dockerfile
  image: streak:latest
  restart: on-failure
  environment:
    STREAK_DOMAIN_ID: "${STREAK_DOMAIN_ID:-0}"
    STREAK_TRANSPORT: udp
    STREAK_NAMING: "${STREAK_NAMING:-plain}"
    STREAK_PEERS: "${STREAK_PEERS-ingest,graph,buffer,train,predict}"
    SKIP_DEFAULT_XML_FILE: "1"
    STREAK_SECURITY: "${STREAK_SECURITY-/var/lib/streak/security}"
  depends_on: &after-certs
    certs:
      condition: service_completed_successfully

services:
  certs:
    image: streak:latest
    restart: "no"
    environment:
      STREAK_NAMING: "${STREAK_NAMING:-plain}"  # the permissions grant the services' topic names
    command: ["streak-make-certs", "--export", "/var/lib/streak/export", "/var/lib/streak/security",
              "ingest", "graph", "buffer", "train", "predict", "echo", "robot"]
    volumes:
      - security:/var/lib/streak/security
      - identity-ingest:/var/lib/streak/export/ingest
      - identity-graph:/var/lib/streak/export/graph
      - identity-buffer:/var/lib/streak/export/buffer
      - identity-train:/var/lib/streak/export/train
      - identity-predict:/var/lib/streak/export/predict
      - identity-echo:/var/lib/streak/export/echo
      - identity-robot:/var/lib/streak/export/robot

  buffer:
    <<: *streak-service
    hostname: buffer
    command: ["streak-buffer", "--data", "/data", "--db", "/var/lib/streak/db/buffer.db",
              "--strategy", "${STREAK_STRATEGY:-streak}"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - identity-buffer:/var/lib/streak/security:ro
      - buffer-db:/var/lib/streak/db

  train:
    <<: *streak-service
    hostname: train
    command: ["streak-train", "--data", "/data", "--checkpoints", "/var/lib/streak/checkpoints",
              "--strategy", "${STREAK_STRATEGY:-streak}", "--epochs", "${STREAK_EPOCHS:-50}"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - identity-train:/var/lib/streak/security:ro
      - checkpoints:/var/lib/streak/checkpoints

  predict:
    <<: *streak-service
    hostname: predict
    command: ["streak-predict", "--data", "/data", "--await-model",
              "--state", "/var/lib/streak/state/predict.json",
              "--scores", "/var/lib/streak/state/predict-scores.db"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - identity-predict:/var/lib/streak/security:ro
      - predict-state:/var/lib/streak/state

  graph:
    <<: *streak-service
    hostname: graph
    command: ["streak-graph", "--data", "/data", "--wait-state-readers", "1",
              "--state", "/var/lib/streak/state/graph.json"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - identity-graph:/var/lib/streak/security:ro
      - graph-state:/var/lib/streak/state

  ingest:
    <<: *streak-service
    hostname: ingest
    depends_on:
      <<: *after-certs
      graph: {condition: service_started}
      buffer: {condition: service_started}
      train: {condition: service_started}
      predict: {condition: service_started}
    command: ["streak-ingest", "--data", "/data", "--await-model",
              "--realtime", "${STREAK_REALTIME:-0}"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - identity-ingest:/var/lib/streak/security:ro

volumes:
  security:
  identity-ingest:
  identity-graph:
  identity-buffer:
  identity-train:
  identity-predict:
  identity-echo:
  identity-robot:
  buffer-db:
  checkpoints:
  graph-state:
  predict-state:
