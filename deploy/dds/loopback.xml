<?xml version="1.0" encoding="UTF-8"?>
<!-- Loopback-only Cyclone DDS configuration. Every test, CI job and the demo
     run with CYCLONEDDS_URI=file://.../deploy/dds/loopback.xml so that no DDS
     traffic leaves this machine: interface lo, no multicast, one unicast peer.
     MaxAutoParticipantIndex bounds the unicast discovery probes; it is sized
     for the load tests (server + 8 clients + monitors, several participants
     each). MaxMessageSize 65500B (loopback MTU is 64 kB) and an 8 MB receive
     buffer let a 4000-panel LoadsReply (~0.5 MB) through in one go
     (tests/server/test_server_large; docs/SERVER.md). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces><NetworkInterface name="lo"/></Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers><Peer address="127.0.0.1"/></Peers>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="8MB"/>
      <!-- Hard stop for absurd samples (dropped by DDS, no reply): above the
           server's own max_message_kb (64 MB default), which answers anything
           smaller with an error naming the limit. -->
      <MaxSampleSize>128MB</MaxSampleSize>
    </Internal>
  </Domain>
</CycloneDDS>
