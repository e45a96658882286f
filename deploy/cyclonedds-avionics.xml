<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS 0.10 configuration for the docking components on separate computers of an
  avionics network: one fixed interface chosen by its address, multicast off, unicast
  discovery with every peer computer listed explicitly. See deploy/README.md.

  Each computer uses this same file with its own environment (Cyclone expands ${VAR:-default}):
    DOCK_IFADDR      this computer's address on the avionics network
    DOCK_PEER_GNC, DOCK_PEER_CHASER, DOCK_PEER_TARGET, DOCK_PEER_SIM
                     the addresses of the four computers (a computer may list itself)
  The defaults are an example addressing plan; set every variable for a real network.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="${DOCK_IFADDR:-10.10.0.11}"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <!-- keep samples below a typical avionics MTU; no IP fragmentation -->
      <MaxMessageSize>1400B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- up to 10 DDS processes per computer (the whole stack fits on one): peers are probed
           on 7410 + 2i for i <= 9 -->
      <MaxAutoParticipantIndex>9</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${DOCK_PEER_GNC:-10.10.0.11}"/>
        <Peer address="${DOCK_PEER_CHASER:-10.10.0.12}"/>
        <Peer address="${DOCK_PEER_TARGET:-10.10.0.13}"/>
        <Peer address="${DOCK_PEER_SIM:-10.10.0.14}"/>
      </Peers>
      <!-- a computer that vanishes is noticed within 2 s, not Cyclone's default 10 s -->
      <LeaseDuration>2s</LeaseDuration>
      <!-- How often the participant announces itself (SPDP): a peer whose proxy was deleted (a
           forged participant message, docs/security.md) rediscovers it within this. A deployment
           setting: DOCK_SPDP_INTERVAL in the environment, 1 s by default (Cyclone's own is 30 s). -->
      <SPDPInterval>${DOCK_SPDP_INTERVAL:-1s}</SPDPInterval>
    </Discovery>
  </Domain>
</CycloneDDS>
