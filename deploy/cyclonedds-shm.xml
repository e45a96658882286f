<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS 0.10.2 configuration: loopback only (as cyclonedds-loopback.xml) plus the
  iceoryx shared-memory transport between processes of this machine (docs/shared-memory.md).

  Needs iox-roudi running BEFORE any process using this file starts, or dds_create_participant
  blocks waiting for it (start it with deploy/iox-roudi.toml: iox-roudi -c deploy/iox-roudi.toml).
  Only writers and readers whose QoS iceoryx can serve use shared memory (KEEP_LAST, VOLATILE or
  TRANSIENT_LOCAL, AUTOMATIC liveliness, infinite deadline, on both sides); every other endpoint,
  including all the project's control-loop topics, keeps using UDP on lo, silently.
  Network traffic (discovery, and data of the endpoints that fall back) still goes to 127.0.0.1 only.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <SharedMemory>
      <Enable>true</Enable>
      <LogLevel>warn</LogLevel>
    </SharedMemory>
  </Domain>
</CycloneDDS>
