<?xml version="1.0" encoding="UTF-8"?>
<!-- A building LAN: agents on Pi Zeros, the trainer on a gateway, discovery by multicast on one
     interface. Replace 192.0.2.10 with the machine's own LAN address before use.
     Use: FASTRTPS_DEFAULT_PROFILES_FILE=/etc/plugtherm/lan.xml -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>lan_udp</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList><address>192.0.2.10</address></interfaceWhiteList>
      <!-- Many agents announcing themselves at once overflow the kernel's default 208 KiB: with 68
           hosts starting together (tests/lan/trainers_lan.sh) one agent's socket dropped 1114
           datagrams in 40 s, none at 4 MiB. The kernel caps these at net.core.rmem_max / wmem_max. -->
      <sendBufferSize>4194304</sendBufferSize>
      <receiveBufferSize>4194304</receiveBufferSize>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="plugtherm_lan" is_default_profile="true">
    <rtps>
      <userTransports><transport_id>lan_udp</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>10</sec></leaseDuration>
          <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
