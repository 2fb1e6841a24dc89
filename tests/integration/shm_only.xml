<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS's shared-memory transport alone (no UDP to fall back on), for tests/integration/repeated_kill.sh.
     Default descriptor: 512 KB segments, 512-cell port queues, healthy_check_timeout_ms 1000
     (Fast DDS 2.9 SharedMemTransportDescriptor.cpp). -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>shm_only</transport_id>
      <type>SHM</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="plugtherm_shm_only" is_default_profile="true">
    <rtps>
      <userTransports><transport_id>shm_only</transport_id></userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
