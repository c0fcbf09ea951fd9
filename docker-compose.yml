# SPDX-License-Identifier: Apache-2.0
# The STREAK pipeline as containers, one service per process, talking DDS over the compose
# network (UDPv4 with initial peers: deploy/profiles/hosts.xml). Validate with
# `docker-compose config -q`. Point DATA_DIR at a dataset (e.g. your HOMER download).
# Every service owns its state in a named volume (the buffer's SQLite database, the trainer's
# checkpoints, the graph's and the predictor's state files), so a container restarted on failure
# (`restart: on-failure`) resumes where it stopped (README, Crash safety).
# Secured by default (DDS Security): the one-shot `certs` service makes the CA, the identities
# and their permissions into the `security` volume on the first run (kept afterwards, never in
# the image or the repository), and each service uses the identity of its name.
# `STREAK_SECURITY= docker-compose up` (set but empty) runs unsecured, the old behaviour.
# STREAK_STRATEGY names the learning preset the buffer and the trainer share (`streak`, the
# validated default, or `streak-paper`, the paper's recipe; see docs/results.md): its beta and
# lambda come with it, so the two services cannot disagree.
# Optional Discovery Server: `docker-compose --profile discovery up` with
# STREAK_PROFILE=/etc/streak/profiles/discovery-client.xml.
version: "3.8"

x-streak-service: &streak-service
  build:
    context: .
    dockerfile: deploy/Dockerfile
  image: streak:latest
  restart: on-failure
  environment:
    STREAK_DOMAIN_ID: "${STREAK_DOMAIN_ID:-0}"
    STREAK_TRANSPORT: default
    FASTRTPS_DEFAULT_PROFILES_FILE: "${STREAK_PROFILE:-/etc/streak/profiles/hosts.xml}"
    SKIP_DEFAULT_XML_FILE: "1"
    STREAK_SECURITY: "${STREAK_SECURITY-/var/lib/streak/security}"
  depends_on: &after-certs
    certs:
      condition: service_completed_successfully
  volumes:
    - "${DATA_DIR:-./data}:/data:ro"
    - security:/var/lib/streak/security:ro

services:
  certs:
    image: streak:latest
    restart: "no"
    command: ["streak-make-certs", "/var/lib/streak/security"]
    volumes:
      - security:/var/lib/streak/security

  buffer:
    <<: *streak-service
    hostname: buffer
    command: ["streak-buffer", "--data", "/data", "--db", "/var/lib/streak/db/buffer.db",
              "--strategy", "${STREAK_STRATEGY:-streak}"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - security:/var/lib/streak/security:ro
      - buffer-db:/var/lib/streak/db

  train:
    <<: *streak-service
    hostname: train
    command: ["streak-train", "--data", "/data", "--checkpoints", "/var/lib/streak/checkpoints",
              "--strategy", "${STREAK_STRATEGY:-streak}", "--epochs", "${STREAK_EPOCHS:-50}"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - security:/var/lib/streak/security:ro
      - checkpoints:/var/lib/streak/checkpoints

  predict:
    <<: *streak-service
    hostname: predict
    command: ["streak-predict", "--data", "/data", "--await-model",
              "--state", "/var/lib/streak/state/predict.json"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - security:/var/lib/streak/security:ro
      - predict-state:/var/lib/streak/state

  graph:
    <<: *streak-service
    hostname: graph
    command: ["streak-graph", "--data", "/data", "--wait-state-readers", "1",
              "--state", "/var/lib/streak/state/graph.json"]
    volumes:
      - "${DATA_DIR:-./data}:/data:ro"
      - security:/var/lib/streak/security:ro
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

  discovery:
    image: streak:latest
    profiles: ["discovery"]
    hostname: discovery
    command: ["fast-discovery-server", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]

volumes:
  security:
  buffer-db:
  checkpoints:
  graph-state:
  predict-state:
