# SPDX-License-Identifier: Apache-2.0
# The services over three network namespaces (deploy/netns-hosts.sh): all in one namespace over
# shared memory (the reference), then spread over UDP with --peers and through a Discovery
# Server, 5 % packet loss on the trainer's and the predictor's hosts; the checkpoints of all three
# runs identical. Needs root (CAP_NET_ADMIN) and `ip netns`; skipped (exit 77) without them.
add_test(NAME multihost_netns
  COMMAND bash ${PROJECT_SOURCE_DIR}/deploy/netns-hosts.sh --bin ${CMAKE_BINARY_DIR}
          --loss 5 --epochs 2 --domain 190)
set_tests_properties(multihost_netns PROPERTIES
  LABELS "integration;multihost" SKIP_RETURN_CODE 77 TIMEOUT 900)
