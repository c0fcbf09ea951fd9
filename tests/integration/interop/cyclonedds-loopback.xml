<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<!-- Cyclone DDS on 127.0.0.1 only, as the services' loopback transport: no multicast (lo has
     none), unicast discovery to the well-known ports of the first 32 participants on this host
     (the services' kLoopbackPeerRange), and a well-known port of its own for theirs. The lease
     is the services' 3 s (Cyclone's default: 10 s): Fast DDS 2.9 keeps the readers of a Cyclone
     participant that left matched until its lease ends, and a service stopping meanwhile waits
     for their acknowledgments (the predictor then outlived the launcher's 5 s grace). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <LeaseDuration>3 s</LeaseDuration>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
