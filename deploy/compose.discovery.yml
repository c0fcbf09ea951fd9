# SPDX-License-Identifier: Apache-2.0
# A Fast DDS Discovery Server beside docker-compose.yml, for deployments where multicast and
# initial peers do not reach: the services become its clients through
# deploy/profiles/discovery-client.xml. Unsecured only (Fast DDS 2.9 cannot secure
# discovery-server traffic; a secured participant is refused one):
#   STREAK_SECURITY= STREAK_PROFILE=/etc/streak/profiles/discovery-client.xml \
#     docker-compose -f docker-compose.yml -f deploy/compose.discovery.yml up
version: "3.8"

services:
  discovery:
    image: streak:latest
    hostname: discovery
    command: ["fast-discovery-server", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
