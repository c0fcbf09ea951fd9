# SPDX-License-Identifier: Apache-2.0
# A Fast DDS Discovery Server beside docker-compose.yml, for networks where unicast peers do not
# reach: every service becomes its client (STREAK_DISCOVERY_SERVER) instead of listing peers.
# Unsecured only (Fast DDS 2.9 cannot secure discovery-server traffic; a secured participant is
# refused one):
#   STREAK_SECURITY= docker-compose -f docker-compose.yml -f deploy/compose.discovery.yml up
version: "3.8"

x-discovery-client: &discovery-client
  environment:
    STREAK_PEERS: ""
    STREAK_DISCOVERY_SERVER: discovery:11811
  depends_on: [discovery]

services:
  discovery:
    image: streak:latest
    hostname: discovery
    command: ["fast-discovery-server", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
  ingest: *discovery-client
  graph: *discovery-client
  buffer: *discovery-client
  train: *discovery-client
  predict: *discovery-client
