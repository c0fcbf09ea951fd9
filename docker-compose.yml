# SPDX-License-Identifier: Apache-2.0
# The STREAK pipeline as containers, one service per process, talking DDS over the compose
# network (UDPv4 with initial peers: deploy/profiles/hosts.xml). Validate with
# `docker-compose config -q`. Point DATA_DIR at a dataset (e.g. your HOMER download).
# Optional Discovery Server: `docker-compose --profile discovery up` and set
# STREAK_PROFILE=/etc/streak/profiles/discovery-client.xml.
version: "3.8"

x-streak-service: &streak-service
  build:
    context: .
    dockerfile: deploy/Dockerfile
  image: streak:latest
  restart: unless-stopped
  environment:
    STREAK_DOMAIN_ID: "${STREAK_DOMAIN_ID:-0}"
    STREAK_TRANSPORT: default
    FASTRTPS_DEFAULT_PROFILES_FILE: "${STREAK_PROFILE:-/etc/streak/profiles/hosts.xml}"
    SKIP_DEFAULT_XML_FILE: "1"
  volumes:
    - "${DATA_DIR:-./data}:/data:ro"

services:
  graph:
    <<: *streak-service
    hostname: graph
    command: ["streak-graph", "--data", "/data"]

  ingest:
    <<: *streak-service
    hostname: ingest
    restart: "no"
    depends_on: [graph]
    command: ["streak-ingest", "--data", "/data", "--realtime", "${STREAK_REALTIME:-0}"]

  discovery:
    image: streak:latest
    profiles: ["discovery"]
    hostname: discovery
    command: ["fast-discovery-server", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
