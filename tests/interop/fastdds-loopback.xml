<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS 2.9 profile for the interop tests: loopback only. The builtin transports (UDPv4 with
  multicast discovery, shared memory) are off; one UDPv4 transport bound to 127.0.0.1; unicast
  discovery to 127.0.0.1 for the same participant ids Cyclone probes (MaxAutoParticipantIndex 20).
  Fast DDS would still try multicast for some locators, so the tests run it only inside a network
  namespace of their own as well.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>loopback_udp</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>21</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="dock_loopback" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>loopback_udp</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
        <participantID>-1</participantID>
      </rtps>
    </participant>
  </profiles>
</dds>
