<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: Apache-2.0
     Several hosts or containers: UDPv4 with unicast discovery to the initial peers listed here
     (edit the addresses). Fast DDS drops this whole profile if one name does not resolve when
     the participant starts, so prefer IP addresses here, or STREAK_PEERS (or the peers flag), which leave
     out a name that is not up yet (docker-compose.yml uses those). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>8</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="streak_hosts" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>ingest</address></udpv4></locator>
            <locator><udpv4><address>graph</address></udpv4></locator>
            <locator><udpv4><address>buffer</address></udpv4></locator>
            <locator><udpv4><address>train</address></udpv4></locator>
            <locator><udpv4><address>predict</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
