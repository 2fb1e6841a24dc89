<?xml version="1.0" encoding="UTF-8"?>
<!-- The trainers' profile beside discovery_client.xml (the agents'): the same server, but as a
     SUPER_CLIENT, to which the server passes every participant it knows. A plain CLIENT hears
     only of the participants it shares a topic with, and trainers share none with each other, so
     with several trainers each one saw only itself and served every zone (lan.trainers.discovery_client).
     Its lease is lan.xml's 10 s, not Fast DDS's 20 s: the server drops a trainer that stopped
     after that long, and then the others take over its zones. Replace 192.0.2.1 with the
     gateway's address. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="plugtherm_discovery_super_client" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <discoveryProtocol>SUPER_CLIENT</discoveryProtocol>
          <discoveryServersList>
            <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
              <metatrafficUnicastLocatorList>
                <locator><udpv4><address>192.0.2.1</address><port>11811</port></udpv4></locator>
              </metatrafficUnicastLocatorList>
            </RemoteServer>
          </discoveryServersList>
          <leaseDuration><sec>10</sec></leaseDuration>
          <leaseAnnouncement><sec>3</sec></leaseAnnouncement>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
