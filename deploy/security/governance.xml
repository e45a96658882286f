<?xml version="1.0" encoding="UTF-8"?>
<!--
  Domain governance of the docking stack (DDS Security 1.1, section 9.4.1.2). make-test-pki.sh
  signs this file with the permissions CA (governance.p7s); the nodes load only the signed copy.

  Every domain id 0-230 is protected (230 is the largest id the Cyclone 0.10 access-control
  parser accepts; the port mapping would allow 232: do not run the secured stack on 231 or 232):
  - no unauthenticated participant may join, and joining needs a valid permissions document;
  - the discovery (SPDP/SEDP), the liveliness messages and whole RTPS messages are encrypted
    and authenticated (rtps_protection_kind ENCRYPT), so a capture shows neither topic names,
    type names, QoS nor data;
  - on every topic, reads and writes are access-controlled and the metadata and the payload are
    encrypted (AES-GCM with per-writer keys, exchanged after the authentication handshake).
  docs/security.md explains each choice.
-->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains>
        <id_range>
          <min>0</min>
          <max>230</max>
        </id_range>
      </domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
