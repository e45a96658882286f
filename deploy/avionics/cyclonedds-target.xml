<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS 0.10 configuration of the TARGET host role: the Target latch computer; runs dock-latch-monitor.
  deploy/avionics/README section of deploy/README.md. One fixed interface chosen by its
  address, multicast off, unicast discovery to the four hosts listed explicitly.

  Environment (Cyclone expands ${VAR:-default}); the defaults are the example addressing plan:
    DOCK_IFADDR   this host's address on the avionics network (default 10.10.0.13)
    DOCK_PEER_GNC, DOCK_PEER_CHASER, DOCK_PEER_TARGET, DOCK_PEER_SIM   the four hosts
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="${DOCK_IFADDR:-10.10.0.13}"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- keep every datagram below a typical avionics MTU: no IP fragmentation -->
      <MaxMessageSize>1400B</MaxMessageSize>
    </General>
    <Discovery>
      <!-- with AllowMulticast false the index must be auto, or unicast discovery fails silently -->
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- up to 10 DDS processes per host (the sim host runs two; consoles, dock-doctor and the
           loopback tests, which run the whole stack on one host, need more);
           peers are probed on 7410 + 250 d + 2i for i <= 9 -->
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${DOCK_PEER_GNC:-10.10.0.11}"/>
        <Peer address="${DOCK_PEER_CHASER:-10.10.0.12}"/>
        <Peer address="${DOCK_PEER_TARGET:-10.10.0.13}"/>
        <Peer address="${DOCK_PEER_SIM:-10.10.0.14}"/>
      </Peers>
      <!-- a host that vanishes is dropped within 1 s: until then a reliable KEEP_ALL writer
           (LatchSensor, PlantTruth) waits for the dead reader's acknowledgements
           (docs/fault-tolerance.md). The topics' own 100 ms liveliness leases detect a lost
           component much sooner. -->
      <LeaseDuration>1s</LeaseDuration>
      <!-- How often the participant announces itself (SPDP): a peer whose proxy was deleted (a
           forged participant message, docs/security.md) rediscovers it within this. A deployment
           setting: DOCK_SPDP_INTERVAL in the environment, 1 s by default (Cyclone's own is 30 s). -->
      <SPDPInterval>${DOCK_SPDP_INTERVAL:-1s}</SPDPInterval>
    </Discovery>
    <Internal>
      <!-- a reliable KEEP_ALL writer (LatchSensor, PlantTruth) blocks once this much is unacked;
           a killed reader acknowledges nothing until its lease expires, so leave room for a few
           seconds of the stack's traffic instead of Cyclone's adaptive 30 kB start -->
      <Watermarks>
        <WhcHighInit>4MB</WhcHighInit>
        <WhcHigh>4MB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
