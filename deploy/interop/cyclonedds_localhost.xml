<?xml version="1.0" encoding="UTF-8"?>
<!-- Eclipse Cyclone DDS joining a run on this machine (quad_launch's default discovery,
     localhost: the run's participants use UDP on 127.0.0.1 and shared memory only). Cyclone
     then works on the loopback interface, which has no multicast: it finds the run's
     participants by unicast at 127.0.0.1, on the ports of participant indices up to 60.
     Use: CYCLONEDDS_URI=file://$PWD/deploy/interop/cyclonedds_localhost.xml; and read in the
     partition quad.<run id> (docs/operations.md, "Other DDS implementations"). -->
<CycloneDDS>
  <Domain>
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
    </General>
    <Discovery>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
