<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS 0.10 configuration for the multi-process simulation on one machine.
  Loopback only: no multicast, unicast discovery to 127.0.0.1. With AllowMulticast false the
  participant index must be "auto", or the ports are random and unicast discovery fails
  without an error; peers are probed on 7410 + 2i for i up to MaxAutoParticipantIndex, so it
  is kept small (five processes, the launcher's tests and tools: 20 is plenty).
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
      <!-- How often the participant announces itself (SPDP): a peer whose proxy was deleted (a
           forged participant message, docs/security.md) rediscovers it within this. A deployment
           setting: DOCK_SPDP_INTERVAL in the environment, 1 s by default (Cyclone's own is 30 s). -->
      <SPDPInterval>${DOCK_SPDP_INTERVAL:-1s}</SPDPInterval>
    </Discovery>
  </Domain>
</CycloneDDS>
