<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 (Debian 12's cyclonedds) talking to plugtherm's Fast DDS processes on this
     machine, as they run without a profile (core/dds/dds_node.cc: UDP on 127.0.0.1 only, no
     multicast, unicast discovery to participant slots 0..95).
     Use: CYCLONEDDS_URI=file://$PWD/deploy/dds/cyclonedds.xml your_cyclone_program
     On a LAN (deploy/dds/lan.xml), put the host's LAN address in NetworkInterface and one
     Peer per plugtherm host. docs/interop.md has the whole story. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <!-- plugtherm's loopback transport listens on 127.0.0.1 only: an interface elsewhere would
           announce locators no plugtherm process reads. -->
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <!-- Loopback has no multicast on Linux, and plugtherm does not use it: discovery is by
           unicast to the peers below. -->
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <!-- A fixed-formula port (7400 + 250 domain + 10 + 2 index, the RTPS default mapping both
           vendors use), so that plugtherm's unicast discovery, which sends to slots 0..95 of
           127.0.0.1, reaches this process. Cyclone 0.10's default, none, takes a random port
           that no Fast DDS participant sends to. -->
      <ParticipantIndex>auto</ParticipantIndex>
      <!-- Which slots Cyclone sends its announcements to (a Peer without a port stands for
           indices 0..MaxAutoParticipantIndex) and the highest it may take itself. Fast DDS 2.9
           gives each participant the lowest free slot on the host, and a distributed run holds
           one per agent (up to 64), the trainer, the simulator and tools: the default, 9, misses
           all but the first ten. 95 matches plugtherm's 96 slots (kLoopbackParticipantSlots). -->
      <MaxAutoParticipantIndex>95</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
